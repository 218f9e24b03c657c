# Sourced by results/accuracy/run.sh, sweep_run.sh and refind_run.sh (after run_common.sh, with the
# packages made).
#   in_turn RUNS OUT MADE_BY   runs the variants RUNS/variants.txt names (RUNS/NAME.json, from
#                              results/accuracy/scenes.py) in turn for three rounds, so every variant
#                              meets the same machine, into RUNS/NAME.ROUND; then OUT/summary.csv,
#                              summary.json and accuracy_vs_cost.png (plot.py), recorded as made by MADE_BY
#   beside_held KIND OUT N...  in_turn on each scene's before, held_N and KIND_N, in
#                              build/accuracy_OUT (results/accuracy/OUT's folders joined by _), recorded as
#                              made by $made_by (default: KIND_run.sh)
in_turn() {
  local runs=$1 dst=$2 made_by=$3
  mkdir -p "$dst"
  for round in 1 2 3; do
    while read -r v; do
      echo "round $round: $v" >&2
      "$bin/hairsim" run --scene "$runs/$v.json" --out "$runs/$v.$round" 2> "$runs/$v.$round.log"
    done < "$runs/variants.txt"
  done
  /usr/bin/python3 results/accuracy/plot.py "$runs" "$dst" "$made_by"
}

beside_held() {
  local kind=$1 dst=$2 name=${2#results/accuracy/}
  local runs=build/accuracy_${name//\//_}
  shift 2
  mkdir -p "$runs"
  /usr/bin/python3 results/accuracy/scenes.py . "$runs" > /dev/null
  for scene in demo table1 violent; do
    echo "${scene}_before"
    for n in "$@"; do echo "${scene}_held_$n"; echo "${scene}_${kind}_$n"; done
  done > "$runs/variants.txt"
  in_turn "$runs" "$dst" "${made_by:-results/accuracy/${kind}_run.sh}"
}
