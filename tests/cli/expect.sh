#!/usr/bin/env bash
# expect.sh CODE REGEX MAX_SECONDS -- COMMAND...
# Runs COMMAND and checks its exit status is CODE, that its output (stdout and
# stderr together) matches the extended regex REGEX (. matches newlines), that it took under
# MAX_SECONDS (a whole number), that the path in $EXPECT_ABSENT (if set) does
# not exist afterwards (nothing written on failure), and, for a user error (CODE 2), that stderr is one line.
set -u
code=$1 regex=$2 max=$3
shift 3
[ "$1" = "--" ] && shift
cmdline="$*"
out=$(mktemp) err=$(mktemp)
trap 'rm -f "$out" "$err"' EXIT
start=$(date +%s%N)
timeout $((max + 5)) "$@" >"$out" 2>"$err" </dev/null
status=$?
ms=$(( ($(date +%s%N) - start) / 1000000 ))
elapsed=$(printf "%d.%03d" $((ms / 1000)) $((ms % 1000)))
fail() { echo "FAIL: $*"; echo "--- command: $cmdline"; echo "--- stdout:"; head -c 3000 "$out"; echo "--- stderr:"; head -c 3000 "$err"; exit 1; }
[ "$status" = "$code" ] || fail "exit status $status, expected $code"
cat "$out" "$err" | grep -Ezq -- "$regex" || fail "output does not match /$regex/"
(( ms < max * 1000 )) || fail "took ${elapsed}s, limit ${max}s"
if [ -n "${EXPECT_ABSENT:-}" ] && [ -e "$EXPECT_ABSENT" ]; then fail "$EXPECT_ABSENT was written"; fi
if [ "$code" = 2 ]; then
  lines=$(grep -vc '^preprocess: ' "$err")  # progress lines are not messages
  [ "$lines" = 1 ] || fail "a user error should print one line on stderr, printed $lines"
fi
echo "ok: exit $status in ${elapsed}s"
