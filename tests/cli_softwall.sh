#!/usr/bin/env bash
# A very soft exponential wall (a0 R ~ 0.01) against independent routes:
#  - a run that can work separates: model B (modal disk) at --a0 0.01 /R, v 0.1 c. The wall
#    energy is then A exp(-a0 y) for the whole disk (a0 R << 1: the body moves rigidly), so
#    the start-to-end time is the rigid body's in an exponential potential, from the level
#    eps KE down to the turn and back: t_end = 2 (ln(1/eps) + 2 ln 2) / (a0 v) with
#    eps = 1e-12 (the start and end criterion, impact.h), within 1e-4; and e = 1 within 1e-9
#    (a potential that varies on a scale 100 R excites no vibration). Before the fix the
#    step cap was 2 y_gap/v + the contact span (57693 R/c here, t_end 58035): exit 3 after
#    the whole run, "no separation from the wall".
#  - what cannot work is refused before computing (exit 2, one line naming --a0 and --v):
#    a wall whose energy, with the body touching y = 0, is so far below the kinetic energy
#    that a rigid body would sink more than its radius through it (lattice --a0 0.001 at
#    0.1 c: 116 R; it used to run for hours). The sweep checks its fastest speed.
#  - a stiff wall at high speed is not refused (lattice a0 100/d0 at v = 2 c: the rigid
#    body would sink 0.02 d0; the elastic disk spreads the load and bounces).
set -u
B=${DI_BIN:?set DI_BIN to the diskimpact binary}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
check() { if eval "$2"; then echo "PASS: $1"; else echo "FAIL: $1"; fail=1; fi; }

"$B" impact --model modal --nmax 4 --kmax 4 --a0 0.01 --v 0.1 --dt 0.05 --json >"$T/soft.json" 2>"$T/soft.err"
rc=$?
check "modal disk, --a0 0.01, v 0.1: exit 0 ($(head -c 200 "$T/soft.err"))" '[ $rc = 0 ]'
if [ $rc = 0 ]; then
  "${PYTHON:-python3}" - "$T/soft.json" <<'PY' || fail=1
import json, math, sys
j = json.load(open(sys.argv[1]))
a0, v, eps = j["a0"], j["v"], 1e-12
t = 2.0 * (math.log(1.0 / eps) + 2.0 * math.log(2.0)) / (a0 * v)
ok_t = abs(j["t_end"] / t - 1.0) < 1e-4
ok_e = abs(j["e"] - 1.0) < 1e-9
print(("PASS" if ok_t else "FAIL") + f": t_end {j['t_end']:.6g} R/c vs rigid body in exp(-a0 y) {t:.6g} "
      f"({j['t_end'] / t - 1:+.2e}, tol 1e-4)")
print(("PASS" if ok_e else "FAIL") + f": e = {j['e']!r}, |e - 1| < 1e-9")
sys.exit(0 if ok_t and ok_e else 1)
PY
fi

refuse() {  # refuse WHAT args...
  local what=$1
  shift
  timeout 20 "$B" "$@" >"$T/out" 2>"$T/err"
  local rc=$?
  check "$what: exit 2, one line naming --a0 and --v, nothing on stdout, no file ($(head -c 220 "$T/err"))" \
    '[ $rc = 2 ] && [ "$(wc -l <"$T/err")" = 1 ] && grep -q -- "--a0" "$T/err" && grep -q -- "--v" "$T/err" && [ ! -s "$T/out" ] && [ ! -e "$T/o.csv" ]'
}
refuse "lattice --a0 0.001 at 0.1 c" impact --v 0.1 --a0 0.001 --trace "$T/o.csv"
refuse "lattice R 20 --wall rim --a0 0.05 at 0.1 c" impact --v 0.1 --a0 0.05 --wall rim
refuse "modal disk --a0 0.01 at 0.5 c" impact --model modal --v 0.5 --a0 0.01
refuse "sweep: its fastest speed (0.5 c) on --a0 0.1" sweep --v 0.01,0.5 --a0 0.1 --radius 3 --orientations 1 --out "$T/o.csv"

"$B" impact --v 2 --radius 3 --json >"$T/fast.json" 2>"$T/fast.err"
rc=$?
check "lattice a0 100/d0 at 2 c is not refused: exit 0 ($(head -c 160 "$T/fast.err"))" '[ $rc = 0 ] && [ -s "$T/fast.json" ]'
exit $fail
