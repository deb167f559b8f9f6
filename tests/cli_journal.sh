#!/usr/bin/env bash
# Crash-safe sweeps, asserted by counting the work a rerun does, not only by
# comparing bytes (the runs are deterministic, so equal bytes alone prove
# nothing about resuming). Each computed task appends one journal record, so
# the journal itself counts the tasks a run computed: a rerun of a complete
# journal must leave it byte-identical (0 computed), a rerun after a kill must
# keep every record it finds as a prefix and append exactly the missing tasks,
# once each. The sweep's own line "resumed k of n tasks, computed m" must agree.
# Also: corrupt, torn, forged (right checksum, wrong index) and foreign records;
# journals of other parameters (incl. --parity) refused; --journal naming
# another output refused before any computation; SIGINT honoured within a
# second even in the middle of a long task, exit 6, PARTIAL tables.
set -u
BIN=$(realpath "${DI_BIN:?set DI_BIN}")
tmp=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null; rm -rf "$tmp"' EXIT
pass=0 fail=0
ok() { if "$@"; then pass=$((pass + 1)); echo "PASS: $desc"; else fail=$((fail + 1)); echo "FAIL: $desc"; fi; }
records() { awk '/^T / { n++ } END { print n + 0 }' "$1" 2>/dev/null || echo 0; }
tasks_of() { awk '/^T / { print $2 }' "$1" | sort -n | tr '\n' ' '; }
wait_records() {  # wait_records FILE N: until FILE holds N records (at most 60 s)
  for _ in $(seq 600); do [ "$(records "$1")" -ge "$2" ] && return 0; sleep 0.1; done
  return 1
}
computed() { sed -n 's/.*resumed \([0-9]*\) of \([0-9]*\) tasks, computed \([0-9]*\).*/\3/p' "$1"; }
resumed() { sed -n 's/.*resumed \([0-9]*\) of \([0-9]*\) tasks, computed \([0-9]*\).*/\1/p' "$1"; }
ALL="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 "
ARGS=(sweep --v 0.04:0.2:8 --radius 9 --orientations 2 --integrator sym4 --temperature 1e-5 --seed 3 --threads 1
      --out out.csv --journal sweep.journal)
run() { (cd "$1" && "$BIN" "${ARGS[@]}" >stdout 2>stderr); }
mkdir -p "$tmp/ref" "$tmp/kill" "$tmp/int" "$tmp/torn" "$tmp/flip" "$tmp/forge" "$tmp/same" "$tmp/par"
run "$tmp/ref"
desc="reference run: 16 tasks, once each, journalled"; ok [ "$(tasks_of "$tmp/ref/sweep.journal")" = "$ALL" ]
desc="reference run reports computed 16"; ok [ "$(computed "$tmp/ref/stderr")" = 16 ]

# rerun of a complete journal: nothing computed, journal untouched
cp "$tmp/ref/sweep.journal" "$tmp/ref/before"
cp "$tmp/ref/out.csv" "$tmp/ref/out.first"
run "$tmp/ref"
desc="rerun of a complete journal: exit 0"; ok [ $? -eq 0 ]
desc="rerun of a complete journal computed 0 tasks: journal byte-identical (no record appended or cut)"; ok cmp -s "$tmp/ref/before" "$tmp/ref/sweep.journal"
desc="rerun of a complete journal reports resumed 16, computed 0"; ok [ "$(resumed "$tmp/ref/stderr")" = 16 ] && [ "$(computed "$tmp/ref/stderr")" = 0 ]
desc="rerun of a complete journal writes the same table"; ok cmp -s "$tmp/ref/out.first" "$tmp/ref/out.csv"

# SIGKILL part-way, then the same command again: exactly the missing tasks
(cd "$tmp/kill" && exec "$BIN" "${ARGS[@]}" >stdout 2>stderr) &
pid=$!
wait_records "$tmp/kill/sweep.journal" 5
kill -9 $pid 2>/dev/null
wait $pid 2>/dev/null
n=$(records "$tmp/kill/sweep.journal")
desc="killed run left a partial journal ($n of 16 records) and no table"; ok [ "$n" -ge 5 ] && [ "$n" -lt 16 ] && [ ! -e "$tmp/kill/out.csv" ]
cp "$tmp/kill/sweep.journal" "$tmp/kill/before"
run "$tmp/kill"
desc="resumed run exits 0"; ok [ $? -eq 0 ]
sz=$(stat -c %s "$tmp/kill/before")
desc="resumed run kept all $n finished records (journal prefix unchanged)"; ok cmp -s -n "$sz" "$tmp/kill/before" "$tmp/kill/sweep.journal"
desc="resumed run computed exactly the $((16 - n)) missing tasks, each once"; ok [ "$(records "$tmp/kill/sweep.journal")" -eq 16 ] && [ "$(tasks_of "$tmp/kill/sweep.journal")" = "$ALL" ]
desc="resumed run reports resumed $n, computed $((16 - n))"; ok [ "$(resumed "$tmp/kill/stderr")" = "$n" ] && [ "$(computed "$tmp/kill/stderr")" = $((16 - n)) ]
desc="resumed table is byte-identical to the uninterrupted one"; ok cmp -s "$tmp/ref/out.csv" "$tmp/kill/out.csv"
desc="resumed summary is byte-identical"; ok cmp -s "$tmp/ref/out.summary.csv" "$tmp/kill/out.summary.csv"

# torn last record (a kill during the write): cut off, reported, that one task rerun
head -c -25 "$tmp/ref/sweep.journal" >"$tmp/torn/sweep.journal"
run "$tmp/torn"
desc="torn last record: reported ($(head -1 "$tmp/torn/stderr"))"; ok grep -q "1 torn" "$tmp/torn/stderr"
desc="torn last record: exactly 1 task computed"; ok [ "$(computed "$tmp/torn/stderr")" = 1 ] && [ "$(tasks_of "$tmp/torn/sweep.journal")" = "$ALL" ]
desc="torn last record: identical table"; ok cmp -s "$tmp/ref/out.csv" "$tmp/torn/out.csv"

# a flipped byte in the 4th record: only that record is lost, the 12 after it are kept
awk 'NR == 5 { sub(/0x1/, "0x3") } { print }' "$tmp/ref/sweep.journal" >"$tmp/flip/sweep.journal"
run "$tmp/flip"
desc="flipped byte: reported with its line ($(head -1 "$tmp/flip/stderr"))"; ok grep -q "dropped 1 corrupt.*line 5: bad checksum" "$tmp/flip/stderr"
desc="flipped byte: the later records are kept, exactly 1 task computed"; ok [ "$(computed "$tmp/flip/stderr")" = 1 ] && [ "$(tasks_of "$tmp/flip/sweep.journal")" = "$ALL" ]
desc="flipped byte: identical table"; ok cmp -s "$tmp/ref/out.csv" "$tmp/flip/out.csv"

# forged records with a correct checksum: task 3 claiming iv = 5000000, and a task index outside the list
"${PYTHON:-python3}" - "$tmp/ref/sweep.journal" "$tmp/forge/sweep.journal" <<'PY'
import sys
src, dst = sys.argv[1], sys.argv[2]
lines = open(src).read().splitlines()
key = lines[0].split()[4]
def fnv(b, h=14695981039346656037):
    for c in b:
        h ^= c; h = (h * 1099511628211) % 2**64
    return h
def seal(fields):
    body = " ".join(fields)
    return body + " %016x" % fnv((key + "|" + body).encode())
out = [lines[0]]
for l in lines[1:]:
    f = l.split()[:-1]
    if f[1] == "3": f[3] = "5000000"; l = seal(f)
    out.append(l)
f = lines[1].split()[:-1]; f[1] = "99"; out.append(seal(f))
open(dst, "w").write("\n".join(out) + "\n")
PY
run "$tmp/forge"
rc=$?
desc="forged records (iv = 5000000, task 99): no crash, exit $rc, reported: $(head -1 "$tmp/forge/stderr")"; ok [ $rc -eq 0 ] && grep -q "dropped 2 corrupt" "$tmp/forge/stderr"
desc="forged records: exactly task 3 recomputed, identical table"; ok [ "$(computed "$tmp/forge/stderr")" = 1 ] && cmp -s "$tmp/ref/out.csv" "$tmp/forge/out.csv"

# a journal of different parameters is refused, nothing written, journal untouched
cp "$tmp/ref/sweep.journal" "$tmp/int/other.journal"
(cd "$tmp/int" && "$BIN" "${ARGS[@]/sweep.journal/other.journal}" --energy-tol 0.02 >stdout 2>stderr)
rc=$?
desc="journal of another sweep refused with exit 2: $(cat "$tmp/int/stderr")"; ok [ $rc -eq 2 ] && grep -q "different sweep" "$tmp/int/stderr" && [ ! -e "$tmp/int/out.csv" ] && cmp -s "$tmp/ref/sweep.journal" "$tmp/int/other.journal"
# ... also when only the parity of model B differs
MB=(sweep --model modal --nmax 6 --kmax 10 --v 0.1,0.2 --samples 2 --temperature 1e-6 --threads 1 --journal p.journal)
(cd "$tmp/par" && "$BIN" "${MB[@]}" --parity all >stdout 2>stderr)
(cd "$tmp/par" && "$BIN" "${MB[@]}" --parity cos >stdout 2>stderr)
rc=$?
desc="journal of another --parity refused with exit 2: $(cat "$tmp/par/stderr")"; ok [ $rc -eq 2 ] && grep -q "different sweep" "$tmp/par/stderr"

# --journal naming another output of the command: refused before computing, journal intact
cp "$tmp/ref/sweep.journal" "$tmp/same/sweep.journal"
cp "$tmp/ref/sweep.journal" "$tmp/same/out.csv"
(cd "$tmp/same" && "$BIN" "${ARGS[@]/sweep.journal/out.csv}" >stdout 2>stderr)
rc=$?
desc="--journal equal to --out refused (exit $rc): $(cat "$tmp/same/stderr")"; ok [ $rc -eq 2 ] && grep -q "same file" "$tmp/same/stderr" && cmp -s "$tmp/ref/sweep.journal" "$tmp/same/out.csv"
(cd "$tmp/same" && "$BIN" "${ARGS[@]/sweep.journal/out.summary.csv}" >stdout 2>stderr)
rc=$?
desc="--journal equal to F.summary.csv refused (exit $rc)"; ok [ $rc -eq 2 ] && grep -q "same file" "$tmp/same/stderr" && [ ! -e "$tmp/same/out.summary.csv" ]
(cd "$tmp/same" && ln -s sweep.journal link.journal && "$BIN" "${ARGS[@]/sweep.journal/link.journal}" --out sweep.journal >stdout 2>stderr)
rc=$?
desc="--journal a symlink to --out refused (exit $rc)"; ok [ $rc -eq 2 ] && grep -q "same file" "$tmp/same/stderr" && cmp -s "$tmp/ref/sweep.journal" "$tmp/same/sweep.journal"

# two sweeps on one journal: the second is refused while the first runs
mkdir -p "$tmp/lock"
(cd "$tmp/lock" && exec "$BIN" "${ARGS[@]}" >stdout 2>stderr) &
pid=$!
wait_records "$tmp/lock/sweep.journal" 1
(cd "$tmp/lock" && "$BIN" "${ARGS[@]/out.csv/other.csv}" >stdout2 2>stderr2)
rc=$?
wait $pid
desc="a second sweep on a journal in use refused (exit $rc): $(cat "$tmp/lock/stderr2")"; ok [ $rc -eq 2 ] && grep -q "in use" "$tmp/lock/stderr2" && [ ! -e "$tmp/lock/other.csv" ]
desc="... and the first finished alone: 16 records, once each"; ok [ "$(tasks_of "$tmp/lock/sweep.journal")" = "$ALL" ]

# SIGINT: honoured within a second even in the middle of a long task; exit 6;
# tables PARTIAL with exactly the journalled tasks; the rerun completes them
rm -f "$tmp/int/"*
(cd "$tmp/int" && exec "$BIN" "${ARGS[@]}" >stdout 2>stderr) &
pid=$!
wait_records "$tmp/int/sweep.journal" 4
kill -INT $pid
wait $pid
rc=$?
desc="SIGINT: exit status 6 ($rc), message: $(tail -1 "$tmp/int/stderr")"; ok [ $rc -eq 6 ]
desc="SIGINT: table written and marked PARTIAL"; ok grep -q '^# PARTIAL' "$tmp/int/out.csv"
rows=$(grep -vc '^#' "$tmp/int/out.csv")
jn=$(records "$tmp/int/sweep.journal")
desc="SIGINT: the partial table holds exactly the journalled tasks ($((rows - 1)) rows, $jn records)"; ok [ $((rows - 1)) -eq "$jn" ]
desc="SIGINT: no temporary left"; ok [ -z "$(ls "$tmp/int" | grep '\.tmp\.')" ]
(cd "$tmp/int" && "$BIN" "${ARGS[@]}" >stdout 2>stderr)
desc="rerun after SIGINT computes the $((16 - jn)) missing tasks: identical table"; ok [ "$(computed "$tmp/int/stderr")" = $((16 - jn)) ] && cmp -s "$tmp/ref/out.csv" "$tmp/int/out.csv"

# a long task in flight (model A R = 30 at v = 0.005: tens of seconds) is interrupted within a second
mkdir -p "$tmp/long"
(cd "$tmp/long" && exec "$BIN" sweep --v 0.005 --radius 30 --orientations 1 --threads 1 --out l.csv --journal l.journal >stdout 2>stderr) &
pid=$!
sleep 1.5
t0=$(date +%s.%N)
kill -INT $pid
wait $pid
rc=$?
dt=$(echo "$(date +%s.%N) - $t0" | bc)
desc="SIGINT mid-task: exit 6 ($rc) after $dt s (< 1 s), no record of the interrupted task"; ok [ $rc -eq 6 ] && [ "$(echo "$dt < 1" | bc)" = 1 ] && [ "$(records "$tmp/long/l.journal")" -eq 0 ]
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
