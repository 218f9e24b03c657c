#!/usr/bin/env bash
# Issue 15's continuous collision on the public CCD benchmark's part in ../shared/assets/ccd:
# results.csv, summary.json, speed_vs_false_positives.png. Runs from the checkout's top folder.
#   results/ccd/run.sh
source "$(dirname "$0")/../run_common.sh"
queries=${HAIRLOD_ASSETS:-../shared/assets}/ccd
[ -d "$queries" ] || { echo "run.sh: the CCD queries are missing: $queries (set HAIRLOD_ASSETS)" >&2; exit 2; }
"$bin/scalp_tools" ccd-benchmark --queries "$queries" --out results/ccd
