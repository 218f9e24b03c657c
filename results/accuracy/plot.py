"""summary.csv, summary.json and accuracy_vs_cost.png from the runs in DIR (run.sh).

Accuracy from each variant's first round (the frames do not depend on the round); ms a frame the
median over the rounds, and every cost also as a ratio to the scene's `before` variant."""
import csv, json, os, statistics, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from scenes import REFIND_EVERY

src, dst = sys.argv[1], sys.argv[2]
variants = [l.strip() for l in open(os.path.join(src, "variants.txt")) if l.strip()]
rows = []
for v in variants:
    scene, variant = v.split("_", 1)
    rounds = sorted(d for d in os.listdir(src) if d.startswith(v + ".") and os.path.isdir(os.path.join(src, d)))
    ms = [json.load(open(os.path.join(src, d, "frames.json")))["timings_s"]["ms_per_frame"] for d in rounds]
    first = json.load(open(os.path.join(src, rounds[0], "frames.json")))
    a = first["accuracy"]
    rows.append({"scene": scene, "variant": variant, "rounds": len(ms), "ms_per_frame": statistics.median(ms),
                 "max_stretch_pct": 100 * a["max_stretch"], "p99_stretch_pct": 100 * a["max_p99_stretch"],
                 "max_beneath": a["max_beneath_surface"], "frames_with_beneath": a["frames_with_masses_beneath"],
                 "under_tolerance_pct": 100 * a["under_tolerance_share"],
                 "under_tolerance_without_root_pairs_pct": 100 * a["under_tolerance_share_without_root_pairs"],
                 "root_pairs": a["root_pairs_under_tolerance"], "close_pairs_found": a["close_pairs_found"],
                 "energy_max_drift_j": a["energy_max_drift_j"], "frames": first["frames_simulated"],
                 "strands": first["strands"], "masses": first["masses_per_strand"]})
for r in rows:
    base = next(b for b in rows if b["scene"] == r["scene"] and b["variant"] == "before")
    r["cost_vs_before"] = r["ms_per_frame"] / base["ms_per_frame"]
with open(os.path.join(dst, "summary.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
    w.writeheader()
    for r in rows:
        w.writerow({k: (f"{x:.4g}" if isinstance(x, float) else x) for k, x in r.items()})
json.dump({"made_by": sys.argv[3] if len(sys.argv) > 3 else "results/accuracy/run.sh", "rows": rows}, open(os.path.join(dst, "summary.json"), "w"), indent=1)

scenes = sorted({r["scene"] for r in rows}, key=["demo", "table1", "violent"].index)
fig, axes = plt.subplots(1, 3, figsize=(15, 4.5))
for ax, (key, label) in zip(axes, [("max_stretch_pct", "max stretch, % (target <= 1)"),
                                   ("max_beneath", "most masses beneath the surface at a frame's end (target 0)"),
                                   ("under_tolerance_pct", "pairs left under tolerance, % of found (target <= 1)")]):
    for i, sc in enumerate(scenes):
        mine = [r for r in rows if r["scene"] == sc]
        kept = [r for r in mine if r["variant"] == "kept" or r["variant"].startswith("passes_")]
        passes = lambda rs: ", ".join(r["variant"].split("_")[1] for r in rs if "_" in r["variant"])
        if kept:
            ax.plot([r["ms_per_frame"] for r in kept], [r[key] for r in kept], "o-", color=f"C{i}",
                    label=f"{sc}: kept, then {passes(kept)} passes")
        for prefix, style, what in [("held_", "s--", "held (support, 8 sweeps)"),
                                    ("sweep_", "^:", "held + a sweep from the roots"),
                                    ("refind_", "D-.", f"held + pairs found again every {REFIND_EVERY} rounds if one may be missed")]:
            line = [r for r in mine if r["variant"].startswith(prefix)]
            if line:
                ax.plot([r["ms_per_frame"] for r in line], [r[key] for r in line], style, color=f"C{i}", mfc="none",
                        label=f"{sc}: {what} + {passes(line)} passes")
        for r in mine:
            if r["variant"] == "before":
                ax.scatter(r["ms_per_frame"], r[key], marker="x", color=f"C{i}", s=60, label=f"{sc}: before")
            ax.axvline(1.5 * next(b["ms_per_frame"] for b in mine if b["variant"] == "before"), color=f"C{i}",
                       lw=0.6, ls=":")
    ax.set_xscale("log")
    ax.set_yscale("symlog", linthresh=0.1)
    ax.set_ylim(bottom=0)
    ax.set_xlabel("ms a frame (median of the rounds); dotted: 1.5x before")
    ax.set_title(label, fontsize=9)
    ax.grid(alpha=0.3)
axes[0].legend(fontsize=7)
fig.suptitle("Accuracy against cost: before issue 19 (x), lengths kept, then at most N contact passes (the legend)")
fig.tight_layout()
fig.savefig(os.path.join(dst, "accuracy_vs_cost.png"), dpi=110)
for r in rows:
    print(f"{r['scene']:8s} {r['variant']:10s} {r['ms_per_frame']:8.2f} ms ({r['cost_vs_before']:.2f}x)  stretch "
          f"{r['max_stretch_pct']:6.2f} % p99 {r['p99_stretch_pct']:5.2f} %  beneath {r['max_beneath']:4d}  under "
          f"{r['under_tolerance_pct']:6.2f} % ({r['under_tolerance_without_root_pairs_pct']:6.2f} % without root pairs)")
