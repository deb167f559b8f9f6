#!/usr/bin/env bash
# Golden outputs (answer files, as SUNDIALS keeps them): the data lines of every figure CSV
# of reproduce --quick and impact --json of both models at v = 0.05, 0.1, 0.2 must be
# bitwise identical to tests/golden/. A refactor proves itself here; a change of results
# regenerates them (tests/golden/make_golden.sh) with the reason in the commit message.
set -eu
BIN=${DI_BIN:?set DI_BIN}
SRC=${DI_SRC:?set DI_SRC}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
DI_GOLDEN_KEEP="$tmp/q" bash "$SRC/tests/golden/make_golden.sh" "$BIN" "$tmp/g"
pass=0 fail=0
# the protocol of model A's figures is in their provenance lines (docs/reproduce.md "Model A's integrator")
for f in fig02 fig05 fig08 fig11; do
  if grep -q '^# model A: .*rkn4, dt 0.02 sqrt(m/kappa)' "$tmp/q/$f.csv"; then pass=$((pass + 1)); echo "PASS: $f.csv names rkn4, dt 0.02"
  else fail=$((fail + 1)); echo "FAIL: $f.csv does not name model A's integrator rkn4, dt 0.02"; fi
done
# every figure CSV, with its '#' lines, read by numpy and pandas as they are (docs/tables.md)
PY=
for p in "${PYTHON:-}" python3 /usr/bin/python3; do
  [ -n "$p" ] && "$p" -c 'import numpy, pandas' 2>/dev/null && { PY=$p; break; }
done
if [ -n "$PY" ]; then
  if "$PY" "$SRC/tests/read_tables.py" "$tmp"/q/*.csv > "$tmp/read.log"; then pass=$((pass + 1)); echo "PASS: $(tail -n 1 "$tmp/read.log")"
  else fail=$((fail + 1)); grep FAIL "$tmp/read.log"; echo "FAIL: figure CSVs not read by numpy/pandas"; fi
else
  echo "SKIP: no python3 with numpy and pandas: figure CSVs not read"
fi
for ref in "$SRC"/tests/golden/reproduce_quick/*.csv "$SRC"/tests/golden/impact_*.json; do
  rel=${ref#"$SRC"/tests/golden/}
  if cmp -s "$ref" "$tmp/g/$rel"; then pass=$((pass + 1)); echo "PASS: $rel identical"
  else fail=$((fail + 1)); echo "FAIL: $rel differs:"; diff "$ref" "$tmp/g/$rel" | head -5; fi
done
# and nothing new that has no golden file
for new in "$tmp"/g/reproduce_quick/*.csv; do
  [ -f "$SRC/tests/golden/reproduce_quick/$(basename "$new")" ] || {
    fail=$((fail + 1)); echo "FAIL: $(basename "$new") has no golden file"; }
done
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
