#!/usr/bin/env bash
# Each integrator with contacts on Table 1's scene (contact.py): contact.csv, contact.json and
# stretch_penetration_vs_cost.png. Runs from the checkout's top folder; makes the package it needs.
#   results/stability/contact_run.sh
source "$(dirname "$0")/../run_common.sh"
[ -f build/table1/package/head.glb ] || "$bin/scalp_tools" preprocess --scalp-triangles 104 --out build/table1/package > /dev/null
/usr/bin/python3 results/stability/contact.py "$bin"
