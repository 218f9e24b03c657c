#!/usr/bin/env bash
# Each integrator with contacts on Table 1's scene (contact.py): contact.csv, contact.json and
# stretch_penetration_vs_cost.png. Runs from the checkout's top folder; makes the package it needs.
#   results/stability/contact_run.sh
source "$(dirname "$0")/../run_common.sh"
have_package table1
/usr/bin/python3 results/stability/contact.py "$bin"
