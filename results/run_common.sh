# Sourced by results/*/run.sh: from the checkout's top folder (recorded
# commands name paths relative to it), with the built tools and the scan
# checked. $bin: the tools' folder; $scan: the Lee Perry-Smith head.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[1]}")/../.."
bin=${HAIRLOD_BIN:-build/bin}
scan=${HAIRLOD_ASSETS:-../shared/assets}/heads/lee_perry_smith.obj
for tool in scalp_tools hairsim; do
  [ -x "$bin/$tool" ] || { echo "run.sh: build first (make build): no $bin/$tool" >&2; exit 2; }
done
[ -f "$scan" ] || { echo "run.sh: the scan is missing: $scan (set HAIRLOD_ASSETS)" >&2; exit 2; }
