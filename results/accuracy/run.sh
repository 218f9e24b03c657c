#!/usr/bin/env bash
# Issue 19's accuracy against cost: three scenes (results/accuracy/scenes.py),
# each before issue 19 and with its fixes, the variants run in turn, three
# rounds, so every variant meets the same machine (in_turn.sh); then summary.csv,
# summary.json and accuracy_vs_cost.png (plot.py). Runs from the checkout's
# top folder; makes the packages it needs (as results/table1 and results/lod do).
#   results/accuracy/run.sh
source "$(dirname "$0")/../run_common.sh"
have_package demo table1 scan
source results/accuracy/in_turn.sh
mkdir -p build/accuracy
/usr/bin/python3 results/accuracy/scenes.py . > build/accuracy/variants.txt
in_turn build/accuracy results/accuracy results/accuracy/run.sh
