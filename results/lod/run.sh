#!/usr/bin/env bash
# Levels of detail on the Lee Perry-Smith scan (issue 7): preprocess the scan
# into build/lod/scan_package (100 000 roots), then
#   hairsim plan    the least model for scene.json's camera path (10 000
#                   simulated strands the reference), into this folder
#   hairsim guides  100 000 strands interpolated from 5 000 simulated guides
# From the checkout's top folder: the recorded commands name paths relative to it.
#   results/lod/run.sh
source "$(dirname "$0")/../run_common.sh"
make_package scan
"$bin/hairsim" plan --scene results/lod/scene.json --out results/lod --samples 4 --divisors 1 --divisors 4 \
  --divisors 16 --divisors 64 --divisors 256 > /dev/null
"$bin/hairsim" guides --scene results/lod/scene.json --guides 5000 --render-strands 100000 --render-points 20 \
  --out results/lod/full_head
