"""Each integrator with contacts: stretch, masses beneath the scalp and hair pairs left, against cost.

The bench (stability.csv) has no collision; this part runs Table 1's scene (results/accuracy/scenes.py:
100 strands x 80 masses on the 104-triangle scalp, scalp and hair-hair collision, projection response,
the gentle shake) through `hairsim run` for every integrator at 1, 8 and 128 substeps a 1/30 s frame,
and follow-the-leader also with 16 contact passes, three rounds in turn. Accuracy is the run's own
report (sim/physics/accuracy.h); ms a frame the median of the rounds, and a ratio to ftl at one substep
in the same command. A run that blows up is kept, with the frame it stopped at.

  python3 results/stability/contact.py BIN_DIR   (from the checkout's top folder; contact_run.sh)
  python3 results/stability/contact.py --plot    (the chart again from contact.json)
"""
import csv, json, os, statistics, subprocess, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "accuracy"))
from scenes import scenes  # noqa: E402

INTEGRATORS = ["paper", "verlet", "implicit_euler", "xpbd", "ftl"]
SUBSTEPS = [1, 8, 128]
ROUNDS = 3


def name(i, n, p):
    return f"{i}_{n}" + (f"_passes_{p}" if p else "")


def run(bin_dir):
    """Every run in turn, ROUNDS times; contact.csv and contact.json; the rows."""
    work = os.path.join("build", "stability_contact")
    os.makedirs(work, exist_ok=True)
    base = scenes(".")["table1"]
    runs = [(i, n, 0) for i in INTEGRATORS for n in SUBSTEPS] + [("ftl", n, 16) for n in SUBSTEPS]

    for i, n, p in runs:
        s = json.loads(json.dumps(base))
        s["integrator"], s["time"]["substeps"] = i, n
        s["collision"]["contact_passes"] = p
        s["outputs"] = {"render_frames": []}
        json.dump(s, open(os.path.join(work, name(i, n, p) + ".json"), "w"), indent=1)

    results = {name(*r): [] for r in runs}
    for round_ in range(ROUNDS):
        for r in runs:
            v = name(*r)
            out = os.path.join(work, f"{v}.{round_}")
            print(f"round {round_ + 1}: {v}", file=sys.stderr)
            p = subprocess.run([os.path.join(bin_dir, "hairsim"), "run", "--scene", os.path.join(work, v + ".json"),
                                "--out", out], capture_output=True, text=True)
            if p.returncode == 0:
                results[v].append(json.load(open(os.path.join(out, "frames.json"))))
            else:
                results[v].append({"failed": p.stderr.strip().splitlines()[-1]})

    rows = []
    for i, n, p in runs:
        got = results[name(i, n, p)]
        row = {"integrator": i, "substeps": n, "dt_s": base["time"]["frame_s"] / n, "contact_passes": p}
        if "failed" in got[0]:
            msg = got[0]["failed"]
            row.update(finite=False, failure=msg[msg.find("blew up"):] if "blew up" in msg else msg)
        else:
            a = got[0]["accuracy"]
            row.update(finite=True, failure="", ms_per_frame=statistics.median(g["timings_s"]["ms_per_frame"] for g in got),
                       max_stretch_pct=100 * a["max_stretch"], p99_stretch_pct=100 * a["max_p99_stretch"],
                       max_beneath=a["max_beneath_surface"], frames_with_beneath=a["frames_with_masses_beneath"],
                       entered_around=a["entered_around_border"], entered_after_parent=a["entered_after_parent"],
                       entered_through=a["entered_through_surface"],
                       under_tolerance_pct=100 * a["under_tolerance_share"])
        rows.append(row)
    ref = next(r for r in rows if r["integrator"] == "ftl" and r["substeps"] == 1 and r["contact_passes"] == 0)
    for r in rows:
        if r["finite"]:
            r["cost_vs_ftl_1"] = r["ms_per_frame"] / ref["ms_per_frame"]
    fields = ["integrator", "substeps", "dt_s", "contact_passes", "finite", "ms_per_frame", "cost_vs_ftl_1", "max_stretch_pct",
              "p99_stretch_pct", "max_beneath", "frames_with_beneath", "entered_around", "entered_after_parent", "entered_through",
              "under_tolerance_pct",
              "failure"]
    with open("results/stability/contact.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{r[k]:.4g}" if isinstance(r.get(k), float) else r.get(k, "")) for k in fields})
    json.dump({"made_by": "results/stability/contact_run.sh", "scene": "results/accuracy/scenes.py table1", "rows": rows},
              open("results/stability/contact.json", "w"), indent=1)

    return rows


def plot(rows):
    """stretch_penetration_vs_cost.png, and the rows printed."""
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.5))
    labels = {"paper": "paper (semi-implicit Euler)", "verlet": "velocity Verlet", "implicit_euler": "implicit Euler",
              "xpbd": "XPBD (4 sweeps)", "ftl": "follow-the-leader", "ftl_passes": "follow-the-leader, 16 contact passes"}
    for ax, (key, title) in zip(axes, [("max_stretch_pct", "max stretch, %"),
                                       ("max_beneath", "most masses beneath the scalp at a frame's end"),
                                       ("under_tolerance_pct", "hair pairs left under tolerance, % of found")]):
        for c, (k, label) in enumerate(labels.items()):
            mine = [r for r in rows if r["integrator"] == k.split("_passes")[0] and (r["contact_passes"] > 0) == k.endswith("passes")]
            ok = [r for r in mine if r["finite"]]
            ax.plot([r["ms_per_frame"] for r in ok], [r[key] for r in ok], "o-", color=f"C{c}", label=label)
            for r in ok:
                ax.annotate(str(r["substeps"]), (r["ms_per_frame"], r[key]), fontsize=7, xytext=(3, 3), textcoords="offset points")
        ax.set_xscale("log")
        ax.set_yscale("symlog", linthresh=0.1)
        ax.set_ylim(bottom=0)
        ax.set_xlabel("ms a frame (label: substeps a 1/30 s frame)")
        ax.set_title(title, fontsize=9)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    blew = ", ".join(f"{r['integrator']} at {r['substeps']}" for r in rows if not r["finite"])
    fig.suptitle("Table 1's scene with contacts, per integrator: accuracy against cost" + (f" (blew up: {blew})" if blew else ""),
                 fontsize=10)
    fig.tight_layout()
    fig.savefig("results/stability/stretch_penetration_vs_cost.png", dpi=110)
    for r in rows:
        if r["finite"]:
            print(f"{r['integrator']:15s} {r['substeps']:4d} passes {r['contact_passes']:2d}  {r['ms_per_frame']:8.2f} ms "
                  f"({r['cost_vs_ftl_1']:.2f}x)  stretch {r['max_stretch_pct']:8.3g} %  beneath {r['max_beneath']:4d} "
                  f"(came in around {r['entered_around']}, after a parent {r['entered_after_parent']}, through "
                  f"{r['entered_through']})  pairs left "
                  f"{r['under_tolerance_pct']:6.2f} %")
        else:
            print(f"{r['integrator']:15s} {r['substeps']:4d} passes {r['contact_passes']:2d}  {r['failure']}")


if __name__ == "__main__":
    plot(json.load(open("results/stability/contact.json"))["rows"] if sys.argv[1] == "--plot" else run(sys.argv[1]))
