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
# The checkerboard at 512x512, and the band beyond k (--show-k puts k at row 285; the sheet
# begins at row 254) magnified four times, rows 255-284, columns 192-319, where the difference
# is easy to miss at README size.
for aa in none swan; do
  $psplat render checkerboard --aa $aa --size 512x512 -o $out/checkerboard512_$aa.png
  ./build/psplat_png_crop $out/checkerboard512_$aa.png 192 255 128 30 4 $out/checkerboard_beyond_k_$aa.png
done
# Fig. 8: the terrain (a DEM with an elevation colour map; the paper's had a photograph).
# Fig. 10: the confocal stack (cubic kernel, transfer function t = F(gradient, density)).
# The data scenes' files: two Debian packages' (./setup.sh --data) and the shared confocal stack.
cranium=/usr/share/doc/invesalius-examples/examples/Cranium.inv3
jacksboro=/usr/share/matplotlib/mpl-data/sample_data/jacksboro_fault_dem.npz
# The confocal stack's file, wherever scenes/confocal_nuclei.json finds it (no package carries it).
confocal=scenes/$(sed -n 's/.*"file": *"\([^"]*\)".*/\1/p' scenes/confocal_nuclei.json)
if [ -f $jacksboro ] && [ -f $confocal ]; then
  for aa in none swan; do
    $psplat render scenes/terrain.json --aa $aa -o $out/terrain_$aa.png 2>/dev/null
    $psplat render scenes/confocal_nuclei.json --aa $aa -o $out/confocal_$aa.png 2>/dev/null
    # Fig. 11: a fly-through of the volume, one column per frame, a quarter voxel a frame
    # along the view.
    $psplat flythrough scenes/confocal_nuclei.json --aa $aa --frames 60 --step 0,0.17,0.18 --rows 230:280 \
      -o $out/flythrough_confocal_$aa.png --stats $out/flythrough_confocal_$aa.json 2>/dev/null
    $psplat flythrough scenes/terrain.json --aa $aa --frames 60 --step 0,-1.2,7.4 --rows 120:170 \
      -o $out/flythrough_terrain_$aa.png --stats $out/flythrough_terrain_$aa.json 2>/dev/null
  done
fi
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
if [ -f $cranium ]; then
  $psplat render scenes/head_ct.json -o $out/head_ct_ellipsoids.png 2>/dev/null
  $psplat render scenes/head_ct.json --spheres -o $out/head_ct_spheres.png 2>/dev/null
fi
# The speed/accuracy trade (docs/tradeoff.md): the checkerboard's schemes, mappings and table
# sizes on the device; its accumulation formats through the hardware model, by bits per pixel;
# the schemes against a Gaussian-filtered ground truth; and the data scenes at 128x128.
$psplat tradeoff checkerboard --size 128x128 --sweep aa=none,swan,ewa,mip footprint=plane,exact lut=16,4096 \
  --frames 3 --tolerance 0.08 --json $out/tradeoff_checkerboard.json --plot $out/tradeoff_checkerboard.png \
  > $out/tradeoff_checkerboard.md 2>/dev/null
$psplat tradeoff checkerboard --size 128x128 --sweep aa=none,swan accum=unorm8,unorm10,unorm12,unorm16,fp16,fp32 \
  --cost bits --tolerance 0.08 --json $out/tradeoff_checkerboard_accum.json \
  --plot $out/tradeoff_checkerboard_accum.png > $out/tradeoff_checkerboard_accum.md 2>/dev/null
$psplat tradeoff checkerboard --size 128x128 --ref-filter gaussian --sweep aa=none,swan,ewa,mip --frames 3 \
  --json $out/tradeoff_checkerboard_gaussian.json > $out/tradeoff_checkerboard_gaussian.md 2>/dev/null
if [ -f $cranium ] && [ -f $jacksboro ] && [ -f $confocal ]; then
  for scene in terrain head_ct confocal_nuclei; do
    $psplat tradeoff scenes/$scene.json --size 128x128 --ref-samples 4 --sweep aa=none,swan,ewa footprint=plane,exact \
      --frames 3 --json $out/tradeoff_$scene.json --plot $out/tradeoff_$scene.png > $out/tradeoff_$scene.md 2>/dev/null
  done
fi
echo "figures written to $out on $(grep -o '"device": "[^"]*"' $out/checkerboard_swan.json)"
