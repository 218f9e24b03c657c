#!/usr/bin/env bash
# Whole-preprocess wall time on the Lee Perry-Smith scan for 120k roots, ours
# (remeshed scalp, midpoint subdivision) against the paper's pipeline (the
# input's scalp triangles, centroid subdivision, no remeshing), alternating in
# the same run on the same machine. Writes times.csv and summary.json here.
#   results/preprocess_speed/run.sh [REPETITIONS]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
bin=${HAIRLOD_BIN:-$here/../../build/bin}
scan=${HAIRLOD_ASSETS:-$here/../../../shared/assets}/heads/lee_perry_smith.obj
reps=${1:-5}
[ -x "$bin/scalp_tools" ] || { echo "run.sh: build first (make build): no $bin/scalp_tools" >&2; exit 2; }
[ -f "$scan" ] || { echo "run.sh: no scan at $scan (set HAIRLOD_ASSETS)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "variant,rep,wall_s,import_s,isolate_s,separate_s,remesh_s,roots_s,uniformity_s,roots,scalp_faces" > "$here/times.csv"
for rep in $(seq 1 "$reps"); do
  for variant in ours paper; do
    args=(--input "$scan" --roots 120000 --out "$work/$variant")
    [ "$variant" = paper ] && args+=(--no-remesh --scheme centroid)
    start=$(date +%s%N)
    "$bin/scalp_tools" preprocess "${args[@]}" > /dev/null 2>&1
    wall_ms=$(( ($(date +%s%N) - start) / 1000000 ))
    /usr/bin/python3 - "$work/$variant/manifest.json" "$variant" "$rep" "$wall_ms" >> "$here/times.csv" <<'PY'
import json, sys
m = json.load(open(sys.argv[1])); t = m["timings_s"]
print(",".join([sys.argv[2], sys.argv[3], "%.3f" % (int(sys.argv[4]) / 1000)] +
               ["%.4f" % t[k] for k in ("import", "isolate", "separate", "remesh", "roots", "uniformity")] +
               [str(m["roots"]["count"]), str(m["scalp"]["faces"])]))
PY
  done
done
/usr/bin/python3 - "$here/times.csv" "$here/summary.json" "$reps" <<'PY'
import csv, json, platform, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))
def med(variant, key): return statistics.median(float(r[key]) for r in rows if r["variant"] == variant)
s = {"command": "results/preprocess_speed/run.sh %s" % sys.argv[3], "machine": platform.processor() or platform.machine(),
     "cpus": __import__("os").cpu_count(), "repetitions": int(sys.argv[3]),
     "median_wall_s": {v: med(v, "wall_s") for v in ("ours", "paper")},
     "median_stage_s": {v: {k: med(v, k + "_s") for k in ("import", "isolate", "separate", "remesh", "roots", "uniformity")}
                        for v in ("ours", "paper")},
     "roots": {v: int(next(r["roots"] for r in rows if r["variant"] == v)) for v in ("ours", "paper")},
     "scalp_faces": {v: int(next(r["scalp_faces"] for r in rows if r["variant"] == v)) for v in ("ours", "paper")}}
s["wall_ratio_ours_over_paper"] = s["median_wall_s"]["ours"] / s["median_wall_s"]["paper"]
s["under_3_s"] = s["median_wall_s"]["ours"] < 3.0
json.dump(s, open(sys.argv[2], "w"), indent=2)
print(json.dumps(s, indent=2))
PY
