#!/usr/bin/env bash
# Install psplat from a built tree into a temporary prefix and build the examples against the
# installed package only (find_package(psplat 0.2 CONFIG REQUIRED)):
# - the installed include tree holds the public headers alone (psplat.h, scene.h, settings.h,
#   loaders.h, third_party/vk_mem_alloc.h), and the exported targets' include directories name
#   the prefix's include/ only;
# - examples/host (its own instance and device through libvulkan) runs with the validation layer
#   on, and its frame is checked: the splats hidden behind the near mesh, visible in front of
#   the far one and over the background (tests/install/check_frame.cpp, built in BUILD_DIR as
#   psplat_check_host_frame);
# - examples/volk_host (volk, its own VMA allocator, -fno-exceptions, a jittered projection over
#   frames in flight) must need no libvulkan.so (volk opens it) and exit 0 with validation on,
#   its last frame checked by itself;
# - examples/engine_only, which links psplat::engine alone, configured with ZLIB, TinyGLTF and
#   nlohmann_json disabled, must include none of their headers, need no libvulkan.so, and draw
#   its one splat, checking the frame itself;
# - examples/loaders asks for the component `loaders`, loads the checkerboard and, given a
#   missing file, exits 1 with psplat's sentence naming it; an unknown component must fail with
#   a sentence naming it.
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

# The public headers alone, and include directories in the prefix's include/ only.
headers=$(cd "$work/prefix/include" && find . -type f | sort | tr '\n' ' ')
expected="./psplat/loaders.h ./psplat/psplat.h ./psplat/scene.h ./psplat/settings.h ./psplat/third_party/vk_mem_alloc.h "
[ "$headers" = "$expected" ] || { echo "check_host_example: the package installs the headers '$headers', not '$expected'"; exit 1; }
[ -f "$work/prefix/share/doc/psplat/third_party/vma/LICENSE.txt" ] || { echo "check_host_example: VMA's licence is not installed"; exit 1; }
dirs=$(grep -ho 'INTERFACE_INCLUDE_DIRECTORIES "[^"]*"' "$work/prefix"/lib*/cmake/psplat/psplat*Targets.cmake | sort -u)
[ "$dirs" = 'INTERFACE_INCLUDE_DIRECTORIES "${_IMPORT_PREFIX}/include"' ] ||
  { echo "check_host_example: the exported include directories are not the prefix's include/ alone:"; echo "$dirs"; exit 1; }

# needs_no_libvulkan PROGRAM: the executable itself names no libvulkan.so among its NEEDED
# libraries (it, and psplat in it, reach Vulkan through a loader opened at run time).
needs_no_libvulkan() {
  local needed
  needed=$(readelf -d "$1" | grep -F '(NEEDED)' || true)
  if grep -q 'libvulkan' <<<"$needed"; then
    echo "check_host_example: $(basename "$1") links libvulkan:"; echo "$needed"; exit 1
  fi
}
# Only the installed prefix: the example must not see psplat's source or build tree.
cmake -S "$root/examples/host" -B "$work/build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$work/prefix" >"$work/configure.log" 2>&1 || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/build" >"$work/build.log" 2>&1 || { cat "$work/build.log"; exit 1; }
PSPLAT_VALIDATION=1 "$work/build/psplat_host_example" "$work/frame.png"
"$checker" "$work/frame.png"

# The volk host: no libvulkan.so NEEDED, and its own check of its last frame (exit 0).
cmake -S "$root/examples/volk_host" -B "$work/volk" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$work/prefix" >"$work/volk.log" 2>&1 || { cat "$work/volk.log"; exit 1; }
cmake --build "$work/volk" >>"$work/volk.log" 2>&1 || { cat "$work/volk.log"; exit 1; }
needs_no_libvulkan "$work/volk/psplat_volk_host"
status=0
PSPLAT_VALIDATION=1 "$work/volk/psplat_volk_host" || status=$?
[ "$status" -eq 0 ] || { echo "check_host_example: psplat_volk_host exited with $status, not 0"; exit 1; }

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
needs_no_libvulkan "$work/engine/psplat_engine_consumer"
PSPLAT_VALIDATION=1 "$work/engine/psplat_engine_consumer" >/dev/null

# The optional component: found and linked on its own, and an unknown one refused by name.
cmake -S "$root/examples/loaders" -B "$work/loaders" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$work/prefix" >"$work/loaders.log" 2>&1 || { cat "$work/loaders.log"; exit 1; }
cmake --build "$work/loaders" >>"$work/loaders.log" 2>&1 || { cat "$work/loaders.log"; exit 1; }
count=$("$work/loaders/psplat_loaders_consumer")
[ "$count" = "198204 splats" ] || { echo "check_host_example: the loaders component loaded '$count', not the checkerboard's 198204 splats"; exit 1; }
# A scene that is not there: exit 1 and psplat's sentence naming it, not an exception.
status=0
"$work/loaders/psplat_loaders_consumer" "$work/no-such-scene.json" 2>"$work/missing-scene.txt" || status=$?
[ "$status" -eq 1 ] && grep -qF "$work/no-such-scene.json: no such scene file, and not a built-in scene" "$work/missing-scene.txt" ||
  { echo "check_host_example: loading a missing scene exited $status with '$(cat "$work/missing-scene.txt")'"; exit 1; }
if cmake -S "$root/examples/loaders" -B "$work/unknown" "${generator[@]}" -DPSPLAT_COMPONENT=nosuch \
    -DCMAKE_PREFIX_PATH="$work/prefix" >"$work/unknown.log" 2>&1; then
  echo "check_host_example: find_package(psplat COMPONENTS nosuch) succeeded"; exit 1
fi
grep -q "psplat has no component 'nosuch'" "$work/unknown.log" || { cat "$work/unknown.log"; exit 1; }
echo "check_host_example: public headers alone; host and volk host frames checked; engine alone without ZLIB, TinyGLTF, nlohmann_json or libvulkan; loaders component; unknown component refused"
