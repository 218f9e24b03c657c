#!/usr/bin/env bash
# Issue 18's peer: Bullet's soft-body ropes beside ours on Table 1's scene (100 strands x 80 masses,
# the gentle shake, the paper's scalp of about 104 triangles the collider of both), then both on a
# ladder of substeps for the largest stable time step. Writes results/scale/bullet.json and
# bullet.md. Runs from the checkout's top folder (about 10 minutes here: Bullet's frames take seconds).
#   results/scale/bullet_run.sh [extra bench options]
source "$(dirname "$0")/../run_common.sh"
make_package table1
"$bin/hairsim" bench bullet --package build/table1/package --out results/scale "$@"
