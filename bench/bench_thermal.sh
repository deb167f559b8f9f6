#!/usr/bin/env bash
# Issue 5 timing, on the real code path: `reproduce` in full mode for
#  - Figs. 6-7: model B, N = 437 preset, T = 1e-8 M c^2, 120 samples x 12 speeds (both
#    parities, 854 modes) + the cos-only model (40 samples) + the T = 0 reference;
#  - Figs. 8-9: model A (1459 points), v_cr by bisection at 7 temperatures 0.02..0.05 with
#    10 samples for both criteria (edrop, flips) + the Fig. 8 scan of 10 speeds per T;
# each with --threads 2; REPS repetitions, medians. The outputs of the last repetition are
# kept in OUT (default: a temporary directory, removed).
# Usage: [REPS=1] [OUT=dir] bash bench/bench_thermal.sh [BUILD_DIR]   (~10 min per repetition)
set -eu
B=${1:-build}/diskimpact
REPS=${REPS:-1}
tmp=$(mktemp -d)
OUT=${OUT:-$tmp}
trap 'rm -rf "$tmp"' EXIT
med() { sort -g | awk '{ a[NR] = $1 } END { print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2 }'; }
run() { local s e; s=$(date +%s.%N); "$@" >/dev/null; e=$(date +%s.%N); echo "$e - $s" | bc; }
t67=(); t89=()
for r in $(seq 1 "$REPS"); do
  t67+=("$(run "$B" reproduce --only fig6,fig7 --threads 2 --quiet --out "$OUT/f67")")
  t89+=("$(run "$B" reproduce --only fig8,fig9 --threads 2 --quiet --out "$OUT/f89")")
done
m67=$(printf '%s\n' "${t67[@]}" | med); m89=$(printf '%s\n' "${t89[@]}" | med)
echo "load average at the end: $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) cores"
echo "figs 6-7 ensemble (reproduce --only fig6,fig7, full): median ${m67} s over ${REPS}"
echo "figs 8-9 search + scan (reproduce --only fig8,fig9, full): median ${m89} s over ${REPS}"
echo "together: $(echo "$m67 + $m89" | bc) s (target < 600 s)"
