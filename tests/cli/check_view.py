#!/usr/bin/python3
"""check_view.py LOG.jsonl SHOT.png FRAMES: the viewer's scripted run under Xvfb
showed every level as the camera zoomed out, timed its frames, and its last
frame has the hair, the head and the overlay's text on it."""
import json
import sys

from PIL import Image

log, shot, frames = sys.argv[1], sys.argv[2], int(sys.argv[3])
rows = [json.loads(line) for line in open(log)]
assert len(rows) == frames, f"{len(rows)} frames logged, {frames} asked"
for level in ("strands", "clusters", "strips"):
    shown = sum(1 for r in rows if r[level] > 0)
    assert shown > 0, f"no frame drew {level}"
    print(f"{level}: in {shown} of {frames} frames")
assert rows[0]["strands"] > 0 and rows[-1]["strips"] > 0, "near frames should be strands and far ones strips"
assert all(r["ms"] > 0 and r["sim_ms"] >= 0 for r in rows), "frame times missing"
print("mean frame %.1f ms (sim %.1f, geometry %.1f, draw %.1f)" % tuple(
    sum(r[k] for r in rows) / len(rows) for k in ("ms", "sim_ms", "geometry_ms", "draw_ms")))

img = Image.open(shot).convert("RGB")
w, h = img.size
px = img.load()
hair = head = text = 0
for y in range(h):
    for x in range(w):
        r, g, b = px[x, y]
        if r > b + 25 and r < 200:
            hair += 1
        elif abs(r - b) < 12 and 60 < r < 235:
            head += 1
for y in range(5, 50):  # the overlay's two lines at the top left
    for x in range(5, min(w, 400)):
        if sum(px[x, y]) < 3 * 60:
            text += 1
print(f"screenshot {w}x{h}: hair {hair} px, head {head} px, overlay text {text} px")
assert hair > 20, "no hair in the screenshot"
assert head > 20, "no head in the screenshot"
assert text > 300, "no overlay text in the screenshot"
