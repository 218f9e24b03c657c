#!/usr/bin/env bash
# The collision study on the Lee Perry-Smith scan: preprocess it (default
# parameters) into a temporary package, then compare-collision into this
# folder. Writes accuracy.csv, summary.json, disagreements.jsonl,
# speed_vs_accuracy.png, tunnelling.png here.
#   results/collision/run.sh [extra compare-collision options]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
bin=${HAIRLOD_BIN:-$here/../../build/bin}
scan=${HAIRLOD_ASSETS:-$here/../../../shared/assets}/heads/lee_perry_smith.obj
[ -x "$bin/scalp_tools" ] || { echo "run.sh: build first (make build): no $bin/scalp_tools" >&2; exit 2; }
[ -f "$scan" ] || { echo "run.sh: no scan at $scan (set HAIRLOD_ASSETS)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$bin/scalp_tools" preprocess --input "$scan" --out "$work/scan" > /dev/null
"$bin/scalp_tools" compare-collision --package "$work/scan" --out "$here" "$@"
