#!/usr/bin/env bash
# The pairs found again during the rounds (collision.contact_refind 8,
# sim/physics/contact_passes.h) beside the held rounds without it: each
# scene's before, held_N and refind_N (N 16, 64; results/accuracy/scenes.py),
# run in turn for three rounds (in_turn.sh); then refind/summary.csv,
# summary.json and accuracy_vs_cost.png. With --busy-core, the same with one
# core kept busy by another process (a shared machine), into refind/busy_core/.
# Runs from the checkout's top folder.
#   results/accuracy/refind_run.sh [--busy-core]
source "$(dirname "$0")/../run_common.sh"
have_package demo table1 scan
source results/accuracy/in_turn.sh
dst=results/accuracy/refind
if [ "${1:-}" = --busy-core ]; then
  dst=$dst/busy_core made_by="results/accuracy/refind_run.sh --busy-core"
  (while :; do :; done) &
  busy=$!
  trap 'kill $busy' EXIT
fi
beside_held refind "$dst" 16 64
