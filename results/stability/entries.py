"""How masses get beneath the scalp in Table 1's scene at small steps (results/stability/README.md).

Table 1's scene (results/accuracy/scenes.py: collision with the scalp only, the paper's) run through
`hairsim run` at 64 substeps a 1/30 s frame, and with every step a frame (1/1920 s for 1 s, 1/3840 s
for 3 s, the latter also without hair-hair collision), so that the path between two frames is one
step's. Each run's accuracy report tells the masses newly beneath by their straight path since the
last frame (sim/physics/accuracy.h, AccuracyTrack): around the scalp's border, through it after a
parent beneath it, or through it on their own. Then the 64-substep run with the whole head as the
surface. Writes entries.md.

  python3 results/stability/entries.py BIN_DIR   (from the checkout's top folder; entries_run.sh)
"""
import json, os, subprocess, sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "accuracy"))
from scenes import scenes  # noqa: E402

RUNS = [  # name, frame_s, substeps, duration_s, hair-hair collision, surface
    ("64 substeps a 1/30 s frame, 1 s", 1 / 30, 64, 1.0, "uniform_grid", "scalp"),
    ("every step a frame, 1/1920 s, 1 s", 1 / 1920, 1, 1.0, "uniform_grid", "scalp"),
    ("every step a frame, 1/3840 s, 3 s", 1 / 3840, 1, 3.0, "uniform_grid", "scalp"),
    ("every step a frame, 1/3840 s, 3 s, no hair-hair collision", 1 / 3840, 1, 3.0, "none", "scalp"),
    ("64 substeps a 1/30 s frame, 1 s, the whole head as the surface", 1 / 30, 64, 1.0, "uniform_grid", "head"),
]


def main(bin_dir):
    work = os.path.join("build", "stability_entries")
    os.makedirs(work, exist_ok=True)
    base = scenes(".")["table1"]
    rows = []
    for k, (name, frame_s, substeps, duration, hair, surface) in enumerate(RUNS):
        s = json.loads(json.dumps(base))
        s["time"] = {"frame_s": frame_s, "substeps": substeps, "duration_s": duration}
        s["collision"]["hair"], s["collision"]["surface"] = hair, surface
        # Every frame is measured; only every 128th step is written (frames.bin would be 1.1 GB).
        s["outputs"] = {"render_frames": [], "frames_every": 1 if substeps > 1 else 128}
        path = os.path.join(work, f"run_{k}.json")
        json.dump(s, open(path, "w"), indent=1)
        print(name, file=sys.stderr)
        p = subprocess.run([os.path.join(bin_dir, "hairsim"), "run", "--scene", path, "--out", path[:-5]],
                           capture_output=True, text=True, check=True)
        a = json.load(open(os.path.join(path[:-5], "frames.json")))["accuracy"]
        lifted = [line for line in p.stderr.splitlines() if "roots lay inside" in line]
        rows.append((name, a["max_beneath_surface"], a["frames_with_masses_beneath"], a["entered_around_border"],
                     a["entered_after_parent"], a["entered_through_surface"],
                     lifted[0].split("hairsim run: ")[1].split(" (")[0] if lifted else "none"))
    with open("results/stability/entries.md", "w") as f:
        f.write("Table 1's scene (results/accuracy/scenes.py), made by results/stability/entries_run.sh. Masses newly "
                "beneath the surface, by their straight path since the last frame (head frame).\n\n"
                "| run | most beneath at a frame | frames with any | came in around | after a parent | through on its own "
                "| roots moved out |\n|---|---|---|---|---|---|---|\n")
        for r in rows:
            f.write("| " + " | ".join(str(v) for v in r) + " |\n")
    print(open("results/stability/entries.md").read())


if __name__ == "__main__":
    main(sys.argv[1])
