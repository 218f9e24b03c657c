#!/bin/sh
# The bangs groom (../shared/assets/grooms) on its own head, from the
# repository root: the head preprocessed as a user would (automatic frame and
# unit), the groom bound (where every root went), left at rest for 3 s with and
# without the sag-free start (and with hair-hair collision at two tolerances),
# turned 60 degrees each way at 1 Hz for 3 s and exported as HAIR files and a
# USD stage, read back by a reader written from the formats' specs, and drawn
# beside the input groom. BUILD and HAIRLOD_ASSETS override the folders.
set -e
B=${BUILD:-build}
A=${HAIRLOD_ASSETS:-../shared/assets}
OUT=results/grooms
W=$B/grooms
mkdir -p $W $OUT
GROOM=$(realpath $A/grooms/Bangs_100.hair)
$B/bin/scalp_tools preprocess --input $A/grooms/Bangs_head.ply --out $W/package
$B/bin/hairsim groom --package $W/package --groom $GROOM
$B/bin/hairsim groom --package $W/package --groom $GROOM --json > $W/binding.json

# scene NAME REST_SHAPE MOTION HAIR_COLLISION TOLERANCE_M OUTPUTS
scene() {
  cat > $W/$1.json <<JSON
{
  "package": "package",
  "groom": {"file": "$GROOM"},
  "hair": {"masses": 32, "rest_shape": "$2"},
  "motion": $3,
  "time": {"frame_s": 0.03333333333333333, "substeps": 2, "duration_s": 3.0},
  "integrator": "ftl",
  "forces": {"contact": "projection"},
  "collision": {"scalp": "swept", "hair": "$4", "hair_tolerance_m": $5},
  "outputs": $6
}
JSON
  $B/bin/hairsim run --scene $W/$1.json --out $W/$1
}
STILL='{"preset": "none"}'
scene rest_sag_free sag_free "$STILL" none 0.002 '{}'
scene rest_geometric geometric "$STILL" none 0.002 '{}'
scene rest_sag_free_hair_2mm sag_free "$STILL" uniform_grid 0.002 '{}'
scene rest_sag_free_hair_0.5mm sag_free "$STILL" uniform_grid 0.0005 '{}'
scene turn sag_free '{"preset": "turn", "amplitude_deg": 60, "frequency_hz": 1}' none 0.002 \
  '{"render_frames": [0, 15, 45], "render_size_px": [480, 480], "hair_files": true, "usda": true,
    "render_views": ["front", "back", "left", "right"]}'
python3 tests/cli/check_groom_export.py $W/turn | tee $W/export_check.txt
cp $W/turn/frame_0000.png $W/turn/frame_0015.png $W/turn/frame_0045.png $W/turn/view_*.png $OUT/
/usr/bin/python3 $OUT/groom_report.py $W $GROOM $OUT
