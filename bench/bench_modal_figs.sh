#!/usr/bin/env bash
# Model B's share of the full-mode figures (Figs. 6-7 thermal both parities, Fig. 4's B,
# Fig. 2's B sweeps), before/after: BASE (an older diskimpact) and NEW (this build),
# interleaved (base, new, base, new, ...), user CPU seconds of a one-thread sweep
# (/usr/bin/time %U), medians of REPS, and a check that the per-task rows (e, contact
# time, steps, peak force, ...) are bitwise the same.
#   BASE=/path/old/diskimpact REPS=3 bash bench/bench_modal_figs.sh [BUILD]
set -euo pipefail
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"   # median, before_after
before_after "${1:-}"
# name | what | sweep arguments
cases=(
  "thermal-all|Figs. 6-7: 437 preset, T 1e-8, both parities (854 modes), 8 samples x 3 speeds|--model modal --temperature 1e-8 --samples 8 --v 0.002,0.01,0.05"
  "cos-T0|Figs. 2, 6: 1189 preset, cos parity, T 0, 6 speeds|--model modal --modes 1189 --v 0.005,0.01,0.03,0.1,0.2,0.3"
)
printf '| case | what | base CPU s | new CPU s | new/base | rows |\n|---|---|---|---|---|---|\n'
for c in "${cases[@]}"; do
  IFS='|' read -r name what args <<<"$c"
  : >"$tmp/b" ; : >"$tmp/n"
  for r in $(seq "$reps"); do
    for who in b n; do
      bin=$base; [ "$who" = n ] && bin=$new
      # shellcheck disable=SC2086
      /usr/bin/time -f %U -o "$tmp/t" "$bin" sweep $args --threads 1 --out "$tmp/$who.csv" >/dev/null 2>>"$tmp/log"
      cat "$tmp/t" >>"$tmp/$who"
    done
  done
  same=differ
  cmp -s <(grep -v '^#' "$tmp/b.csv") <(grep -v '^#' "$tmp/n.csv") && same=bitwise
  mb=$(median <"$tmp/b"); mn=$(median <"$tmp/n")
  printf '| %s | %s | %s | %s | %.3f | %s |\n' "$name" "$what" "$mb" "$mn" "$(echo "$mn / $mb" | bc -l)" "$same"
done
