#!/usr/bin/python3
"""hairlod's one plotting script: the C++ tools write data, this draws it.

  plot.py roots-study SUMMARY.json OUT.png   root-set uniformity against root count
  plot.py quality DATA.json OUT.png          scalp angle histograms and roots (top, back)
  plot.py collision SUMMARY.json SPEED.png TUNNEL.png
                                             queries/s against disagreement rate; tunnelled share
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STYLE = {
    ("input", "centroid"): dict(color="#c0392b", ls="-", marker="o", label="input triangles, centroid (paper)"),
    ("input", "midpoint"): dict(color="#e67e22", ls="-", marker="s", label="input triangles, midpoint"),
    ("remeshed", "centroid"): dict(color="#2471a3", ls="-", marker="o", label="remeshed, centroid"),
    ("remeshed", "midpoint"): dict(color="#17a589", ls="-", marker="s", label="remeshed, midpoint"),
    ("input", "random"): dict(color="#7f8c8d", ls="--", marker="x", label="uniform random (CGAL)"),
    ("input", "poisson"): dict(color="#000000", ls=":", marker="+", label="Poisson disk (elimination)"),
}
METRICS = [("nn_cv", "nearest-neighbour CV (lower = more even)"),
           ("min_dist_ratio", "min distance / hex spacing (higher = no stacking)"),
           ("clark_evans", "Clark-Evans R (1 random, 2.15 hexagonal)")]


def roots_study(summary_path, out_path):
    s = json.load(open(summary_path))
    heads = [h["name"] for h in s["heads"]]
    fig, axes = plt.subplots(len(heads), len(METRICS), figsize=(5 * len(METRICS), 4 * len(heads)), squeeze=False)
    for r, head in enumerate(heads):
        for c, (key, label) in enumerate(METRICS):
            ax = axes[r][c]
            for (scalp, method), style in STYLE.items():
                rows = sorted((x for x in s["rows"] if x["head"] == head and x["scalp"] == scalp and x["method"] == method),
                              key=lambda x: x["count"])
                if rows:
                    ax.plot([x["count"] for x in rows], [x[key] for x in rows], **style)
            ax.set_xscale("log")
            ax.set_xlabel("roots")
            ax.set_ylabel(label)
            ax.set_title(f"{head}: {key}")
            ax.grid(alpha=0.3)
    axes[0][0].legend(fontsize=8)
    fig.suptitle("Root uniformity: the paper's centroid subdivision on input triangles vs remeshed scalps")
    fig.tight_layout()
    fig.savefig(out_path, dpi=110)


def quality(data_path, out_path):
    d = json.load(open(data_path))
    fig, axes = plt.subplots(1, 3, figsize=(16, 5))
    bins = list(range(0, 62, 2))
    for key, label, color in (("input_min_angles_deg", "input scalp triangles", "#c0392b"),
                              ("scalp_min_angles_deg", "remeshed", "#17a589")):
        values = d[key]
        axes[0].hist(values, bins=bins, alpha=0.6, color=color, label=f"{label} ({len(values)})",
                     weights=[100.0 / len(values)] * len(values))
    axes[0].set_xlabel("smallest angle of each triangle (degrees)")
    axes[0].set_ylabel("share of triangles (%)")
    axes[0].legend()
    axes[0].set_title("Triangle quality")
    head = d["head_points"]
    roots = d["root_points"]
    for ax, (i, j, name) in zip(axes[1:], [(0, 2, "top (x, z)"), (0, 1, "back (x, y)")]):
        if name.startswith("back"):
            hp = [p for p in head if p[2] < d["crown"][2]]
            rp = [p for p in roots if p[2] < d["crown"][2]]
        else:
            hp, rp = head, roots
        ax.scatter([p[i] for p in hp], [p[j] for p in hp], s=0.3, color="#d5b8a0")
        ax.scatter([p[i] for p in rp], [p[j] for p in rp], s=0.3, color="#5b2c0f")
        ax.set_aspect("equal")
        ax.set_title(f"roots seen from the {name}, metres")
        if name.startswith("top"):
            ax.invert_yaxis()
    fig.suptitle(d.get("title", "scalp"))
    fig.tight_layout()
    fig.savefig(out_path, dpi=110)


FAMILIES = [("point_scalp", "mass point against scalp"), ("segment_box", "hair segment against box"),
            ("segment_segment", "segment against segment (contact < 1 mm)"), ("broad_phase", "hair-hair close pairs")]
ZERO_RATE = 1e-6  # where a method with no disagreement is drawn (log axis)


def collision(summary_path, speed_path, tunnel_path):
    s = json.load(open(summary_path))
    rows = [dict(r, referee_row=False) for r in s["methods"]] + [dict(r, referee_row=True) for r in s["fcl"]]
    fig, axes = plt.subplots(2, 2, figsize=(15, 11))
    for ax, (family, title) in zip(axes.flat, FAMILIES):
        names = sorted({r["name"] for r in rows if r["family"] == family})
        colours = plt.cm.tab10.colors + plt.cm.Dark2.colors
        for k, name in enumerate(names):
            pts = [r for r in rows if r["family"] == family and r["name"] == name]
            colour = colours[k % len(colours)]
            marker = "s" if pts[0]["referee_row"] else ("o" if pts[0]["paper"] else "^")
            label = name + (" (FCL/libccd)" if pts[0]["referee_row"] else " (paper)" if pts[0]["paper"] else "")
            for j, r in enumerate(pts):
                total = r["tp"] + r["fp"] + r["fn"] + r["tn"]
                rate = max((r["fp"] + r["fn"]) / total, ZERO_RATE) if total else ZERO_RATE
                # Hollow: it differs only within the tolerance band (touching, grazing, on an edge).
                hollow = r["fp"] + r["fn"] > 0 and r["outside_band"] == 0
                ax.scatter([rate], [r["queries_per_s"]], marker=marker, s=50, alpha=0.85, linewidths=1.5,
                           facecolors="none" if hollow else colour, edgecolors=colour, label=label if j == 0 else None)
        ax.axvline(ZERO_RATE * 1.5, color="#999999", lw=0.8, ls=":")
        ax.text(ZERO_RATE * 1.1, 0.02, "no disagreement", rotation=90, va="bottom", fontsize=7, color="#666666",
                transform=ax.get_xaxis_transform())
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlim(ZERO_RATE * 0.5, 1.5)
        ax.set_title(title + " (one point per query set)")
        ax.set_xlabel("share of answers differing from exact CGAL (hollow: all within the tolerance band)")
        ax.set_ylabel("queries per second (one core)")
        ax.grid(True, which="both", alpha=0.25)
        ax.legend(fontsize=7, loc="best")
    fig.suptitle("Speed against accuracy, all in one run: %d scalp triangles, referee exact CGAL" % s["scalp_faces"],
                 fontsize=10)
    fig.tight_layout(rect=(0, 0, 1, 0.96))
    fig.savefig(speed_path, dpi=100)

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for method in sorted({t["method"] for t in s["tunnelling"]}):
        pts = sorted((t for t in s["tunnelling"] if t["method"] == method), key=lambda t: t["speed_mps"])
        ax.plot([t["speed_mps"] for t in pts], [100 * t["tunnelled_fraction"] for t in pts], marker="o", label=method)
    ax.set_xscale("log")
    ax.set_xlabel("speed of the mass (m/s), one step of dt = %.4f s" % s["dt_s"])
    ax.set_ylabel("masses through the scalp undetected (%)")
    ax.set_title("Tunnelling: discrete against continuous scalp collision")
    ax.grid(True, which="both", alpha=0.25)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(tunnel_path, dpi=100)


def main(argv):
    commands = {"roots-study": (roots_study, 2), "quality": (quality, 2), "collision": (collision, 3)}
    if len(argv) < 2 or argv[1] not in commands or len(argv) != 2 + commands[argv[1]][1]:
        print(__doc__, file=sys.stderr)
        return 2
    commands[argv[1]][0](*argv[2:])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
