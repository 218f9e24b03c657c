#!/usr/bin/python3
"""hairlod's one plotting script: the C++ tools write data, this draws it.

  plot.py roots-study SUMMARY.json OUT.png   root-set uniformity against root count
  plot.py quality DATA.json OUT.png          scalp angle histograms and roots (top, back)
  plot.py collision SUMMARY.json SPEED.png TUNNEL.png
                                             queries/s against disagreement rate; tunnelled share
  plot.py stability SUMMARY.json MAP.png ACCURACY.png
                                             stable/unstable map per integrator; error against cost
  plot.py lod PLAN.json OUT.png              LOD plan: image error against cost per camera sample
  plot.py ccd SUMMARY.json OUT.png           CCD benchmark: ns a query against false positives per file
  plot.py scale SCALE.json OUT.png           ms a frame against strand count: guides drawn, every strand simulated
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.patches  # noqa: E402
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


VERDICTS = [("stable", "#27ae60", "stable"), ("energy", "#8e44ad", "energy above the reference's"),
            ("stretch", "#e67e22", "stretch >= limit"), ("nan", "#2c3e50", "NaN / overflow")]
METHOD_COLOURS = ["#c0392b", "#2471a3", "#17a589", "#d4ac0d", "#7d3c98", "#000000", "#7f8c8d", "#e67e22"]


def dt_label(dt):
    return "1/%d" % round(1 / dt)


def percent(x):
    return "%.0f%%" % (100 * x) if x < 100 else "%.0e%%" % (100 * x)


def stability_map(s, path):
    dts, ks = s["dts_s"], s["stiffnesses_n_per_m"]
    methods = [m["name"] for m in s["methods"]]
    limit = s["stretch_limit"]
    ref_stretch = {r["stiffness_n_per_m"]: r["max_stretch"] for r in s["references"]}
    colour = {v: c for v, c, _ in VERDICTS}
    cols = min(4, len(methods))
    rows_n = (len(methods) + cols - 1) // cols
    fig, axes = plt.subplots(rows_n, cols, figsize=(4.6 * cols, 4.2 * rows_n), squeeze=False)
    for ax, name in zip(axes.flat, methods):
        for r in s["rows"]:
            if r["method"] != name:
                continue
            i, j = dts.index(r["dt_s"]), ks.index(r["stiffness_n_per_m"])
            ax.add_patch(matplotlib.patches.Rectangle((i - 0.5, j - 0.5), 1, 1, color=colour[r["verdict"]]))
            flags = "".join(f for f, ok in (("S", r["stretch_ok"]), ("E", r["energy_ok"])) if not ok)
            text = "NaN\n%.2fs" % (r["steps_run"] * r["dt_s"]) if not r["finite"] else (flags or "ok") + "\n" + percent(r["max_stretch"])
            ax.text(i, j, text, ha="center", va="center", fontsize=6.5, color="white")
        for j, k in enumerate(ks):
            if ref_stretch[k] >= limit:  # the converged springs themselves stretch too far
                ax.add_patch(matplotlib.patches.Rectangle((-0.5, j - 0.5), len(dts), 1, fill=False, hatch="//",
                                                          edgecolor="#ffffff", lw=0, alpha=0.5))
        ax.set_xlim(-0.5, len(dts) - 0.5)
        ax.set_ylim(-0.5, len(ks) - 0.5)
        ax.set_xticks(range(len(dts)), [dt_label(d) for d in dts], fontsize=7)
        ax.set_yticks(range(len(ks)), ["%.0e\n(ref %s)" % (k, percent(ref_stretch[k])) for k in ks], fontsize=7)
        ax.set_xlabel("time step (s)")
        ax.set_ylabel("spring stiffness (N/m)")
        ax.set_title(name)
    for ax in list(axes.flat)[len(methods):]:
        ax.axis("off")
    handles = [matplotlib.patches.Patch(color=c, label=label) for _, c, label in VERDICTS]
    handles.append(matplotlib.patches.Patch(facecolor="#bbbbbb", hatch="//", label="reference stretches too"))
    fig.legend(handles=handles, loc="lower right", fontsize=8, title="cell: failed checks (S stretch, E energy),\nmax stretch")
    sc = s["scenario"]
    fig.suptitle("Stability over %g s: %d strands x %d masses, head shaking %g deg at %g Hz; stable = finite, stretch < %s, "
                 "energy <= reference max + %.1e J" % (sc["duration_s"], sc["strands"], sc["masses"], sc["shake_deg"],
                                                       sc["shake_hz"], percent(limit), s["energy_tolerance_j"]), fontsize=9)
    fig.tight_layout(rect=(0, 0, 1, 0.96))
    fig.savefig(path, dpi=100)


def stability_accuracy(s, path):
    ks = s["stiffnesses_n_per_m"]
    methods = [m["name"] for m in s["methods"]]
    cols = min(3, len(ks))
    rows_n = (len(ks) + cols - 1) // cols
    fig, axes = plt.subplots(rows_n, cols, figsize=(5.2 * cols, 4.3 * rows_n), squeeze=False)
    for ax, k in zip(axes.flat, ks):
        for c, name in enumerate(methods):
            pts = sorted((r for r in s["rows"] if r["method"] == name and r["stiffness_n_per_m"] == k
                          and r["error_mean_m"] is not None and r["error_mean_m"] < 1.0), key=lambda r: r["cost_s_per_sim_s"])
            if not pts:
                continue
            colour = METHOD_COLOURS[c % len(METHOD_COLOURS)]
            ax.plot([r["cost_s_per_sim_s"] for r in pts], [r["error_mean_m"] for r in pts], color=colour, lw=1, label=name)
            for r in pts:
                ax.scatter([r["cost_s_per_sim_s"]], [r["error_mean_m"]], s=28, edgecolors=colour,
                           facecolors=colour if r["stable"] else "none", zorder=3)
        ref = next(r for r in s["references"] if r["stiffness_n_per_m"] == k)
        check = [d for d in ref["check_difference_m"] if d is not None]
        if check:
            ax.axhline(sum(check) / len(check), color="#999999", ls=":", lw=1)
            ax.text(0.01, sum(check) / len(check), " reference check", transform=ax.get_yaxis_transform(), fontsize=7,
                    color="#666666", va="bottom")
        ax.axvline(1.0, color="#999999", ls="--", lw=0.8)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_title("k = %.0e N/m (reference: Verlet, dt %.2g s)" % (k, ref["dt_s"]), fontsize=9)
        ax.set_xlabel("cost: wall s per simulated s (one core; dashed: real time)")
        ax.set_ylabel("RMS distance to the reference (m)")
        ax.grid(True, which="both", alpha=0.25)
        ax.legend(fontsize=7, loc="best")
    for ax in list(axes.flat)[len(ks):]:
        ax.axis("off")
    fig.suptitle("Accuracy against cost, one point per time step (filled: stable, hollow: failed a check; errors >= 1 m "
                 "and NaN left out); error = mean over t = %s s" % ", ".join("%g" % t for t in s["sample_times_s"]),
                 fontsize=9)
    fig.tight_layout(rect=(0, 0, 1, 0.96))
    fig.savefig(path, dpi=100)


def stability(summary_path, map_path, accuracy_path):
    s = json.load(open(summary_path))
    stability_map(s, map_path)
    stability_accuracy(s, accuracy_path)


LEVEL_STYLE = {"strands": dict(color="#8e5b2b", marker="o"), "clusters": dict(color="#2471a3", marker="s"),
               "strips": dict(color="#17a589", marker="^")}


def lod(plan_path, out_path):
    p = json.load(open(plan_path))
    samples, cands = p["samples"], p["candidates"]
    fig, axes = plt.subplots(1, len(samples), figsize=(4.2 * len(samples), 4.2), squeeze=False, sharey=True)
    for ax, s in zip(axes[0], samples):
        for level, style in LEVEL_STYLE.items():
            pts = [(c["cost_ms"], 100 * s["whole_error"][i], c["guides"]) for i, c in enumerate(cands) if c["level"] == level]
            ax.plot([x for x, _, _ in pts], [y for _, y, _ in pts], ls="-", lw=0.8, label=level, **style)
            for x, y, g in pts:
                ax.annotate(str(g), (x, y), textcoords="offset points", xytext=(4, 3), fontsize=7, color=style["color"])
        ax.plot([s["plan_cost_ms"]], [100 * s["plan_error"]], marker="*", ms=16, color="#c0392b", ls="none",
                label="plan (regions mixed)")
        ax.axhline(100 * p["budget"], color="#c0392b", ls=":", lw=1, label="budget")
        ax.set_xscale("log")
        ax.set_title("camera %.2f m (frame %d)\nplan saves %.0f %%" % (s["camera_distance_m"], s["frame"], 100 * s["saved"]),
                     fontsize=9)
        ax.set_xlabel("cost: simulation + geometry, ms per frame")
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("image error against all %d strands, %%" % p["reference_strands"])
    axes[0][0].legend(fontsize=7, loc="upper right")
    fig.suptitle("Level of detail: cost against image error, one point per level and simulated skeleton count "
                 "(labels); referee: the all-strands render", fontsize=10)
    fig.tight_layout()
    fig.savefig(out_path, dpi=110)


def ccd(summary_path, out_path):
    """Per file of the CCD benchmark and method: ns a query against false positives; false negatives marked."""
    s = json.load(open(summary_path))
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5))
    colours = {"hairlod": "#2471a3", "hairlod_doubles": "#7f8c8d", "fcl_polynomial": "#e67e22",
               "fcl_conservative_advancement": "#8e44ad"}
    for ax, kind in zip(axes, ["edge-edge", "vertex-face"]):
        for method, colour in colours.items():
            rows = [r for r in s["files"] if r["kind"] == kind and r["method"] == method and r["queries_fit"] > 0]
            t = s["totals"][method][kind]
            fit = "" if t["queries_fit"] == t["queries"] else f" ({t['queries_fit']} of {t['queries']} fit)"
            ax.scatter([r["ns_per_query"] for r in rows], [r["fp"] for r in rows], color=colour, s=30,
                       label=f"{method}{fit}: {t['fn']} FN, {t['fp']} FP, median file "
                             f"{t['median_file_ns_per_query'] / 1e3:.2f} us")
            for r in rows:
                if r["fn"] > 0:
                    ax.scatter(r["ns_per_query"], r["fp"], marker="x", color="#c0392b", s=80)
                if method == "hairlod":
                    ax.annotate(r["file"].split("/")[0], (r["ns_per_query"], r["fp"]), fontsize=6, xytext=(3, 3),
                                textcoords="offset points")
        ax.set_xscale("log")
        ax.set_xlabel("ns a query (mean over the file)")
        ax.set_ylabel("false positives in the file")
        ax.set_title(f"{kind}", fontsize=9)
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
    fig.suptitle("CCD on the CCD benchmark's files, against its exact truth (red x: a file with false negatives)",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(out_path, dpi=110)


def scale(summary_path, out_path):
    s = json.load(open(summary_path))
    fig, ax = plt.subplots(figsize=(8, 5.5))
    colours = {"swept": "#c0392b", "sdf_grid": "#2471a3"}
    for c in s["colliders"]:
        colour = colours.get(c["collider"], "#7f8c8d")
        last = c["every_strand"][-1]
        name = "%s (%.1f %% of masses beneath the scalp at the end)" % (
            c["collider"], 100.0 * last["beneath_at_end"] / (last["strands_simulated"] * last["masses"]))
        for key, label, style in [("guides_sweep", "guides (count / 30) + every strand interpolated into buffers",
                                   dict(marker="o", ls="-")),
                                  ("every_strand", "every strand simulated", dict(marker="s", ls="--"))]:
            runs = c[key]
            counts = [r["render_strands"] or r["strands_simulated"] for r in runs]
            med = [r["frame"]["median_ms"] for r in runs]
            ax.plot(counts, med, color=colour, label="%s: %s" % (name, label), **style)
            ax.fill_between(counts, med, [r["frame"]["max_ms"] for r in runs], color=colour, alpha=0.12)
        fh = c["full_head"]
        ax.plot([fh["render_strands"]], [fh["frame"]["median_ms"]], marker="*", ms=16, color=colour, ls="none",
                label="%s: full head, %d guides, %d strands drawn" % (c["collider"], fh["strands_simulated"],
                                                                    fh["render_strands"]))
    ax.axhline(1000 / 30, color="#555", ls="--", lw=1)
    ax.text(1000, 1000 / 30 * 1.08, "30 frames/s", color="#555")
    ax.axhline(200, color="#555", ls=":", lw=1)
    ax.text(1000, 200 * 1.08, "5 frames/s", color="#555")
    ax.set_xscale("log")
    ax.set_yscale("log")
    fh = s["colliders"][0]["full_head"]
    ax.set_xlabel("strands drawn (%d points; %d masses a simulated skeleton)" % (fh["render_points"], fh["masses"]))
    ax.set_ylabel("ms a frame (median; band up to the max)")
    ax.set_title("%s, %d threads; memory triad %.1f GB/s" % (s["machine"]["cpu"], s["machine"]["threads"],
                                                              s["bandwidth"]["triad_gb_per_s"]), fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    fig.savefig(out_path, dpi=110)


def main(argv):
    commands = {"roots-study": (roots_study, 2), "quality": (quality, 2), "collision": (collision, 3), "ccd": (ccd, 2), "scale": (scale, 2),
                "stability": (stability, 3), "lod": (lod, 2)}
    if len(argv) < 2 or argv[1] not in commands or len(argv) != 2 + commands[argv[1]][1]:
        print(__doc__, file=sys.stderr)
        return 2
    commands[argv[1]][0](*argv[2:])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
