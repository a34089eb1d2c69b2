#!/usr/bin/env bash
# Upload once, side by side: the per-frame CPU cost and bytes of a static and a moving view of
# 1 M splats (raster), and of a static view (compute), in the engine before upload-once and in
# this one, alternating the two programs in one run; prints medians of the runs' medians and the
# ratio old/new as a Markdown table (docs/performance.md, "Upload once").
#
#   bench/upload_once_compare.sh OLD_BUILD NEW_BUILD [REPS] [FRAMES] [SPLATS]
#
# NEW_BUILD: this tree's build folder (target psplat_upload_once). OLD_BUILD: the build folder of
# a tree at the older engine (commit 74fe4a5) holding the same program, built from this
# bench/upload_once.cpp with PSPLAT_BEFORE_SET_SCENE defined:
#   git worktree add ../old 74fe4a5 && cp bench/upload_once.cpp ../old/bench/
#   printf '%s\n' 'add_executable(psplat_upload_once upload_once.cpp)' \
#     'target_link_libraries(psplat_upload_once PRIVATE psplat_app)' \
#     'target_compile_definitions(psplat_upload_once PRIVATE PSPLAT_BEFORE_SET_SCENE)' >> ../old/bench/CMakeLists.txt
#   cmake -S ../old -B ../old/build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo && cmake --build ../old/build --target psplat_upload_once
# The device is the environment's (PSPLAT_DEVICE, else the best one Vulkan lists).
set -euo pipefail
if [[ $# -lt 2 ]]; then
  sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//'
  exit 2
fi
old="$1/psplat_upload_once" new="$2/psplat_upload_once"
reps="${3:-3}" frames="${4:-5}" splats="${5:-1000000}"
for program in "$old" "$new"; do
  [[ -x "$program" ]] || { echo "upload_once_compare.sh: $program is not there; build the psplat_upload_once target (see the top of this script)" >&2; exit 2; }
done
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
"$new" --placement --splats 1 | sed -n 1p | sed 's/^/# /'
for ((r = 1; r <= reps; ++r)); do
  for side in old new; do
    program="$old"; [[ $side == new ]] && program="$new"
    "$program" --splats "$splats" --frames "$frames" | sed "s/^/side=$side rep=$r /" | tee -a "$log" >&2
  done
done
python3 - "$log" "$reps" "$frames" <<'PY'
import statistics, sys
rows = {}
for line in open(sys.argv[1]):
    f = dict(kv.split("=", 1) for kv in line.split())
    rows.setdefault((f["case"], f["side"]), []).append(f)
print(f"\n{sys.argv[2]} runs of each side, alternating old and new; each run's median of {sys.argv[3]} frames; "
      "the medians of the runs below (bytes: host-written a frame)\n")
print("| case | metric | old | new | old/new |")
print("|---|---|---:|---:|---:|")
for case in ("raster-static", "raster-moving", "compute-static"):
    for metric, fmt in (("prepare_ms", "{:.3f}"), ("call_ms", "{:.3f}"), ("frame_ms", "{:.1f}"), ("bytes", "{:,.0f}")):
        old = statistics.median(float(r[metric]) for r in rows[(case, "old")])
        new = statistics.median(float(r[metric]) for r in rows[(case, "new")])
        ratio = f"{old / new:.1f}" if new > 0 else ("-" if old == 0 else "all saved")
        print(f"| {case} | {metric} | {fmt.format(old)} | {fmt.format(new)} | {ratio} |")
    reused = {s: sum(int(r["reused"]) for r in rows[(case, s)]) for s in ("old", "new")}
    timed = {s: sum(int(r["frames"]) for r in rows[(case, s)]) for s in ("old", "new")}
    print(f"| {case} | frames reused | {reused['old']}/{timed['old']} | {reused['new']}/{timed['new']} | |")
PY
