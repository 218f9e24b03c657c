#!/usr/bin/env bash
# Reliability figures (results/reliability/README.md), from the checkout's top folder:
#   1. every fuzz target for FUZZ_SECONDS (default 300) on this machine: fuzz.tsv
#   2. a full disk: a 2 MiB tmpfs as the output of preprocess and of hairsim run
#      (needs root to mount; skipped with a message otherwise): full_disk.txt
# The interruption tests (SIGINT, SIGTERM, SIGKILL, RLIMIT_FSIZE) are a ctest:
# cli.interrupted_writes_leave_the_previous_output.
#   results/reliability/run.sh [fuzz|disk]   (both when not given)
part=${1:-all}
source "$(dirname "$0")/../run_common.sh"
out=results/reliability
seconds=${FUZZ_SECONDS:-300}

if [ "$part" != disk ]; then
  make --no-print-directory fuzz FUZZ_SECONDS="$seconds" JOBS="${JOBS:-1}"  # the committed table: one at a time
  {
    printf 'target\texecutions\tseconds\tcorpus\texit\n'
    sort build-fuzz/fuzz/summary.tsv
  } > "$out/fuzz.tsv"
fi
[ "$part" != fuzz ] || exit 0

mnt=build/reliability/full_disk
mkdir -p "$mnt"
{
  if mount -t tmpfs -o size=2m tmpfs "$mnt" 2> /dev/null; then
    trap 'umount "$mnt"' EXIT
    echo "tmpfs of 2 MiB at the output:"
    set +e
    "$bin/scalp_tools" preprocess --out "$mnt/package" > /dev/null 2> "$mnt.err"
    echo "preprocess (built-in head): exit $? - $(tail -1 "$mnt.err" | sed "s|$PWD/||g")"
    "$bin/scalp_tools" preprocess --out build/reliability/package > /dev/null 2>&1
    printf '{"package": "%s/build/reliability/package", "hair": {"strands": 300}, "integrator": "ftl", "time": {"duration_s": 3},\n "outputs": {"frames_every": 1}}\n' "$PWD" > build/reliability/scene.json
    "$bin/hairsim" run --scene build/reliability/scene.json --out "$mnt/run" > /dev/null 2> "$mnt.err"
    echo "hairsim run (300 strands, 91 frames: about 8 MB): exit $? - $(tail -1 "$mnt.err" | sed "s|$PWD/||g")"
    set -e
    echo "left on the tmpfs: $(ls -A "$mnt" | wc -l) entries"
  else
    echo "tmpfs not mounted (needs root): the full-disk case was not run"
  fi
} | tee "$out/full_disk.txt"
