#!/usr/bin/env bash
# Regenerates scenes/images/, the renders scenes/README.md shows, from the scene files. Run from
# the repository root with a built psplat (default ./build/psplat; or pass its path), the Debian
# packages' data installed (./setup.sh --data) and ../shared/data beside the repository.
set -euo pipefail
cd "$(dirname "$0")/.."
psplat=${1:-./build/psplat}
mkdir -p scenes/images
for scene in checkerboard terrain head_ct confocal_nuclei; do
  $psplat render scenes/$scene.json -o scenes/images/$scene.png --stats scenes/images/$scene.stats.json
done
echo "images written to scenes/images on $(grep -o '"device": "[^"]*"' scenes/images/head_ct.stats.json)"
