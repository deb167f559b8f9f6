#!/usr/bin/env bash
# All benchmarks of bench/README.md, in one run (about 6 minutes on 2 cores):
#   bash bench/run.sh [BUILD]        (make bench)
# Machines are noisy: every figure is a median of repeated runs of one
# invocation, and ratios are taken within that invocation.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
bin=$build/diskimpact
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-2}
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"   # median, before_after
json() { /usr/bin/env python3 -c "import json,sys; d=json.load(sys.stdin); print(d['$1'])"; }

echo "== (a) force kernel, ns per bond (model A)"
"$build/bench/bench_kernel" 7

echo "== threads inside one large impact (time per sym4 step, 1 vs 2 threads; DI_INNER_THREADS=1 forces them)"
"$build/bench/bench_threads" 5 100

echo "== (b) one impact, v = 0.1c, theta = 0, a0 = 100/d0, 1459 points (median of 5, one thread)"
printf "%-8s %-10s %-10s %-12s %-22s\n" integrator dt steps time_s e
for integ in rk4 sym4 rkn4 verlet; do
  ts=""
  for i in 1 2 3 4 5; do
    out=$(OMP_NUM_THREADS=1 "$bin" impact --v 0.1 --integrator "$integ" --json)
    ts="$ts $(echo "$out" | json elapsed_s)"
  done
  printf "%-8s %-10s %-10s %-12s %-22s\n" "$integ" "$(echo "$out" | json dt)" "$(echo "$out" | json steps)" \
    "$(echo $ts | tr ' ' '\n' | median)" "$(echo "$out" | json e)"
done

echo "== (c) against LAMMPS on the identical model"
REPS=${REPS:-5} bash "$root/bench/lammps/run.sh"

echo "== (d) Fig. 2 model-A sweep: 20 velocities 0.01..0.3c x 12 orientations, a0 = 25/d0, 2 threads"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for integ in sym4 rk4; do
  /usr/bin/time -f "%e" -o "$tmp/$integ.time" "$bin" sweep --v 0.01:0.3:20 --orientations 12 --a0 25 \
    --integrator "$integ" --threads 2 --quiet --out "$tmp/$integ.csv" >/dev/null
  echo "$integ: $(cat "$tmp/$integ.time") s wall"
done
/usr/bin/env python3 - "$tmp/sym4.csv" "$tmp/rk4.csv" <<'PY'
import sys
def rows(f):
    out = {}
    for l in open(f):
        if l.startswith('#') or l.startswith('task'): continue
        c = l.strip().split(',')
        out[int(c[0])] = (float(c[5]), int(c[10]))
    return out
a, b = rows(sys.argv[1]), rows(sys.argv[2])
elastic = [k for k in a if a[k][1] == 0 and b[k][1] == 0]
d = max(abs(a[k][0] - b[k][0]) for k in elastic)
plastic = len(a) - len(elastic)
print(f"|e(sym4) - e(rk4)| max over the {len(elastic)} impacts without flipped triangles: {d:.3g}; {plastic} plastic impacts excluded")
PY

echo "== model B (modal)"
"$build/bench/bench_modal" 7
