#!/usr/bin/env bash
# Run the whole psplat test suite: every test in build/ (render tests on lavapipe with the
# Khronos validation layer on), then the data loaders again under AddressSanitizer and
# UndefinedBehaviorSanitizer in build-sanitize/. Builds what is missing first.
#   ./test.sh                  the default suite: everything but the label exhaustive, so also the
#                              render and GPU tests again at 128 bits (label vector128, docs/ci.md)
#   ./test.sh -L exhaustive    also pass ctest arguments, e.g. a label
set -euo pipefail
cd "$(dirname "$0")"
[ -x build/psplat ] || ./setup.sh --build
cmake --build build -j"$(nproc)"
if [ $# -gt 0 ]; then selection=("$@"); else selection=(-LE exhaustive); fi
ctest --test-dir build --output-on-failure -j"$(nproc)" "${selection[@]}"

cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=Debug -DPSPLAT_SANITIZE=ON -DPSPLAT_BUILD_ENGINE=OFF >/dev/null
cmake --build build-sanitize -j"$(nproc)"
UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 ctest --test-dir build-sanitize --output-on-failure -j"$(nproc)" -L loaders
