#!/usr/bin/env python3
"""An interrupted write leaves the previous output whole, or none: never a
broken package or run folder that a later run reads as valid.

check_interrupted.py SCALP_TOOLS HAIRSIM HEAD WORK

For `scalp_tools preprocess` and `hairsim run`, a first run writes OUT
whole. Then the same command, with other parameters so that its output
differs, is
  - sent SIGINT, then SIGTERM, at several points of its run (exit 130 / 143,
    the message says the outputs were left as they were),
  - killed with SIGKILL at the same points (no cleanup can run),
  - run under RLIMIT_FSIZE smaller than its output (a full disk for one
    file: exit 2 naming the file),
and after each, OUT must hold exactly the first run's files, byte for byte,
or, only where the kill fell between the two renames of the commit, no
folder at all; a `.partial-*` folder may be left only by SIGKILL, and the
next run removes it. Finally the new command runs whole and OUT is the new
output, read back by `hairsim run` (a package) or checked against its index.
"""
import hashlib
import json
import os
import resource
import signal
import subprocess
import sys
import time

scalp_tools, hairsim, head, work = sys.argv[1:5]
os.makedirs(work, exist_ok=True)
failures = []


def digest(folder):
    """{relative path: sha256} of every file under folder, or None when it is absent."""
    if not os.path.isdir(folder):
        return None
    out = {}
    for root, _, files in os.walk(folder):
        for f in files:
            p = os.path.join(root, f)
            out[os.path.relpath(p, folder)] = hashlib.sha256(open(p, "rb").read()).hexdigest()
    return out


def leftovers(out):
    parent, base = os.path.split(out)
    return sorted(n for n in os.listdir(parent) if n.startswith(base + ".") and n != base)


def run(cmd, **kw):
    return subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kw)


def timed(cmd):
    start = time.monotonic()
    r = run(cmd)
    return r, time.monotonic() - start


def check(label, ok, detail=""):
    print(("ok   " if ok else "FAIL ") + label + ("" if ok else ": " + detail))
    if not ok:
        failures.append(label)


def interrupt_at(cmd, delay, sig):
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    time.sleep(delay)
    p.send_signal(sig)
    _, err = p.communicate(timeout=120)
    return p.returncode, err


def exercise(name, first_cmd, second_cmd, out, limit_bytes):
    first, t_first = timed(first_cmd)
    check(f"{name}: first run", first.returncode == 0, first.stderr[-400:])
    before = digest(out)
    # The second command's duration sets where the signals fall (a trial run to a scratch folder).
    scratch = out + "_scratch"
    trial, t = timed([a if a != out else scratch for a in second_cmd])
    check(f"{name}: trial run", trial.returncode == 0, trial.stderr[-400:])
    fractions = [0.3, 0.6, 0.9]
    for sig, code in [(signal.SIGINT, 130), (signal.SIGTERM, 143), (signal.SIGKILL, -9)]:
        stopped = 0
        for f in fractions:
            rc, err = interrupt_at(second_cmd, f * t, sig)
            now = digest(out)
            label = f"{name}: {signal.Signals(sig).name} at {f:.2f} of {t:.1f} s (exit {rc})"
            if rc == 0:  # finished before the signal: the new output is whole
                check(label + ", finished first", now is not None and now != before, "no new output")
                before = exercise_reset(first_cmd, out)
                continue
            check(label, rc == code, err[-300:])
            stopped += 1
            check(label + ", output as before", now == before or (now is None and sig == signal.SIGKILL),
                  f"{len(now or {})} files, changed")
            if sig != signal.SIGKILL:
                check(label + ", message", "every output was left as it was" in err, err[-300:])
                check(label + ", nothing left beside", leftovers(out) == [], str(leftovers(out)))
            if now is None:
                before = exercise_reset(first_cmd, out)
        # A signal that came after the command finished tests nothing: at least one must have stopped it.
        check(f"{name}: {signal.Signals(sig).name} stopped {stopped} of {len(fractions)} runs", stopped >= 1, "none")
    # A full disk for one file: every write beyond limit_bytes fails (SIGXFSZ ignored, EFBIG).
    def limit():
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit_bytes, limit_bytes))
    r = run(second_cmd, preexec_fn=limit)
    check(f"{name}: RLIMIT_FSIZE {limit_bytes} bytes, exit 2", r.returncode == 2, f"exit {r.returncode}: {r.stderr[-300:]}")
    check(f"{name}: RLIMIT_FSIZE names the file", "cannot write" in r.stderr, r.stderr[-300:])
    check(f"{name}: RLIMIT_FSIZE output as before", digest(out) == before, "changed")
    check(f"{name}: RLIMIT_FSIZE nothing left beside", leftovers(out) == [], str(leftovers(out)))
    # The next whole run replaces it, and removes what a SIGKILL left.
    final = run(second_cmd)
    check(f"{name}: the next run", final.returncode == 0, final.stderr[-400:])
    check(f"{name}: the next run's output is new", digest(out) not in (None, before), "unchanged")
    check(f"{name}: the next run removed what was left", leftovers(out) == [], str(leftovers(out)))
    return t_first, t


def exercise_reset(first_cmd, out):
    """The first command again (its output is `before` from here on)."""
    r = run(first_cmd)
    check("the first run again", r.returncode == 0, r.stderr[-300:])
    return digest(out)


pkg = os.path.join(work, "package")
pre = [scalp_tools, "preprocess", "--input", head, "--out", pkg, "--roots", "2000"]
pre2 = [scalp_tools, "preprocess", "--input", head, "--out", pkg, "--roots", "3000"]
exercise("preprocess", pre, pre2, pkg, 64 * 1024)

scene = {"package": pkg, "hair": {"strands": 60, "masses": 40}, "integrator": "ftl",
         "motion": {"preset": "nod", "amplitude_deg": 20, "frequency_hz": 1},
         "time": {"duration_s": 1.0}, "collision": {"scalp": "swept", "hair": "none"},
         "outputs": {"frames_every": 1, "render_frames": [3], "render_size_px": [96, 96]}}
for name, duration in [("a", 0.25), ("b", 0.5)]:
    scene["time"]["duration_s"] = duration
    with open(os.path.join(work, f"scene_{name}.json"), "w") as f:
        json.dump(scene, f)
runs = os.path.join(work, "run")
first = [hairsim, "run", "--scene", os.path.join(work, "scene_a.json"), "--out", runs]
second = [hairsim, "run", "--scene", os.path.join(work, "scene_b.json"), "--out", runs]
exercise("hairsim run", first, second, runs, 256 * 1024)
index = json.load(open(os.path.join(runs, "frames.json")))
size = os.path.getsize(os.path.join(runs, "frames.bin"))
per_frame = index["strands"] * index["masses_per_strand"] * 12
check("hairsim run: the final frames.bin is its index's", size == per_frame * len(index["frames"]),
      f"{size} bytes for {len(index['frames'])} frames")

print(f"{len(failures)} failed" if failures else "every interruption left the previous output or none")
sys.exit(1 if failures else 0)
