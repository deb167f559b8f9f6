#!/usr/bin/env bash
# Issue 10 before/after: the three costs the architecture must not raise, for two
# builds of the CLI, interleaved (A B A B ...), CPU time (user + sys, so the load of
# a shared machine disturbs it less than wall time), medians of REPS.
#   bash bench/bench_arch.sh BEFORE_BIN AFTER_BIN [REPS]
# 1. model A step: impact --model lattice --integrator sym4 --v 0.1 (R = 20), CPU s / steps
# 2. model B impact: impact --model modal --v 0.1 (424 modes), CPU s
# 3. Fig. 2 sweep (quick): reproduce --quick --only fig2, CPU s
# The JSON e of 1 and 2 is compared too (the refactor must keep it bitwise).
set -euo pipefail
A=$1 B=$2 REPS=${3:-5}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
cpu() {   # cpu OUTFILE cmd... : run, print user+sys seconds
  local out=$1; shift
  /usr/bin/time -f "%U %S" -o "$T/time" "$@" > "$out" 2> "$T/err" || { cat "$T/err" >&2; exit 1; }
  awk '{ printf "%.3f\n", $1 + $2 }' "$T/time"
}
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"   # median, before_after
key() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])" "$1" "$2"; }
for bin in A B; do : > "$T/stepA_$bin"; : > "$T/impB_$bin"; : > "$T/fig2_$bin"; done
for r in $(seq "$REPS"); do
  for bin in A B; do
    exe=${!bin}
    c=$(cpu "$T/a_$bin.json" "$exe" impact --model lattice --integrator sym4 --v 0.1 --json)
    steps=$(key "$T/a_$bin.json" steps)
    awk -v c="$c" -v s="$steps" 'BEGIN { printf "%.4f\n", 1e6 * c / s }' >> "$T/stepA_$bin"
    cpu "$T/b_$bin.json" "$exe" impact --model modal --v 0.1 --json >> "$T/impB_$bin"
    mkdir -p "$T/fig_$bin"
    cpu "$T/f_$bin.txt" "$exe" reproduce --quick --only fig2 --out "$T/fig_$bin" >> "$T/fig2_$bin"
  done
done
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
printf "%-28s %12s %12s %8s\n" "cost (CPU, median of $REPS)" before after after/before
for m in stepA impB fig2; do
  a=$(median < "$T/${m}_A") b=$(median < "$T/${m}_B")
  case $m in stepA) name="model A step [us]";; impB) name="model B impact [s]";; fig2) name="Fig. 2 quick sweep [s]";; esac
  printf "%-28s %12s %12s %8.3f\n" "$name" "$a" "$b" "$(awk -v a="$a" -v b="$b" 'BEGIN { print b / a }')"
done
for f in a b; do
  ea=$(key "$T/${f}_A.json" e) eb=$(key "$T/${f}_B.json" e)
  echo "e ($([ $f = a ] && echo model A || echo model B)): before $ea after $eb $([ "$ea" = "$eb" ] && echo identical || echo DIFFERENT)"
done
