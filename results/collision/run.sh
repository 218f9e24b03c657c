#!/usr/bin/env bash
# The collision study on the Lee Perry-Smith scan: preprocess it (default
# parameters) into build/collision/scan, then compare-collision into this
# folder, from the checkout's top folder (the recorded command names paths
# relative to it). Writes accuracy.csv, summary.json, disagreements.jsonl,
# speed_vs_accuracy.png, tunnelling.png here.
#   results/collision/run.sh [extra compare-collision options]
source "$(dirname "$0")/../run_common.sh"
"$bin/scalp_tools" preprocess --input "$scan" --out build/collision/scan > /dev/null
"$bin/scalp_tools" compare-collision --package build/collision/scan --out results/collision "$@"
