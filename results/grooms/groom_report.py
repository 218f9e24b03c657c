#!/usr/bin/env python3
"""The groom study's report (results/grooms/run.sh): the binding, the rest
test with and without the sag-free start, the head turn, the export check,
and a picture of the input groom beside the simulated one.

usage: groom_report.py WORK_DIR GROOM.hair OUT_DIR"""
import json
import os
import struct
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "tests", "cli"))
from check_groom_export import read_hair  # the reader written from the HAIR spec

work, groom_path, out = sys.argv[1:4]


def frames_of(run):
    index = json.load(open(os.path.join(run, "frames.json")))
    n = index["strands"] * index["masses_per_strand"]
    x = np.fromfile(os.path.join(run, "frames.bin"), dtype=np.float32).reshape(-1, n, 3).astype(float)
    return index, x


def movement_mm(run):
    """Each mass's largest distance from its frame-0 place over the run: median and max, mm."""
    index, x = frames_of(run)
    far = np.linalg.norm(x - x[0], axis=2).max(axis=0)
    return {"median_mm": float(np.median(far) * 1e3), "max_mm": float(far.max() * 1e3),
            "ms_per_frame": index["timings_s"]["ms_per_frame"],
            "pairs_under_tolerance": index["accuracy"]["pairs_under_tolerance"],
            "max_beneath_surface": index["accuracy"]["max_beneath_surface"]}


binding = json.load(open(os.path.join(work, "binding.json")))
binding["groom"] = os.path.basename(binding["groom"])  # no machine's path in committed results
rest = {name: movement_mm(os.path.join(work, "rest_" + name))
        for name in ["sag_free", "geometric", "sag_free_hair_2mm", "sag_free_hair_0.5mm"]}
turn_index, turn = frames_of(os.path.join(work, "turn"))
acc = turn_index["accuracy"]
# After the turn the head is back where it started (1 - cos over whole periods): the style's recovery.
back = np.linalg.norm(turn[-1] - turn[0], axis=1)
check = open(os.path.join(work, "export_check.txt")).read().strip()
summary = {"binding": binding, "rest_3s": rest,
           "turn": {"max_stretch": acc["max_stretch"], "max_beneath_surface": acc["max_beneath_surface"],
                    "ms_per_frame": turn_index["timings_s"]["ms_per_frame"], "frames": turn_index["frames_simulated"],
                    "last_frame_from_frame_0_mm": {"median": float(np.median(back) * 1e3), "max": float(back.max() * 1e3)}},
           "export_check": check}
json.dump(summary, open(os.path.join(out, "grooms.json"), "w"), indent=2)

rows = {"sag_free": "sag-free start, scalp contact", "geometric": "without (the style as rest), scalp contact",
        "sag_free_hair_2mm": "sag-free, + hair-hair 2 mm tolerance", "sag_free_hair_0.5mm": "sag-free, + hair-hair 0.5 mm tolerance"}
md = ["# The bangs groom on its head (`results/grooms/run.sh`)", "",
      "Referee for the rest test: the simulator's own positions against frame 0 (the groom as bound); "
      "for the export: `tests/cli/check_groom_export.py`, a reader written from the HAIR and USD text specs.", "",
      "## Binding", "",
      "| strands in file | on the scalp | on the head | off | too short | kept | root to head median / max |",
      "|---|---|---|---|---|---|---|",
      "| %d | %d | %d | %d | %d | %d | %.2f / %.2f mm |" % (
          binding["strands_in_file"], binding["on_scalp"], binding["on_head"], binding["off"], binding["too_short"],
          binding["kept"], binding["root_to_head_mm"]["median"], binding["root_to_head_mm"]["max"]), "",
      "## At rest for 3 s (target: 1 mm median, 5 mm max)", "",
      "| start | median | max | pairs under tolerance (summed) | ms a frame |", "|---|---|---|---|---|"]
for name, label in rows.items():
    r = rest[name]
    md.append("| %s | %.4f mm | %.4f mm | %d | %.3f |" % (label, r["median_mm"], r["max_mm"], r["pairs_under_tolerance"], r["ms_per_frame"]))
md += ["", "## Head turn (60 deg and back at 1 Hz, 3 s)", "",
       "max stretch %.2e, at most %d masses beneath the head, %.3f ms a frame. With the head back at its start "
       "(frame %d), the masses are %.2f mm median, %.2f mm max from where they were at frame 0." % (
           acc["max_stretch"], acc["max_beneath_surface"], turn_index["timings_s"]["ms_per_frame"],
           turn_index["frames"][-1]["index"], np.median(back) * 1e3, back.max() * 1e3), "",
       "## Export", "", "`" + check + "`", "",
       "![input groom and simulated](bangs.png)", ""]
open(os.path.join(out, "grooms.md"), "w").write("\n".join(md))

# The input groom in the head frame (the package's head_from_file) beside frame 0 and the turned frame.
manifest = json.load(open(os.path.join(work, "package", "manifest.json")))
m = np.array(manifest["frame"]["head_from_file"])[:3, :3]
counts, xyz = read_hair(groom_path)
pts = np.array(xyz).reshape(-1, 3) @ m.T
strands_in, first = [], 0
for c in counts:
    strands_in.append(pts[first:first + c])
    first += c
masses = turn_index["masses_per_strand"]
by_index = {f["index"]: k for k, f in enumerate(turn_index["frames"])}
panels = [("input groom (%d strands, %d points)" % (len(counts), len(pts)), strands_in)]
for frame, label in [(0, "bound and resampled, frame 0"), (15, "turned 60 deg, frame 15"), (90, "back, frame 90")]:
    x = turn[by_index[frame]]
    panels.append(("simulated: " + label, [x[s:s + masses] for s in range(0, len(x), masses)]))
fig, axes = plt.subplots(2, len(panels), figsize=(4 * len(panels), 8))
for col, (title, strands) in enumerate(panels):
    for row, (a, b, names) in enumerate([(0, 1, ("x (m)", "y (m)")), (2, 1, ("z (m, front)", "y (m)"))]):
        ax = axes[row][col]
        for s in strands:
            ax.plot(s[:, a], s[:, b], lw=0.6, color="saddlebrown")
        ax.set_aspect("equal")
        ax.set_xlabel(names[0])
        ax.set_ylabel(names[1])
        if row == 0:
            ax.set_title(title, fontsize=9)
fig.suptitle("Bangs groom (CT2Hair via hairutil): front view (top), side view (bottom), head frame / world")
fig.tight_layout()
fig.savefig(os.path.join(out, "bangs.png"), dpi=90)
print("wrote %s/grooms.md, grooms.json, bangs.png" % out)
