#!/usr/bin/python3
"""check_plan.py DIR: hairsim plan's output holds together: every sample's
plan is within the budget by its measured error, costs no more than all
strands, and the files are there."""
import json
import os
import sys

d = sys.argv[1]
p = json.load(open(os.path.join(d, "plan.json")))
for f in ("plan.md", "cost_error.png", "levels.png", "samples.png"):
    assert os.path.getsize(os.path.join(d, f)) > 0, f
cands = p["candidates"]
assert cands[0]["level"] == "strands" and cands[0]["guides"] == p["reference_strands"]
assert all(c["sim_ms"] > 0 and c["build_ms"] > 0 for c in cands)
for s in p["samples"]:
    assert s["whole_error"][0] == 0, "the reference against itself"
    assert all(e > 0 for e in s["whole_error"][1:]), "a candidate drew exactly the reference"
    assert s["plan_error"] <= p["budget"], (s["frame"], s["plan_error"])
    assert s["plan_cost_ms"] <= s["reference_cost_ms"] + 1e-9
    print("frame %d at %.2f m: plan error %.4f (budget %.4f), cost %.2f of %.2f ms, %s" % (
        s["frame"], s["camera_distance_m"], s["plan_error"], p["budget"], s["plan_cost_ms"],
        s["reference_cost_ms"], ", ".join("%s %s %d" % (c["region"], c["level"], c["guides"]) for c in s["choice"])))
