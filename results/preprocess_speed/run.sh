#!/usr/bin/env bash
# Whole-preprocess wall time on the Lee Perry-Smith scan for 120k roots, ours
# (remeshed scalp, midpoint subdivision) against the paper's pipeline (the
# input's scalp triangles, centroid subdivision, no remeshing), alternating in
# the same run on the same machine. Writes times.csv and summary.json here.
# A third variant, ours with the axes given (--up +Y --front +Z), times the
# automatic orientation. With --busy a `yes` process keeps one core busy
# throughout (users share their machines): times_busy.csv, summary_busy.json.
#   results/preprocess_speed/run.sh [REPETITIONS] [--busy]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
bin=${HAIRLOD_BIN:-$here/../../build/bin}
scan=${HAIRLOD_ASSETS:-$here/../../../shared/assets}/heads/lee_perry_smith.obj
reps=${1:-5}
suffix=""
if [ "${2:-}" = --busy ]; then
  suffix=_busy
  yes > /dev/null &
  busy=$!
  trap 'kill $busy 2>/dev/null || true' EXIT
fi
[ -x "$bin/scalp_tools" ] || { echo "run.sh: build first (make build): no $bin/scalp_tools" >&2; exit 2; }
[ -f "$scan" ] || { echo "run.sh: no scan at $scan (set HAIRLOD_ASSETS)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"; [ -n "${busy:-}" ] && kill $busy 2>/dev/null || true' EXIT
echo "variant,rep,wall_s,import_s,isolate_s,separate_s,remesh_s,roots_s,uniformity_s,roots,scalp_faces" > "$here/times$suffix.csv"
for rep in $(seq 1 "$reps"); do
  for variant in ours ours_axes paper; do
    args=(--input "$scan" --roots 120000 --out "$work/$variant")
    [ "$variant" = paper ] && args+=(--no-remesh --scheme centroid)
    [ "$variant" = ours_axes ] && args+=(--up +Y --front +Z)
    start=$(date +%s%N)
    "$bin/scalp_tools" preprocess "${args[@]}" > /dev/null 2>&1
    wall_ms=$(( ($(date +%s%N) - start) / 1000000 ))
    /usr/bin/python3 - "$work/$variant/manifest.json" "$variant" "$rep" "$wall_ms" >> "$here/times$suffix.csv" <<'PY'
import json, sys
m = json.load(open(sys.argv[1])); t = m["timings_s"]
print(",".join([sys.argv[2], sys.argv[3], "%.3f" % (int(sys.argv[4]) / 1000)] +
               ["%.4f" % t[k] for k in ("import", "isolate", "separate", "remesh", "roots", "uniformity")] +
               [str(m["roots"]["count"]), str(m["scalp"]["faces"])]))
PY
  done
done
/usr/bin/python3 - "$here/times$suffix.csv" "$here/summary$suffix.json" "$reps" "$suffix" <<'PY'
import csv, json, platform, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))
def med(variant, key): return statistics.median(float(r[key]) for r in rows if r["variant"] == variant)
V = ("ours", "ours_axes", "paper")
s = {"command": "results/preprocess_speed/run.sh %s%s" % (sys.argv[3], " --busy" if sys.argv[4] else ""),
     "core_kept_busy": bool(sys.argv[4]), "machine": platform.processor() or platform.machine(),
     "cpus": __import__("os").cpu_count(), "repetitions": int(sys.argv[3]),
     "median_wall_s": {v: med(v, "wall_s") for v in V},
     "median_stage_s": {v: {k: med(v, k + "_s") for k in ("import", "isolate", "separate", "remesh", "roots", "uniformity")}
                        for v in V},
     "roots": {v: int(next(r["roots"] for r in rows if r["variant"] == v)) for v in V},
     "scalp_faces": {v: int(next(r["scalp_faces"] for r in rows if r["variant"] == v)) for v in V}}
s["wall_ratio_automatic_over_given_axes"] = s["median_wall_s"]["ours"] / s["median_wall_s"]["ours_axes"]
s["wall_ratio_ours_over_paper"] = s["median_wall_s"]["ours"] / s["median_wall_s"]["paper"]
s["under_3_s"] = s["median_wall_s"]["ours"] < 3.0
json.dump(s, open(sys.argv[2], "w"), indent=2)
print(json.dumps(s, indent=2))
PY
