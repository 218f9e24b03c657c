# Sourced by results/*/run.sh: from the checkout's top folder (recorded
# commands name paths relative to it), with the built tools and the scan
# checked. $bin: the tools' folder; $scan: the Lee Perry-Smith head.
# make_package NAME makes one of the studies' packages (the folders their
# scenes name), have_package NAME... each that is missing:
#   demo    build/demo/package       make demo's synthetic head
#   table1  build/table1/package     the synthetic head, its scalp remeshed to about 104 triangles (the paper's)
#   scan    build/lod/scan_package   the scan, 100 000 roots
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[1]}")/../.."
bin=${HAIRLOD_BIN:-build/bin}
scan=${HAIRLOD_ASSETS:-../shared/assets}/heads/lee_perry_smith.obj
for tool in scalp_tools hairsim; do
  [ -x "$bin/$tool" ] || { echo "run.sh: build first (make build): no $bin/$tool" >&2; exit 2; }
done
[ -f "$scan" ] || { echo "run.sh: the scan is missing: $scan (set HAIRLOD_ASSETS)" >&2; exit 2; }

declare -A package_dir=([demo]=build/demo/package [table1]=build/table1/package [scan]=build/lod/scan_package)
make_package() {
  case $1 in
    demo) "$bin/scalp_tools" preprocess --input build/assets/synthetic_head.obj --out "${package_dir[demo]}" ;;
    table1) "$bin/scalp_tools" preprocess --scalp-triangles 104 --out "${package_dir[table1]}" ;;
    scan) "$bin/scalp_tools" preprocess --input "$scan" --roots 100000 --out "${package_dir[scan]}" ;;
    *) echo "make_package: no package $1" >&2; return 2 ;;
  esac > /dev/null
}
have_package() {
  for name in "$@"; do
    [ -f "${package_dir[$name]}/head.glb" ] || make_package "$name" || return
  done
}
