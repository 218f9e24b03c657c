#!/usr/bin/env bash
# Issue 18's full head and every strand: the Lee Perry-Smith scan preprocessed to 150 000 roots,
# then hairsim bench scale: the machine's memory bandwidth (STREAM copy and triad), the full head
# (5 000 guides x 32 masses simulated, 150 000 strands x 32 points interpolated into GL-ready
# buffers written in place), the same beside one busy process (--contend 1), and the sweep of
# strand counts 1 000 to 150 000 both ways (guides + interpolation, every strand simulated), under
# the swept and the SDF-grid colliders. Writes results/scale/scale.json, scale.md, scale.png.
# Runs from the checkout's top folder (about 15 minutes here).
#   results/scale/run.sh [extra bench options]
source "$(dirname "$0")/../run_common.sh"
"$bin/scalp_tools" preprocess --input "$scan" --roots 150000 --out build/scale/scan_package > /dev/null
"$bin/hairsim" bench scale --package build/scale/scan_package --out results/scale --contend 1 "$@"
