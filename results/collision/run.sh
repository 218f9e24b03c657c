#!/usr/bin/env bash
# The collision study on the Lee Perry-Smith scan: preprocess it (default
# parameters) into build/collision/scan, then compare-collision into this
# folder, from the checkout's top folder (the recorded command names paths
# relative to it). Writes accuracy.csv, summary.json, disagreements.jsonl,
# speed_vs_accuracy.png, tunnelling.png here.
#   results/collision/run.sh [extra compare-collision options]
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=${HAIRLOD_BIN:-build/bin}
scan=${HAIRLOD_ASSETS:-../shared/assets}/heads/lee_perry_smith.obj
[ -x "$bin/scalp_tools" ] || { echo "run.sh: build first (make build): no $bin/scalp_tools" >&2; exit 2; }
[ -f "$scan" ] || { echo "run.sh: no scan at $scan (set HAIRLOD_ASSETS)" >&2; exit 2; }
"$bin/scalp_tools" preprocess --input "$scan" --out build/collision/scan > /dev/null
"$bin/scalp_tools" compare-collision --package build/collision/scan --out results/collision "$@"
