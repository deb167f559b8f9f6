#!/usr/bin/env bash
# Per-impact cost of the impact types that dominate each full-mode figure,
# before/after: BASE (an older diskimpact) and NEW (this build), interleaved
# (base, new, base, new, ...), CPU time of the whole command (perf stat
# task-clock if available, else user+sys from /usr/bin/time), one thread,
# medians of REPS.  The figure's wall time scales with these costs (its
# sweeps keep both cores busy), so after/before is the figure's speed-up.
#   BASE=/path/old/diskimpact REPS=3 bash bench/bench_figures.sh [BUILD]
# SAME_ARGS=1: the base runs the new arguments too (a base that already has
# the figure's current integrator).
set -euo pipefail
export OMP_NUM_THREADS=1
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"   # median, before_after
before_after "${1:-}"
cpu() {  # command... -> CPU seconds
  if perf stat -x, -e task-clock true >/dev/null 2>&1; then
    perf stat -x, -e task-clock "$@" 2>&1 >/dev/null | awk -F, '$3 == "task-clock" {print $1 / 1000}'
  else
    /usr/bin/time -f "%U %S" "$@" 2>&1 >/dev/null | tail -1 | awk '{print $1 + $2}'
  fi
}
# name | figure | base args | new args (the same unless the figure's integrator changed)
cases=(
  "fig2-A|Fig. 2 model A (R 20, a0 25, theta 2.5, v 0.1): RK4 dt 1.6e-3 before, sym4 dt 5e-3 after|--v 0.1 --a0 25 --theta 2.5 --integrator rk4|--v 0.1 --a0 25 --theta 2.5 --integrator sym4"
  "fig5-R80|Fig. 5 R 80 d0 (23233 points, a0 100, theta 2.5, v 0.05, sym4)|--radius 80 --v 0.05 --theta 2.5 --integrator sym4|--radius 80 --v 0.05 --theta 2.5 --integrator sym4"
  "fig5-R20|Fig. 5 R 20 (v 0.01, sym4)|--v 0.01 --theta 2.5 --integrator sym4|--v 0.01 --theta 2.5 --integrator sym4"
  "fig8-A|Figs. 8-9 model A thermal (R 20, T 0.03, v 0.2, sym4)|--v 0.2 --temperature 0.03 --integrator sym4|--v 0.2 --temperature 0.03 --integrator sym4"
  "fig6-B|Figs. 6-7 model B (437 preset, T 1e-8, v 0.02)|--model modal --v 0.02 --temperature 1e-8|--model modal --v 0.02 --temperature 1e-8"
)
echo "# load: $(uptime)"
printf '%-9s %10s %10s %8s  %s\n' case before_s after_s speedup what
for c in "${cases[@]}"; do
  IFS='|' read -r name what ab an <<<"$c"
  [ "${SAME_ARGS:-0}" = 1 ] && ab=$an
  tb="" tn=""
  for ((i = 1; i <= reps; i++)); do
    # shellcheck disable=SC2086
    tb="$tb $(cpu "$base" impact $ab --json)"
    # shellcheck disable=SC2086
    tn="$tn $(cpu "$new" impact $an --json)"
  done
  mb=$(echo $tb | tr ' ' '\n' | median) mn=$(echo $tn | tr ' ' '\n' | median)
  printf '%-9s %10.3f %10.3f %8.2f  %s\n' "$name" "$mb" "$mn" "$(awk -v a="$mb" -v b="$mn" 'BEGIN {print a / b}')" "$what"
done
echo "# load: $(uptime)"
