#!/usr/bin/python3
"""compare-collision's outputs: every file there, summary.json with the keys
the issue names, every exact method 0 disagreements outside the band, and the
continuous scalp test 0 tunnelled masses at every speed."""
import json
import os
import sys

d = sys.argv[1]
for f in ("accuracy.csv", "summary.json", "disagreements.jsonl", "speed_vs_accuracy.png", "tunnelling.png"):
    assert os.path.getsize(os.path.join(d, f)) > 0 or f == "disagreements.jsonl", f + " missing or empty"
s = json.load(open(os.path.join(d, "summary.json")))
keys = {"name", "query_set", "exact", "tp", "fp", "fn", "tn", "queries_per_s"}
for part in ("methods", "fcl"):
    assert s[part], part + " is empty"
    for r in s[part]:
        assert keys <= r.keys(), "%s row lacks %s" % (part, keys - r.keys())
        assert r["tp"] + r["fp"] + r["fn"] + r["tn"] > 0 and r["queries_per_s"] > 0, r
families = {r["family"] for r in s["methods"]}
assert families == {"point_scalp", "segment_box", "segment_segment", "broad_phase"}, families
bad = [(r["name"], r["query_set"], r["outside_band"]) for r in s["methods"] if r["exact"] and r["outside_band"]]
assert not bad, "exact methods disagree with exact CGAL outside the band: %s" % bad
speeds = {t["speed_mps"] for t in s["tunnelling"]}
assert min(speeds) <= 0.1 and max(speeds) >= 50, speeds
leaks = [t for t in s["tunnelling"] if t["method"] == "continuous_swept" and t["tunnelled"]]
assert not leaks, "continuous collision let masses through: %s" % leaks
assert all(t["crossed"] > 0 for t in s["tunnelling"]), "a speed had no crossing paths"
print("summary ok: %d method rows, %d FCL rows, %d tunnelling rows" % (len(s["methods"]), len(s["fcl"]), len(s["tunnelling"])))
