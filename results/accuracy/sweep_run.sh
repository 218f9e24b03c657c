#!/usr/bin/env bash
# The sweep from the roots (collision.contact_sweep, sim/physics/contact_passes.h)
# beside the held rounds it starts: each scene's before, held_N and sweep_N
# (N 4, 16, 64; results/accuracy/scenes.py), run in turn for three rounds
# (in_turn.sh); then sweep/summary.csv, summary.json, accuracy_vs_cost.png
# and the violent shake's frame 15. Runs from the checkout's top folder.
#   results/accuracy/sweep_run.sh
source "$(dirname "$0")/../run_common.sh"
have_package demo table1 scan
source results/accuracy/in_turn.sh
beside_held sweep results/accuracy/sweep 4 16 64
out=build/accuracy_sweep
# The violent shake's hair at frame 15 (0.5 s): lengths kept, held + 16 rounds, and the sweep first.
for v in kept held_16 sweep_16; do
  /usr/bin/python3 - "$out/violent_$v.json" "$out/violent_${v}_frame15.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
s["time"]["duration_s"], s["outputs"]["render_frames"] = 0.5, [15]
json.dump(s, open(sys.argv[2], "w"), indent=1)
PY
  "$bin/hairsim" run --scene "$out/violent_${v}_frame15.json" --out "$out/violent_${v}_frame15" 2> /dev/null
done
/usr/bin/python3 - "$out" results/accuracy/sweep/violent_frame_15.png <<'PY'
import sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.image as image
import matplotlib.pyplot as plt
fig, axes = plt.subplots(1, 3, figsize=(12, 4.3))
for ax, (v, title) in zip(axes, [("kept", "lengths kept, no hair-hair"), ("held_16", "held + 16 rounds"),
                                 ("sweep_16", "held + the sweep + 16 rounds")]):
    ax.imshow(image.imread(f"{sys.argv[1]}/violent_{v}_frame15/frame_0015.png"))
    ax.set_title(title, fontsize=10)
    ax.axis("off")
fig.suptitle("The scan under the violent shake (60 deg, 3 Hz), frame 15 (0.5 s): 1 000 chains without bending")
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=70)
PY
