#!/usr/bin/env bash
# Issue 5 timing: the Figs. 6-7 ensemble (model B, N = 437 preset, T = 1e-8,
# 120 samples x 12 speeds, both parities) and the Figs. 8-9 search (model A,
# v_cr at 5 temperatures by bisection, 10 samples, plus the Fig. 8 scan of 10
# speeds per temperature), each on 2 threads; REPS repetitions, medians.
# Usage: bash bench/bench_thermal.sh [BUILD_DIR]   (REPS=1 by default: ~10 min)
set -eu
B=${1:-build}/diskimpact
REPS=${REPS:-1}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
med() { sort -g | awk '{ a[NR] = $1 } END { print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2 }'; }
run() { local s e; s=$(date +%s.%N); "$@" >/dev/null; e=$(date +%s.%N); echo "$e - $s" | bc; }
t67=(); t89=()
for r in $(seq 1 "$REPS"); do
  t67+=("$(run "$B" sweep --model modal --modes 437 --samples 120 --temperature 1e-8 --v 0.002:0.3:12:log --threads 2 --quiet --out "$tmp/f67.csv")")
  t89+=("$(run "$B" critical --temperature 0.01,0.02,0.03,0.04,0.05 --samples 10 --scan 0.5:2:10:log --threads 2 --out "$tmp/f89.csv")")
done
m67=$(printf '%s\n' "${t67[@]}" | med); m89=$(printf '%s\n' "${t89[@]}" | med)
echo "figs 6-7 ensemble (1440 model B impacts): median ${m67} s over ${REPS}"
echo "figs 8-9 search + scan (model A): median ${m89} s over ${REPS}"
echo "together: $(echo "$m67 + $m89" | bc) s (target < 600 s)"
