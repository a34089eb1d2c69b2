#!/usr/bin/env bash
# Records tests/hwmodel/data/advise_checkerboard.json again: psplat hw advise's stats for the
# full checkerboard (256 x 256) with the settings AdviseExhaustive reads it with (policy exact,
# nearest-even rounding, tolerance 1), written over the recorded file. `git diff` then shows
# every row that changed. See README.md beside it for when to.
#   tests/hwmodel/data/record_advice.sh [BUILD_DIR]     (default: build)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="${1:-$here/../../../build}"
[ -x "$build/psplat" ] || { echo "record_advice: $build/psplat is missing; build psplat first" >&2; exit 1; }
"$build/psplat" hw advise checkerboard --policy exact --rounding nearest-even --tolerance 1 \
  --stats "$here/advise_checkerboard.json"
