#!/usr/bin/python3
"""check_memory_bound.py HAIRSIM PACKAGE OUT_DIR

A run's memory is bounded by its size per frame, not its length: frames
stream to frames.bin as they are made. Runs one scene for 1 s and for 20 s
(31 and 601 frames of 1000 strands x 40 masses, frame 0 included) and
compares the two processes' peak resident memory (wait4's ru_maxrss). Fails
when the long run peaks more than 4 MiB above the short one; frames kept in
memory would add 570 frames x 1000 x 40 x 12 bytes = 261 MiB, more than the
short run's whole peak (checked, so the test can see it: the peak is the
largest over the process's life, reading the package included).
"""
import json
import os
import shutil
import subprocess
import sys

STRANDS, MASSES = 1000, 40
ALLOWED_KIB = 4 * 1024


def peak_kib(hairsim, scene_path, out_dir):
    proc = subprocess.Popen([hairsim, "run", "--scene", scene_path, "--out", out_dir],
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    stderr = proc.stderr.read()
    _, status, usage = os.wait4(proc.pid, 0)
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit("hairsim run failed on %s:\n%s" % (scene_path, stderr.decode(errors="replace")))
    return usage.ru_maxrss  # KiB on Linux


def main(argv):
    if len(argv) != 4:
        sys.exit(__doc__)
    hairsim, package, out = argv[1:]
    os.makedirs(out, exist_ok=True)
    peaks, frame_counts = {}, {}
    for duration in (1.0, 20.0):
        scene = {"package": os.path.abspath(package), "hair": {"strands": STRANDS, "masses": MASSES},
                 "motion": {"preset": "turn", "amplitude_deg": 20, "frequency_hz": 1},
                 "time": {"substeps": 1, "duration_s": duration}, "integrator": "ftl",
                 "forces": {"contact": "projection"}, "collision": {"scalp": "swept"}}
        path = os.path.join(out, "scene_%gs.json" % duration)
        with open(path, "w") as f:
            json.dump(scene, f)
        run_dir = os.path.join(out, "run_%gs" % duration)
        peaks[duration] = peak_kib(hairsim, path, run_dir)
        frames = len(json.load(open(os.path.join(run_dir, "frames.json")))["frames"])
        size = os.path.getsize(os.path.join(run_dir, "frames.bin"))
        if size != frames * STRANDS * MASSES * 12:
            sys.exit("frames.bin holds %d bytes, not %d frames of %d masses" % (size, frames, STRANDS * MASSES))
        frame_counts[duration] = frames
        shutil.rmtree(run_dir)  # 275 MiB for the long run
        print("%g s: %d frames, frames.bin %.1f MiB, peak resident %.1f MiB" %
              (duration, frames, size / 2**20, peaks[duration] / 1024))
    more = frame_counts[20.0] - frame_counts[1.0]
    kept = more * STRANDS * MASSES * 12 / 1024
    growth = peaks[20.0] - peaks[1.0]
    print("peak grew by %.2f MiB over %d more frames (allowed %.0f MiB; keeping them would add %.0f MiB)" %
          (growth / 1024, more, ALLOWED_KIB / 1024, kept / 1024))
    if kept <= peaks[1.0]:
        sys.exit("the test cannot see kept frames: they would add less than the short run's peak")
    if growth > ALLOWED_KIB:
        sys.exit("memory grows with the run's length")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
