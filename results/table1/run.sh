#!/usr/bin/env bash
# The paper's Table 1 on the synthetic head with its scalp remeshed to about
# 104 triangles (the paper's scalp: 104 triangles): preprocess into
# build/table1/package, then `hairsim bench table1` into this folder. Runs
# from the checkout's top folder, so the recorded command names paths
# relative to it.
#   results/table1/run.sh [extra bench options]
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=${HAIRLOD_BIN:-build/bin}
[ -x "$bin/hairsim" ] || { echo "run.sh: build first (make build): no $bin/hairsim" >&2; exit 2; }
"$bin/scalp_tools" preprocess --scalp-triangles 104 --out build/table1/package > /dev/null
"$bin/hairsim" bench table1 --package build/table1/package --out results/table1 "$@"
