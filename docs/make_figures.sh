#!/usr/bin/env bash
# Regenerates the figures under docs/figures/ that the engine's documents show. Run from the
# repository root after ./setup.sh; every figure in docs/ names this script and its device.
set -euo pipefail
cd "$(dirname "$0")/.."
out=docs/figures
mkdir -p "$out"
psplat=./build/psplat

# Fig. 7: the checkerboard, standard splatting above, the paper's anti-aliasing below, with
# the line at depth k.
$psplat render checkerboard --aa none --show-k -o $out/checkerboard_none.png --stats $out/checkerboard_none.json
$psplat render checkerboard --aa swan --show-k -o $out/checkerboard_swan.png --stats $out/checkerboard_swan.json
$psplat render checkerboard --aa none --kernel cubic -o $out/checkerboard_cubic_none.png
$psplat render checkerboard --aa swan --kernel cubic -o $out/checkerboard_cubic_swan.png
# Fig. 9: one column per frame of a fly-through along the sheet, rows near the horizon.
for aa in none swan; do
  $psplat flythrough checkerboard --aa $aa --frames 80 --step 0.25,0,0 --rows 126:176 \
    -o $out/flythrough_$aa.png --stats $out/flythrough_$aa.json 2>/dev/null
done
# Fig. 13 and Section 6: the footprint mappings' error over angle and distance (the tables of
# docs/kernels.md are this program's output) and the footprints at 0-45 degrees.
./build/psplat_footprint_error --image $out/footprint_mappings.png > $out/footprint_error.md 2>/dev/null
# The head CT (0.957 x 0.957 x 1.5 mm voxels) with per-axis ellipsoidal kernels, and as psplat
# drew it before it had them (each kernel its bounding sphere, --spheres).
if [ -f ../shared/data/ct_head.nrrd ]; then
  $psplat render scenes/head_ct.json -o $out/head_ct_ellipsoids.png 2>/dev/null
  $psplat render scenes/head_ct.json --spheres -o $out/head_ct_spheres.png 2>/dev/null
fi
echo "figures written to $out on $(grep -o '"device": "[^"]*"' $out/checkerboard_swan.json)"
