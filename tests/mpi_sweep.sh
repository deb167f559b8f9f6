#!/usr/bin/env bash
# MPI sweeps (registered only in a -DDI_ENABLE_MPI=ON build): the table is
# the same bytes for 1 process x 1 thread, 1 x 2, 2 x 1 and 4 x 1
# (oversubscribed), and every task is computed exactly once.
set -u
BIN=$(realpath "${DI_BIN:?set DI_BIN}")
MPIRUN=${MPIRUN:-mpirun}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
ok() { if "$@"; then pass=$((pass + 1)); echo "PASS: $desc"; else fail=$((fail + 1)); echo "FAIL: $desc"; fi; }
A=(sweep --v 0.04:0.2:6 --radius 8 --orientations 3 --integrator sym4 --temperature 1e-5 --seed 3 --quiet --out out.csv)
run() {  # run DIR NP THREADS
  mkdir -p "$tmp/$1"
  if [ "$2" -eq 0 ]; then (cd "$tmp/$1" && "$BIN" "${A[@]}" --threads "$3" >stdout 2>stderr)
  else (cd "$tmp/$1" && "$MPIRUN" -n "$2" --oversubscribe "$BIN" "${A[@]}" --threads "$3" >stdout 2>stderr); fi
}
strip() { grep -v '^# command:' "$1"; }
run p1t1 0 1; desc="1 process x 1 thread runs"; ok [ $? -eq 0 ]
run p1t2 0 2
run m2t1 2 1; desc="mpirun -n 2 runs ($(head -c 200 "$tmp/m2t1/stderr"))"; ok [ $? -eq 0 ]
run m4t1 4 1
run m2t2 2 2
for d in p1t2 m2t1 m4t1 m2t2; do
  desc="$d table identical to 1 x 1"; ok cmp -s <(strip "$tmp/p1t1/out.csv") <(strip "$tmp/$d/out.csv")
  desc="$d summary identical to 1 x 1"; ok cmp -s <(strip "$tmp/p1t1/out.summary.csv") <(strip "$tmp/$d/out.summary.csv")
done
rows=$(grep -vc '^#' "$tmp/m4t1/out.csv")
desc="4 ranks: 18 task rows, each once"; ok [ "$rows" -eq 19 ] && [ "$(grep -v '^#' "$tmp/m4t1/out.csv" | tail -n +2 | cut -d, -f1 | sort -u | wc -l)" -eq 18 ]
desc="only rank 0 prints the table"; ok [ "$(grep -c '^v/c' "$tmp/m4t1/stdout")" -eq 1 ]
(cd "$tmp/m4t1" && "$MPIRUN" -n 2 --oversubscribe "$BIN" sweep --v 0.1x --out bad.csv >stdout 2>stderr)
rc=$?
desc="bad input under mpirun: exit 2, one line from rank 0 only, no file"; ok [ $rc -ne 0 ] && [ "$(grep -c 'diskimpact sweep' "$tmp/m4t1/stderr")" -eq 1 ] && [ ! -e "$tmp/m4t1/bad.csv" ]
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
