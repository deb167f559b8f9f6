#!/usr/bin/env bash
# The main job: model A's e(v) curve (the paper's 1459-point disk, a0 = 25/d0,
# 12 orientations, Fig. 2 parameters) with the symplectic integrator, printed
# as a table and written to out/demo/fig2_lattice.csv (+ .summary.csv).
set -euo pipefail
BUILD=${1:-build}
mkdir -p out/demo
"$BUILD/diskimpact" sweep --model lattice --v 0.01:0.3:20 --orientations 12 --a0 25 --integrator sym4 \
  --out out/demo/fig2_lattice.csv
echo "wrote out/demo/fig2_lattice.csv and out/demo/fig2_lattice.summary.csv"
