#!/usr/bin/env bash
# Model A's integrator in the paper's figures (docs/reproduce.md "Model A's integrator"; label heavy:
# the Release suite only, like the other cli_reproduce tests):
# reproduce integrates model A with rkn4 (McLachlan's SB3A) at dt = 0.02 sqrt(m/kappa) instead
# of sym4 (Forest-Ruth) at 5e-3. Checked against an independent route, classical RK4 at
# dt 6.4e-4 (the paper's step / 2.5; halving it moves e by 4e-14 and the contact time by
# 4e-8 R/c at a0 = 100/d0, v = 0.15c), on elastic impacts (R = 10 d0) of
# the figures' walls (a0 = 100/d0: Figs. 5, 8, 9, 11; a0 = 25/d0: Fig. 2):
#   - |e(rkn4, 0.02) - e(rk4)| <= 1e-7, the documented tolerance, and at the stiff wall's
#     fastest elastic speed at least 5x closer to the reference than the older sym4 protocol;
#   - contact time within 3e-3 d0/c = 3e-4 R/c of the reference (the documented tolerance:
#     the 1% crossings are interpolated linearly between steps, an O(dt^2) error);
#   - relative energy error <= 1e-8;
#   - bad values of --integrator-a / --dt-a: exit 2, one line naming the option.
set -eu
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"   # BIN, $tmp, pass/fail, ok
G="--radius 10 --theta 2.5"

for case in "100 0.15" "100 0.02" "25 0.1"; do
  set -- $case
  a0=$1 v=$2
  "$BIN" impact $G --a0 "$a0" --v "$v" --integrator rk4 --dt 6.4e-4 --json > "$tmp/ref_${a0}_${v}.json"
  "$BIN" impact $G --a0 "$a0" --v "$v" --integrator rkn4 --dt 0.02 --json > "$tmp/new_${a0}_${v}.json"
  "$BIN" impact $G --a0 "$a0" --v "$v" --integrator sym4 --dt 5e-3 --json > "$tmp/old_${a0}_${v}.json"
  desc="a0 $a0, v $v: rkn4 dt 0.02 within 1e-7 of RK4 dt 6.4e-4 in e, 3e-4 R/c in contact time, energy error <= 1e-8"
  ok "${PYTHON:-python3}" - "$tmp/ref_${a0}_${v}.json" "$tmp/new_${a0}_${v}.json" <<'EOF'
import json, sys
r, n = (json.load(open(p)) for p in sys.argv[1:3])
de, dtau = abs(n["e"] - r["e"]), abs(n["contact_time"] - r["contact_time"])
print("    |de| = %.2e, |dtau| = %.2e R/c, energy error %.1e (rk4: %.1e)" % (de, dtau, n["energy_error"], r["energy_error"]))
sys.exit(0 if de <= 1e-7 and dtau <= 3e-4 and n["energy_error"] <= 1e-8 and n["plastic_flips_max"] == 0 else 1)
EOF
done
desc="a0 100, v 0.15: rkn4 at dt 0.02 is >= 5x closer to the reference e than sym4 at dt 5e-3 (with 2.4x fewer forces)"
ok "${PYTHON:-python3}" - "$tmp/ref_100_0.15.json" "$tmp/new_100_0.15.json" "$tmp/old_100_0.15.json" <<'EOF'
import json, sys
r, n, o = (json.load(open(p)) for p in sys.argv[1:4])
dn, do = abs(n["e"] - r["e"]), abs(o["e"] - r["e"])
print("    |de| rkn4 %.2e (%d forces), sym4 %.2e (%d forces)" % (dn, n["force_evals"], do, o["force_evals"]))
sys.exit(0 if 5 * dn <= do and 2 * n["force_evals"] < o["force_evals"] else 1)
EOF

# bad input: exit 2, one line naming the option, nothing written
bad() {
  desc="reproduce $*: exit 2, one line naming the option"
  set +e
  "$BIN" reproduce --quick --only fig1 --out "$tmp/bad" "$@" > "$tmp/out" 2> "$tmp/err"
  st=$?
  set -e
  ok test "$st" -eq 2 -a ! -s "$tmp/out" -a "$(wc -l < "$tmp/err")" -eq 1 -a ! -e "$tmp/bad/fig01.csv"
  grep -q -- "${1%%=*}" "$tmp/err" || { echo "    message does not name $1: $(cat "$tmp/err")"; fail=$((fail + 1)); }
}
bad --integrator-a rk5
bad --dt-a 0
bad --dt-a 0.5
bad --dt-a x
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
