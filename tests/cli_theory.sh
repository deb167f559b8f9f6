#!/usr/bin/env bash
# diskimpact theory: bad or missing input exits 2 with one line naming the option; good input
# gives CSV with provenance; --help exits 0 everywhere.
set -u
B=${DI_BIN:?DI_BIN must point to the diskimpact binary}
fail=0
expect() { # expect RC WORD -- command...
  local want=$1 word=$2; shift 3
  local err out rc
  out=$("$B" "$@" 2>/tmp/cli_theory_err.$$); rc=$?
  err=$(cat /tmp/cli_theory_err.$$)
  if [ "$rc" != "$want" ]; then echo "FAIL: $* -> rc $rc, want $want ($err)"; fail=1; return; fi
  if [ "$want" = 2 ]; then
    if [ "$(printf '%s\n' "$err" | wc -l)" != 1 ] || ! printf '%s' "$err" | grep -q -- "$word"; then
      echo "FAIL: $* -> message '$err' should be one line naming '$word'"; fail=1; return; fi
  fi
  echo "PASS: $* (rc $rc)"
}
expect 2 subcommand -- theory
expect 2 bogus -- theory bogus
expect 2 "exactly one" -- theory hertz
expect 2 "exactly one" -- theory hertz --h 0.1 --F 0.1
expect 2 "--h" -- theory hertz --h abc
expect 2 "--h" -- theory hertz --h -1
expect 2 "--sigma" -- theory hertz --h 0.1 --sigma 1
expect 2 "--constant" -- theory hertz --h 0.1 --constant foo
expect 2 "--v" -- theory quasistatic --A 0.1
expect 2 "--v" -- theory quasistatic --v 0
expect 2 "--v" -- theory quasistatic --v 0.1,,0.2
expect 2 "--v" -- theory quasistatic --v 1.5
expect 2 "--A" -- theory quasistatic --v 0.1 --A -1
expect 2 "--A" -- theory quasistatic --v 0.1 --A
expect 2 "--end" -- theory quasistatic --v 0.1 --end never
expect 2 "--v" -- theory contact-time
expect 2 "--Rhat" -- theory thermal --Rhat 1
expect 2 "--domain" -- theory thermal --Rhat 10 --domain round
expect 2 "--dim" -- theory plastic --dim 4
expect 2 "same number" -- theory plastic --v 1,2,3 --e 1,2
expect 2 "--k" -- theory quasistatic3d --v 0.1 --k 0
expect 2 "unknown option" -- theory quasistatic3d --v 0.1 --speed 3
expect 2 "unexpected" -- theory thermal --Rhat 10 stray
for s in "" hertz quasistatic contact-time thermal plastic quasistatic3d; do
  expect 0 "" -- theory $s --help
done
# good input: provenance, units line, header, one row per value
out=$("$B" theory quasistatic --v 0.01,0.1 --A 0) || { echo "FAIL: quasistatic run"; fail=1; }
printf '%s\n' "$out" | grep -q '^# diskimpact' || { echo "FAIL: no provenance"; fail=1; }
printf '%s\n' "$out" | grep -q '^# units' || { echo "FAIL: no units line"; fail=1; }
[ "$(printf '%s\n' "$out" | grep -c '^0\.')" = 2 ] || { echo "FAIL: expected 2 data rows"; fail=1; }
# e = 1 at A = 0 in the CSV (column 2)
printf '%s\n' "$out" | awk -F, '/^0\./ { if ($2 < 1 - 1e-8 || $2 > 1 + 1e-8) exit 1 }' || { echo "FAIL: e != 1 at A = 0"; fail=1; }
out=$("$B" theory thermal --Rhat 1000) || { echo "FAIL: thermal run"; fail=1; }
printf '%s\n' "$out" | awk -F, '/^1000,/ { if ($2 < 6.28 || $2 > 6.2832) exit 1; found = 1 } END { exit !found }' \
  || { echo "FAIL: thermal G(1000) not near 2 pi"; fail=1; }
rm -f /tmp/cli_theory_err.$$
[ $fail = 0 ] && echo "all CLI theory checks passed"
exit $fail
