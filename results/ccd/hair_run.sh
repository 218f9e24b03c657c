#!/usr/bin/env bash
# Issue 15's hair-hair continuous contact in whole scenes: the accuracy study's three scenes
# (results/accuracy/scenes.py, their default variant "kept") with collision.hair_continuous false and
# true, in turn, three rounds, so both meet the same machine; each run's last lines into
# results/ccd/hair_continuous.txt. The violent shake runs its first 0.2 s only (6 frames): with the
# continuous check it takes about 20 s a frame. Runs from the checkout's top folder; makes the
# packages it needs.
#   results/ccd/hair_run.sh
source "$(dirname "$0")/../run_common.sh"
have_package demo table1 scan
mkdir -p build/accuracy
/usr/bin/python3 results/accuracy/scenes.py . > /dev/null
out=results/ccd/hair_continuous.txt
: > "$out"
for round in 1 2 3; do
  for scene in demo table1 violent; do
    for continuous in false true; do
      v="${scene}_kept_continuous_$continuous"
      /usr/bin/python3 - "$scene" "$continuous" > "build/accuracy/$v.json" <<'PY'
import json, sys
s = json.load(open(f"build/accuracy/{sys.argv[1]}_kept.json"))
s["collision"]["hair_continuous"] = sys.argv[2] == "true"
if sys.argv[1] == "violent":
    s["time"]["duration_s"] = 0.2
print(json.dumps(s, indent=1))
PY
      echo "round $round: $v" >&2
      "$bin/hairsim" run --scene "build/accuracy/$v.json" --out "build/accuracy/$v" 2> "build/accuracy/$v.log"
      { echo "round $round $v"; grep "^hairsim run: [0-9]* strands\|accuracy:\|hair_continuous:" "build/accuracy/$v.log" | sed 's/; wrote .*//'; } >> "$out"
    done
  done
done
