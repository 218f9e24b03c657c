#!/usr/bin/env bash
# Issue 18's shared machine: Table 1 (the paper's scalp of about 104 triangles) with ours timed
# twice, idle and beside one busy process of the bench's own (--contend 1), each on the default
# threads and on one thread, frame for frame in turn, in one command. Writes results/scale/table1/.
# Runs from the checkout's top folder.
#   results/scale/table1_run.sh
source "$(dirname "$0")/../run_common.sh"
make_package table1
"$bin/hairsim" bench table1 --package build/table1/package --out results/scale/table1 --contend 1 "$@"
