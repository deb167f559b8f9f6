#!/usr/bin/env bash
# The main job: `diskimpact reproduce --quick` — Figs. 1-11 of the paper on coarse
# grids (fewer orientations/radii, model A with rkn4 at dt 0.02; under 3 minutes on 2 cores), written to out/demo/:
# figNN.csv and figNN.png (gnuplot) for every figure, and report.md (paper vs ours).
# The full run is `diskimpact reproduce --out DIR` (docs/reproduce.md).
set -euo pipefail
BUILD=${1:-build}
mkdir -p out/demo
"$BUILD/diskimpact" reproduce --quick --out out/demo
echo "wrote out/demo/report.md and out/demo/figNN.csv/.png for every figure"
