#!/usr/bin/env bash
# A bounded fuzz run of every loader: builds the libFuzzer targets with clang in build-fuzz/
# (AddressSanitizer and UndefinedBehaviorSanitizer on) and runs each from the corpus in
# tests/fuzz/corpus/<loader>, for RUNS inputs or SECONDS seconds, whichever comes first. The
# repository's corpus is only read: what the fuzzer adds goes to a scratch folder. Fails if
# any loader crashes, leaks, hangs (10 s on one input) or reports undefined behaviour; the
# input that did it is left in the scratch folder, whose name is printed.
#   tests/fuzz/run.sh [RUNS [SECONDS]]     defaults: 200000 inputs, 60 s per loader
# Needs clang and its runtime (apt-get install clang libclang-rt-14-dev); .ci/run installs them.
set -euo pipefail
cd "$(dirname "$0")/../.."
runs=${1:-200000}
seconds=${2:-60}

for tool in clang clang++; do
  command -v "$tool" >/dev/null || { echo "fuzz: $tool not found (apt-get install clang libclang-rt-14-dev)" >&2; exit 2; }
done
CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPSPLAT_FUZZ=ON \
  -DPSPLAT_SANITIZE=ON -DPSPLAT_BUILD_ENGINE=OFF -DPSPLAT_BUILD_TESTS=ON >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target psplat_fuzz_nrrd psplat_fuzz_nifti psplat_fuzz_inv3 psplat_fuzz_npz \
  psplat_fuzz_ply psplat_fuzz_spz psplat_fuzz_splat psplat_fuzz_gltf

scratch=$(mktemp -d "${TMPDIR:-/tmp}/psplat-fuzz.XXXXXX")
echo "fuzz: up to $runs inputs or $seconds s per loader; new inputs and any failing one go to $scratch"
failed=()
for loader in nrrd nifti inv3 npz ply spz splat gltf; do
  mkdir -p "$scratch/$loader"
  options=(-runs="$runs" -max_total_time="$seconds" -max_len=4096 -timeout=10 -print_final_stats=1
           -artifact_prefix="$scratch/$loader-")
  [ "$loader" = nifti ] && options+=(-dict=tests/fuzz/nifti.dict)
  start=$SECONDS
  if UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 build-fuzz/psplat_fuzz_$loader "${options[@]}" \
       "$scratch/$loader" "tests/fuzz/corpus/$loader" >"$scratch/$loader.log" 2>&1; then
    echo "fuzz: $loader passed in $((SECONDS - start)) s: $(grep -E '^stat::number_of_executed_units' "$scratch/$loader.log" | awk '{print $2}') inputs"
  else
    echo "fuzz: $loader FAILED after $((SECONDS - start)) s; the end of $scratch/$loader.log:"
    tail -40 "$scratch/$loader.log"
    failed+=("$loader")
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: failed: ${failed[*]} (inputs in $scratch; rerun one with build-fuzz/psplat_fuzz_<loader> FILE)" >&2
  exit 1
fi
rm -rf "$scratch"
