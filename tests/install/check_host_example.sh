#!/usr/bin/env bash
# Install psplat from a built tree into a temporary prefix, build examples/host against the
# installed package (find_package(psplat CONFIG REQUIRED), psplat::engine), run it with the
# validation layer on, and check its frame: the splats hidden behind the near mesh, visible in
# front of the far one and over the background (tests/install/check_frame.cpp, built in
# BUILD_DIR as psplat_check_host_frame). Then examples/engine_only, which links
# psplat::engine alone, configured with ZLIB, TinyGLTF and nlohmann_json disabled, must include
# none of their headers and draw its one splat, checking the frame itself; and examples/loaders asks for the component `loaders` (and an unknown
# component, which must fail with a sentence naming it).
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

# A consumer of psplat::engine alone needs none of the loaders' dependencies (the host example
# itself writes PNG, whose find module needs ZLIB, so a consumer of its own checks this).
no_loader_deps=(-DCMAKE_DISABLE_FIND_PACKAGE_ZLIB=TRUE -DCMAKE_DISABLE_FIND_PACKAGE_TinyGLTF=TRUE
  -DCMAKE_DISABLE_FIND_PACKAGE_nlohmann_json=TRUE)
cmake -S "$root/examples/engine_only" -B "$work/engine" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$work/prefix" "${no_loader_deps[@]}" >"$work/engine.log" 2>&1 || { cat "$work/engine.log"; exit 1; }
cmake --build "$work/engine" >>"$work/engine.log" 2>&1 || { cat "$work/engine.log"; exit 1; }
if [ ${#generator[@]} -gt 0 ]; then
  leaked=$(ninja -C "$work/engine" -t deps | grep -E 'nlohmann|tiny_gltf|zlib\.h' || true)
  [ -z "$leaked" ] || { echo "check_host_example: the engine's headers include a loader dependency:"; echo "$leaked"; exit 1; }
fi
PSPLAT_VALIDATION=1 "$work/engine/psplat_engine_consumer" >/dev/null

# The optional component: found and linked on its own, and an unknown one refused by name.
cmake -S "$root/examples/loaders" -B "$work/loaders" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$work/prefix" >"$work/loaders.log" 2>&1 || { cat "$work/loaders.log"; exit 1; }
cmake --build "$work/loaders" >>"$work/loaders.log" 2>&1 || { cat "$work/loaders.log"; exit 1; }
count=$("$work/loaders/psplat_loaders_consumer")
[ "$count" = "198204 splats" ] || { echo "check_host_example: the loaders component loaded '$count', not the checkerboard's 198204 splats"; exit 1; }
if cmake -S "$root/examples/loaders" -B "$work/unknown" "${generator[@]}" -DPSPLAT_COMPONENT=nosuch \
    -DCMAKE_PREFIX_PATH="$work/prefix" >"$work/unknown.log" 2>&1; then
  echo "check_host_example: find_package(psplat COMPONENTS nosuch) succeeded"; exit 1
fi
grep -q "psplat has no component 'nosuch'" "$work/unknown.log" || { cat "$work/unknown.log"; exit 1; }
echo "check_host_example: engine alone without ZLIB, TinyGLTF, nlohmann_json; loaders component; unknown component refused"
