#!/usr/bin/env bash
# How masses get beneath the scalp in Table 1's scene at small steps (entries.py): entries.md.
# Runs from the checkout's top folder (about 2 minutes here); makes the package it needs.
#   results/stability/entries_run.sh
source "$(dirname "$0")/../run_common.sh"
have_package table1
/usr/bin/python3 results/stability/entries.py "$bin"
