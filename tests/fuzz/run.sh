#!/usr/bin/env bash
# tests/fuzz/run.sh BUILD SECONDS [TARGET...]: runs each fuzz target of BUILD
# (the fuzz preset's folder) for SECONDS, two at a time (JOBS), on its corpus
# BUILD/fuzz/corpus/NAME, seeded from fuzz_seeds and the committed
# regressions/NAME. Caps: 2.5 GiB resident, 1 GiB for one allocation, 10 s
# for one input (a slower one is a failure too: libFuzzer's slow-unit). A crash is written to BUILD/fuzz/crashes/NAME/ and the
# script exits 1 naming it. Prints one line a target (executions, seconds,
# corpus) and writes them to BUILD/fuzz/summary.tsv.
set -euo pipefail
build=$1 seconds=$2
shift 2
here="$(cd "$(dirname "$0")" && pwd)"
source_dir="$(cd "$here/../.." && pwd)"
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(scene manifest package gl_raw mask face_list hair usc_hair)
jobs=${JOBS:-2}
work="$build/fuzz"
mkdir -p "$work/seeds" "$work/corpus" "$work/crashes" "$work/logs"
"$build/bin/fuzz_seeds" "$work/seeds" "$source_dir/../shared/assets" "$source_dir" > /dev/null

run_one() {
  local t=$1
  mkdir -p "$work/corpus/$t" "$work/crashes/$t" "$work/seeds/$t"
  local dirs=("$work/corpus/$t" "$work/seeds/$t")
  [ -d "$here/regressions/$t" ] && dirs+=("$here/regressions/$t")
  local rc=0
  ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    "$build/bin/fuzz_$t" -max_total_time="$seconds" -rss_limit_mb=2560 -malloc_limit_mb=1024 -timeout=10 \
    -max_len=65536 -print_final_stats=1 -artifact_prefix="$work/crashes/$t/" "${dirs[@]}" \
    > "$work/logs/$t.log" 2>&1 || rc=$?
  local execs secs
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$work/logs/$t.log" | grep -o '[0-9]*$' || echo 0)
  secs=$(grep -o 'Done [0-9]* runs in [0-9]* second' "$work/logs/$t.log" | awk '{print $5}' || true)
  local corpus
  corpus=$(ls "$work/corpus/$t" | wc -l)
  printf '%s\t%s\t%s\t%s\t%s\n' "$t" "${execs:-0}" "${secs:-$seconds}" "$corpus" "$rc"
}
export -f run_one
export work here build seconds

printf '%s\n' "${targets[@]}" | xargs -P "$jobs" -I{} bash -c 'run_one {}' > "$work/summary.tsv"
status=0
while IFS=$'\t' read -r t execs secs corpus rc; do
  crashes=$(ls "$work/crashes/$t" 2>/dev/null | grep -c -E '^(crash|oom|timeout|leak|slow-unit)-' || true)
  printf 'fuzz_%-10s %12s executions in %4s s, corpus %5s inputs, %s crash file(s)\n' "$t" "$execs" "$secs" "$corpus" "$crashes"
  if [ "$rc" != 0 ] || [ "$crashes" != 0 ]; then
    status=1
    echo "  FAILED (exit $rc): see $work/logs/$t.log; the input is in $work/crashes/$t/" >&2
    grep -m3 -E 'ERROR|SUMMARY|runtime error|the reader returned' "$work/logs/$t.log" >&2 || true
  fi
done < <(sort "$work/summary.tsv")
awk -F'\t' '{n += $2} END {print "fuzz: " n " executions in all"}' "$work/summary.tsv"
exit $status
