#!/usr/bin/env bash
# Install psplat from a built tree into a temporary prefix, build examples/host against the
# installed package (find_package(psplat CONFIG REQUIRED), psplat::engine), run it with the
# validation layer on, and check its frame: the splats hidden behind the near mesh, visible in
# front of the far one and over the background (tests/install/check_frame.cpp, built in
# BUILD_DIR as psplat_check_host_frame).
#   tests/install/check_host_example.sh [BUILD_DIR [CHECKER]]     (default: build)
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
build="$(cd "${1:-$root/build}" && pwd)"
checker="${2:-$build/psplat_check_host_frame}"
[ -x "$checker" ] || { echo "check_host_example: $checker is missing; build psplat_check_host_frame first" >&2; exit 1; }
work="$(mktemp -d "${TMPDIR:-/tmp}/psplat-host-example.XXXXXX")"
trap 'rm -rf "$work"' EXIT

cmake --install "$build" --prefix "$work/prefix" >/dev/null
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
# Only the installed prefix: the example must not see psplat's source or build tree.
cmake -S "$root/examples/host" -B "$work/build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$work/prefix" >"$work/configure.log" 2>&1 || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/build" >"$work/build.log" 2>&1 || { cat "$work/build.log"; exit 1; }
PSPLAT_VALIDATION=1 "$work/build/psplat_host_example" "$work/frame.png"
"$checker" "$work/frame.png"
