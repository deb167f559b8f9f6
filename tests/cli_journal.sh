#!/usr/bin/env bash
# Crash-safe sweeps: a sweep killed with SIGKILL part-way and rerun with the
# same command (same --journal) produces the same bytes as an uninterrupted
# run; a torn last journal record is repaired; a journal of another sweep is
# refused; SIGINT stops after the tasks in flight with exit status 6 and
# tables marked PARTIAL, and the rerun completes them.
set -u
BIN=$(realpath "${DI_BIN:?set DI_BIN}")
tmp=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null; rm -rf "$tmp"' EXIT
pass=0 fail=0
ok() { if "$@"; then pass=$((pass + 1)); echo "PASS: $desc"; else fail=$((fail + 1)); echo "FAIL: $desc"; fi; }
records() { awk '/^T / { n++ } END { print n + 0 }' "$1" 2>/dev/null || echo 0; }
wait_records() {  # wait_records FILE N: until FILE holds N records (at most 60 s)
  for _ in $(seq 600); do [ "$(records "$1")" -ge "$2" ] && return 0; sleep 0.1; done
  return 1
}
ARGS=(sweep --v 0.04:0.2:8 --radius 9 --orientations 2 --integrator sym4 --temperature 1e-5 --seed 3 --threads 1 --quiet
      --out out.csv --journal sweep.journal)
mkdir -p "$tmp/ref" "$tmp/kill" "$tmp/int" "$tmp/torn"
(cd "$tmp/ref" && "$BIN" "${ARGS[@]}" >stdout)
desc="uninterrupted reference run succeeds with 16 tasks journalled"; ok [ "$(records "$tmp/ref/sweep.journal")" -eq 16 ]

# SIGKILL part-way, then the same command again
(cd "$tmp/kill" && exec "$BIN" "${ARGS[@]}" >stdout) &
pid=$!
wait_records "$tmp/kill/sweep.journal" 5
kill -9 $pid 2>/dev/null
wait $pid 2>/dev/null
n=$(records "$tmp/kill/sweep.journal")
desc="killed run left a partial journal ($n of 16 records) and no table"; ok [ "$n" -ge 5 ] && [ "$n" -lt 16 ] && [ ! -e "$tmp/kill/out.csv" ]
(cd "$tmp/kill" && "$BIN" "${ARGS[@]}" >stdout)
desc="resumed run exits 0"; ok [ $? -eq 0 ]
desc="resumed table is byte-identical to the uninterrupted one"; ok cmp -s "$tmp/ref/out.csv" "$tmp/kill/out.csv"
desc="resumed summary is byte-identical"; ok cmp -s "$tmp/ref/out.summary.csv" "$tmp/kill/out.summary.csv"

# torn last record (a kill during the write): cut off and recomputed
head -c -25 "$tmp/ref/sweep.journal" >"$tmp/torn/sweep.journal"
(cd "$tmp/torn" && "$BIN" "${ARGS[@]}" >stdout)
desc="a torn last record is repaired and its task rerun: identical table"; ok cmp -s "$tmp/ref/out.csv" "$tmp/torn/out.csv"
desc="repaired journal holds 16 valid records"; ok [ "$(records "$tmp/torn/sweep.journal")" -eq 16 ]

# a journal of different parameters is refused, and nothing is written
cp "$tmp/ref/sweep.journal" "$tmp/int/other.journal"
(cd "$tmp/int" && "$BIN" "${ARGS[@]/sweep.journal/other.journal}" --energy-tol 0.02 >stdout 2>stderr)
rc=$?
desc="journal of another sweep refused with exit 2: $(cat "$tmp/int/stderr")"; ok [ $rc -eq 2 ] && grep -q "different sweep" "$tmp/int/stderr" && [ ! -e "$tmp/int/out.csv" ]

# SIGINT: finish in-flight tasks, write PARTIAL tables, exit 6; rerun completes
rm -f "$tmp/int/"*
(cd "$tmp/int" && exec "$BIN" "${ARGS[@]}" >stdout 2>stderr) &
pid=$!
wait_records "$tmp/int/sweep.journal" 4
kill -INT $pid
wait $pid
rc=$?
desc="SIGINT: exit status 6 ($rc), message: $(cat "$tmp/int/stderr")"; ok [ $rc -eq 6 ]
desc="SIGINT: table written and marked PARTIAL"; ok grep -q '^# PARTIAL' "$tmp/int/out.csv"
rows=$(grep -vc '^#' "$tmp/int/out.csv")
jn=$(records "$tmp/int/sweep.journal")
desc="SIGINT: the partial table holds exactly the journalled tasks ($((rows - 1)) rows, $jn records)"; ok [ $((rows - 1)) -eq "$jn" ]
(cd "$tmp/int" && "$BIN" "${ARGS[@]}" >stdout 2>stderr)
desc="rerun after SIGINT completes: identical table"; ok cmp -s "$tmp/ref/out.csv" "$tmp/int/out.csv"
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
