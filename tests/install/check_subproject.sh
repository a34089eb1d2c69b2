#!/usr/bin/env bash
# Build a host that takes psplat's source tree as a sub-project, run its program and check what
# psplat left in the host (docs/embedding.md):
#   add_subdirectory  tests/install/add_subdirectory: add_subdirectory(<psplat> psplat) and
#                     psplat::engine alone, configured with ZLIB, TinyGLTF and nlohmann_json
#                     disabled (the engine needs none of them)
#   fetch_content     tests/install/fetch_content: FetchContent_Declare(psplat SOURCE_DIR <psplat>),
#                     FetchContent_MakeAvailable, psplat::engine and psplat::loaders
# The host is configured with Ninja and no build type, and only its program is built. Then:
# its build type is still empty; its own file compiles with none of psplat's flags (which
# psplat's files do get); psplat defined its embedded libraries and no program, test, tool or
# benchmark of its own; the program (examples/engine_only/main.cpp) draws one splat with the
# validation layer on and checks the frame. Last, a psplat source folder that does not exist
# must fail the host's configure with the sentence naming it.
#   tests/install/check_subproject.sh add_subdirectory|fetch_content [WORK_DIR]
# WORK_DIR (default: a new temporary folder) is emptied first and removed at the end; ctest
# gives a fixed one in the build tree, so that a compiler launcher (CMAKE_CXX_COMPILER_LAUNCHER
# in the environment, e.g. ccache) finds the objects of the last run.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
way="${1:-}"
case "$way" in
  add_subdirectory) program=psplat_subdirectory_consumer libraries="core engine model"
    options=(-DCMAKE_DISABLE_FIND_PACKAGE_ZLIB=TRUE -DCMAKE_DISABLE_FIND_PACKAGE_TinyGLTF=TRUE
      -DCMAKE_DISABLE_FIND_PACKAGE_nlohmann_json=TRUE) ;;
  fetch_content) program=psplat_fetchcontent_consumer libraries="core engine loaders model" options=() ;;
  *) echo "usage: check_subproject.sh add_subdirectory|fetch_content [WORK_DIR] (not '$way')" >&2; exit 2 ;;
esac
fail() { echo "check_subproject $way: $*" >&2; exit 1; }
command -v ninja >/dev/null || fail "needs ninja (Debian: ninja-build)"
if [ $# -ge 2 ]; then work="$2"; rm -rf "$work"; mkdir -p "$work"; else work="$(mktemp -d "${TMPDIR:-/tmp}/psplat-$way.XXXXXX")"; fi
trap 'rm -rf "$work"' EXIT
launcher=()
[ -n "${CMAKE_CXX_COMPILER_LAUNCHER:-}" ] && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER="$CMAKE_CXX_COMPILER_LAUNCHER")

build="$work/build"
cmake -S "$root/tests/install/$way" -B "$build" -G Ninja -DPSPLAT_SOURCE_DIR="$root" "${launcher[@]}" "${options[@]}" \
  >"$work/configure.log" 2>&1 || { cat "$work/configure.log"; fail "the host's configure failed"; }
cmake --build "$build" --target "$program" >"$work/build.log" 2>&1 || { cat "$work/build.log"; fail "the host's build failed"; }

# The host's state: its build type, its own file's flags, and psplat's targets.
build_type=$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$build/CMakeCache.txt")
[ -z "$build_type" ] || fail "psplat set the host's build type to '$build_type'"
commands=$(ninja -C "$build" -t commands "$program")
host_compile=$(grep -F -e "-c $root/examples/engine_only/main.cpp" <<<"$commands") ||
  fail "no compile command for the host's main.cpp"
psplat_compile=$(grep -m1 -F -e "-c $root/core/" <<<"$commands") || fail "no compile command for a file of psplat's core/"
grep -q -e '-ffp-contract=off' <<<"$psplat_compile" || fail "psplat's own files lost -ffp-contract=off: $psplat_compile"
for flag in -ffp-contract=off -Wall -Wextra -fsanitize; do
  if grep -q -e "$flag" <<<"$host_compile"; then fail "the host's own file compiles with psplat's $flag: $host_compile"; fi
done
targets=$(ninja -C "$build" -t targets all)
found=$(grep -oE 'libpsplat_[a-z_]+\.a:' <<<"$targets" | sed 's/^libpsplat_//; s/\.a:$//' | sort -u | tr '\n' ' ')
[ "$found" = "$libraries " ] || fail "psplat defined the libraries '${found% }', not '$libraries'"
programs=$(grep -E ': CXX_EXECUTABLE_LINKER' <<<"$targets" | sed 's/:.*//' | tr '\n' ' ')
[ "$programs" = "$program " ] || fail "the host's build defines the programs '${programs% }', not its own '$program' alone"

out=$(PSPLAT_VALIDATION=1 "$build/$program") || fail "$program failed its frame check"
echo "check_subproject $way: $out"

# A psplat source folder that does not exist: the configure fails with a sentence naming it.
if cmake -S "$root/tests/install/$way" -B "$work/missing" -G Ninja -DPSPLAT_SOURCE_DIR="$work/no-psplat" \
    >"$work/missing.log" 2>&1; then
  fail "configuring with PSPLAT_SOURCE_DIR=$work/no-psplat succeeded"
fi
# (CMake wraps a message's lines: compare with the whitespace made single spaces.)
tr -s ' \n' '  ' <"$work/missing.log" | grep -qF "PSPLAT_SOURCE_DIR is '$work/no-psplat', which holds no psplat source tree" ||
  { cat "$work/missing.log"; fail "configuring with a missing psplat source folder did not say so"; }
echo "check_subproject $way: libraries $libraries, the host's flags and build type untouched, a missing source refused"
