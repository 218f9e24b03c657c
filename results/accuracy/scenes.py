"""The three scenes of issue 19 and their variants, written into build/accuracy/.

  demo        make demo's scene (assets/scenes/demo_shake.json) with the drape it had then: 300 strands,
              shake 40 deg at 1.5 Hz
  table1      Table 1's fast row as a scene: 100 strands x 80 masses on the 104-triangle scalp, collision
              with the scalp only (the paper's), one substep, the gentle shake (20 deg at 1 Hz)
  violent     the scan's package, 1000 strands x 80 masses, shake 60 deg at 3 Hz, the whole head

Variants: before (keep_lengths false: ftl's scalp response pushed along the normal, as before issue 19),
kept (keep_lengths true, the default), kept with 4, 16 and 64 contact passes at most, and those
with hair held on hair (hair_support: 8 sweeps before each substep), and those held with the rounds
started by a sweep from the roots (contact_sweep), and those held with the pairs found again every
8 rounds when one may be missed (contact_refind); results/accuracy/sweep_run.sh and refind_run.sh run
these beside the held ones.
Writes into build/accuracy/, or the folder given after the checkout's top.
results/stability/contact.py imports scenes() for its integrators.
"""
import json, os, sys


def scenes(top):
    """The scenes by name, with packages named relative to build/<study>/."""
    demo = json.load(open(os.path.join(top, "assets/scenes/demo_shake.json")))
    demo["package"] = "../demo/package"
    # As it was when this study ran (issue 19): the paper's drape, before the default became combed (issue 16).
    demo["hair"]["style"] = "drape"
    demo["outputs"].pop("render_views", None)
    common = {"integrator": "ftl", "forces": {"contact": "projection", "coulomb_mu": 0.3}}
    hair = {"strands": 100, "masses": 80, "length_m": 0.25, "strand_mass_kg": 0.001, "stiffness_n_per_m": 500}
    table1 = dict(common, package="../table1/package", hair=hair,
                  motion={"preset": "shake", "amplitude_deg": 20, "frequency_hz": 1},
                  time={"frame_s": 1 / 30, "substeps": 1, "duration_s": 3.0},
                  collision={"scalp": "swept", "surface": "scalp", "hair": "uniform_grid", "hair_tolerance_m": 0.002})
    violent = dict(common, package="../lod/scan_package", hair=dict(hair, strands=1000),
                   motion={"preset": "shake", "amplitude_deg": 60, "frequency_hz": 3},
                   time={"frame_s": 1 / 30, "substeps": 2, "duration_s": 2.0},
                   collision={"scalp": "swept", "surface": "head", "hair": "uniform_grid", "hair_tolerance_m": 0.002})
    return {"demo": demo, "table1": table1, "violent": violent}


# name: (keep_lengths, contact_passes, hair_support sweeps); SWEPT's also with contact_sweep, REFOUND's
# with contact_refind REFIND_EVERY
VARIANTS = {"before": (False, 0, 0), "kept": (True, 0, 0), "passes_4": (True, 4, 0), "passes_16": (True, 16, 0),
            "passes_64": (True, 64, 0), "held_4": (True, 4, 8), "held_16": (True, 16, 8), "held_64": (True, 64, 8)}
SWEPT = {f"sweep_{n}": VARIANTS[f"held_{n}"] for n in (4, 16, 64)}
REFOUND = {f"refind_{n}": VARIANTS[f"held_{n}"] for n in (16, 64)}
REFIND_EVERY = 8

if __name__ == "__main__":
    top = sys.argv[1] if len(sys.argv) > 1 else "."
    out = sys.argv[2] if len(sys.argv) > 2 else os.path.join(top, "build", "accuracy")
    os.makedirs(out, exist_ok=True)
    for name, scene in scenes(top).items():
        for v, (keep, passes, support) in dict(VARIANTS, **SWEPT, **REFOUND).items():
            s = json.loads(json.dumps(scene))
            s["collision"]["keep_lengths"], s["collision"]["contact_passes"] = keep, passes
            s["collision"]["hair_support"] = support
            if v in SWEPT:
                s["collision"]["contact_sweep"] = True
            if v in REFOUND:
                s["collision"]["contact_refind"] = REFIND_EVERY
            s.setdefault("outputs", {})["render_frames"] = []
            json.dump(s, open(os.path.join(out, f"{name}_{v}.json"), "w"), indent=1)
            if v in VARIANTS:  # run.sh's list (in_turn.sh names its own)
                print(f"{name}_{v}")
