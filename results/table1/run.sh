#!/usr/bin/env bash
# The paper's Table 1 on the synthetic head with its scalp remeshed to about
# 104 triangles (the paper's scalp: 104 triangles): preprocess into a
# temporary package, then `hairsim bench table1` into this folder.
#   results/table1/run.sh [extra bench options]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
bin=${HAIRLOD_BIN:-$here/../../build/bin}
[ -x "$bin/hairsim" ] || { echo "run.sh: build first (make build): no $bin/hairsim" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$bin/scalp_tools" preprocess --scalp-triangles 104 --out "$work/package" > /dev/null
"$bin/hairsim" bench table1 --package "$work/package" --out "$here" "$@"
