#!/usr/bin/env bash
# Linear cost: the compute backend's prepare, frame and peak memory at 1 M, 4 M and 16 M random
# splats of 2 px, one process per size as a new user would run them, and how each grows from
# the first size (docs/performance.md, "Linear cost"). Prints a Markdown table.
#
#   bench/scaling.sh [BUILD] [SIZES] [ARGS...]
#
# BUILD: the build folder holding psplat (default: build). SIZES: comma-separated splat counts
# (default: 1000000,4000000,16000000). ARGS: more `psplat bench` options (default:
# --backend compute --diameters 2 --repeat 3). Peak memory is /usr/bin/time's maximum resident
# set size of each process: the scene, the renderer and the driver's memory (on lavapipe the
# device memory is the process's). Needs GNU time (Debian's package `time`).
set -euo pipefail
build="${1:-build}" sizes="${2:-1000000,4000000,16000000}"
shift $(($# < 2 ? $# : 2))
args=("$@")
[[ ${#args[@]} -gt 0 ]] || args=(--backend compute --diameters 2 --repeat 3)
psplat="$build/psplat"
[[ -x "$psplat" ]] || { echo "scaling.sh: $psplat is not there; build the psplat target first" >&2; exit 2; }
[[ -x /usr/bin/time ]] || { echo "scaling.sh: /usr/bin/time is missing; install Debian's package 'time'" >&2; exit 2; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
IFS=, read -ra counts <<< "$sizes"
for n in "${counts[@]}"; do
  echo "scaling.sh: $n splats..." >&2
  /usr/bin/time -f %M -o "$work/$n.mem" "$psplat" bench --splats "$n" "${args[@]}" --json "$work/$n.json" > "$work/$n.log" 2>&1 ||
    { cat "$work/$n.log" >&2; exit 1; }
done
python3 - "$work" "${counts[@]}" <<'PY'
import json, sys
work, counts = sys.argv[1], sys.argv[2:]
rows = []
for n in counts:
    d = json.load(open(f"{work}/{n}.json"))
    c = d["cases"][0]
    peak = int(open(f"{work}/{n}.mem").read().split()[-1]) * 1024
    rows.append((int(n), c, peak, d["device"]))
print(f"device: {rows[0][3]}; {' '.join(sys.argv[2:])} splats, one process each\n")
print("| splats | prepare ms | order ms | set-up ms | bins ms | draw ms | frame ms | peak memory | prepare growth | frame growth | bytes per added splat |")
print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
n0, c0, p0, _ = rows[0]
for n, c, peak, _ in rows:
    st = c["prepare_stages_ms"]
    growth = lambda key: f"{c[key] / c0[key]:.1f}x" if n != n0 else ""
    added = f"{(peak - p0) / (n - n0):.0f}" if n != n0 else ""
    print(f"| {n} | {c['prepare_ms']:.0f} | {st['order']:.0f} | {st['setup']:.0f} | {st['bin']:.0f} | {c['draw_ms']:.0f} | "
          f"{c['frame_ms']:.0f} | {peak / 1e9:.2f} GB | {growth('prepare_ms')} | {growth('frame_ms')} | {added} |")
PY
