#!/bin/bash
# impact --body sphere (issue 15): both registered sphere models run through
# the CLI at a small size, checked against independent routes computed here:
#  - Hertz's quasi-static contact time for a sphere on a rigid wall (from the
#    models' continuum constants, docs/lattice3d.md and docs/sphere.md), cut to
#    the impact's definition (force above 1 % of its peak), within 6 %, and
#    Hertz at 2 v or v / 2 (a factor 2 in the speed, 13 % in the contact time;
#    a factor 2 in Y or M moves it 24 % or 32 %) must be outside that band.
#    Measured (session 5): lattice R 8 +1.7 %, +2.8 %; modal sphere at v 0.01,
#    lmax = wmax = 45: -1.3 % (-0.3 % at 90). The modal sphere is not tested at
#    0.02 c and above (a/R > 0.25: -6 % at 0.02, -12 % at 0.05, finite strain)
#    nor at 0.005 c (the a0 = 500/R wall's own give: +8 %): Hertz does not hold
#    there to better than the factor-2 margin;
#  - e -> 1 as v -> 0: 1 - e at 0.002 c below a tenth of 1 - e at 0.05 c;
#  - the energy error of sym4 falls by more than 8 when dt halves (order 4: 16);
#  - bad input (a disk-only option, a bad sphere parameter): exit 2, one line.
set -u
B=${DI_BIN:?}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
check() { if eval "$2"; then echo "PASS: $1"; else echo "FAIL: $1"; fail=1; fi; }
LAT="--model lattice --body sphere"
MOD="--model modal --body sphere"
run() { # name, args...
  local n=$1; shift
  "$B" impact "$@" --json >"$T/$n.json" 2>"$T/$n.err"; local rc=$?
  check "impact $* --json: exit 0" '[ $rc = 0 ] && [ -s "$T/$n.json" ]'
}
run l8a $LAT --radius 8 --v 0.04 --theta 17.19 --phi 22.92
run l8b $LAT --radius 8 --v 0.04
run l5hi $LAT --radius 5 --v 0.05
run l5lo $LAT --radius 5 --v 0.002
run l5h $LAT --radius 5 --v 0.05 --dt 0.01
run mhi $MOD --v 0.05
run mlo $MOD --v 0.002
run m01 $MOD --v 0.01 --lmax 45 --wmax 45
run mdt2 $MOD --v 0.05 --dt 0.02
run mdt1 $MOD --v 0.05 --dt 0.01
run disk --model lattice --radius 5 --v 0.05

"${PYTHON:-python3}" - "$T" <<'PY' || fail=1
import json, math, sys
T = sys.argv[1]
J = lambda n: json.load(open(f"{T}/{n}.json"))
bad = 0
def check(what, ok):
    global bad
    print(("PASS: " if ok else "FAIL: ") + what)
    bad |= not ok

def hertz_thr(M, R, Es, v):
    """Hertz, sphere on a rigid flat (F = 4/3 E* R^1/2 h^3/2): contact time 2.868 (M^2/(R E*^2 v))^(1/5),
    less the two ends where F < 1 % of the peak (h ~ v t there, F ~ h^3/2)."""
    kh = 4.0 / 3.0 * Es * math.sqrt(R) / M
    hmax = (5.0 * v * v / (4.0 * kh)) ** 0.4
    return 2.868 * (M * M / (R * Es * Es * v)) ** 0.2 - 2.0 * 0.01 ** (2.0 / 3.0) * hmax / v

TOL = 0.06
def near_hertz(t, hz):
    """t within TOL of Hertz, and Hertz at twice or half the speed outside TOL (the check can see a factor 2)."""
    return abs(t / hz(1.0) - 1) < TOL and abs(t / hz(2.0) - 1) > TOL and abs(t / hz(0.5) - 1) > TOL

# lattice sphere, k2 = k1/4 (isotropic): Y = 5 k1/(2 a), a = sqrt 2 d0, sigma 1/4, rho = sqrt 2 m/d0^3,
# c = sqrt(Y/rho) = (sqrt 5/2) d0 sqrt(k1/m); M = n_points m (the actual ball, not rho 4/3 pi R^3)
Y, s = 5.0 / (2.0 * math.sqrt(2.0)), 0.25
c = math.sqrt(Y / math.sqrt(2.0))
check(f"lattice c from Y and rho = sqrt(5)/2 ({c:.6f})", abs(c - math.sqrt(5) / 2) < 1e-12)
for n in ("l8a", "l8b"):
    j = J(n)
    R, N, v = j["radius_d0"], j["n_points"], j["v"]
    hz = lambda f: hertz_thr(N, R, Y / (1 - s * s), f * v * c) * c / R   # in R/c, the JSON's time unit
    th = hz(1.0)
    check(f"lattice R 8 ({n}, theta {j['theta_deg']:.4g}, phi {j['phi_deg']:.4g}): body sphere in JSON, contact time "
          f"{j['contact_time']:.4f} R/c vs Hertz {th:.4f} ({100 * (j['contact_time'] / th - 1):+.1f} %, tol {100 * TOL:.0f} %; "
          f"Hertz at 2v, v/2: {100 * (j['contact_time'] / hz(2.0) - 1):+.1f} %, {100 * (j['contact_time'] / hz(0.5) - 1):+.1f} %)",
          j.get("body") == "sphere" and near_hertz(j["contact_time"], hz))
# modal sphere: R = M = c = 1, Y = rho c^2 = 3/(4 pi)
for n in ("m01",):
    j = J(n)
    hz = lambda f: hertz_thr(1.0, 1.0, 3.0 / (4.0 * math.pi) / (1 - j["sigma"] ** 2), f * j["v"])
    th = hz(1.0)
    check(f"modal sphere v {j['v']}: contact time {j['contact_time']:.4f} R/c vs Hertz {th:.4f} "
          f"({100 * (j['contact_time'] / th - 1):+.1f} %, tol {100 * TOL:.0f} %; Hertz at 2v, v/2: "
          f"{100 * (j['contact_time'] / hz(2.0) - 1):+.1f} %, {100 * (j['contact_time'] / hz(0.5) - 1):+.1f} %)",
          j.get("body") == "sphere" and near_hertz(j["contact_time"], hz))
# e -> 1 as v -> 0 (a cube face toward the wall for the lattice)
for hi, lo in (("l5hi", "l5lo"), ("mhi", "mlo")):
    a, b = J(hi), J(lo)
    check(f"{a['model']} sphere: 1 - e = {1 - b['e']:.3g} at 0.002 c < (1 - e = {1 - a['e']:.3g} at 0.05 c) / 10; both e < 1",
          0 < 1 - b["e"] < (1 - a["e"]) / 10 and a["e"] < 1)
# sym4 is order 4: halving dt cuts the energy error by ~16
for h2, h1 in (("l5hi", "l5h"), ("mdt2", "mdt1")):
    a, b = J(h2), J(h1)
    r = a["energy_error"] / b["energy_error"]
    check(f"{a['model']} sphere sym4: energy error {a['energy_error']:.3g} at dt {a['dt']} / {b['energy_error']:.3g} at dt {b['dt']} "
          f"= {r:.1f} > 8; e moves {abs(a['e'] - b['e']):.2g} < 1e-4", r > 8 and abs(a["e"] - b["e"]) < 1e-4 and a["energy_error"] < 1e-4)
# --model lattice alone is still the disk
d = J("disk")
check("--model lattice alone is the disk (no body key, n_points of a disk R 5)", "body" not in d and d["n_points"] < 200)
sys.exit(bad)
PY

# bad input: one line naming the option, exit 2, nothing on stdout
for bad in "--nmax 3|$LAT --radius 5" "--radius 3|$MOD" "--k2 0.3|--model lattice" "--lmax 3|--model modal" \
           "--wmax 0|$MOD" "--radius 1|$LAT" "--npanel 1|$MOD" "--body cube|"; do
  opt=${bad%%|*}; rest=${bad#*|}
  so=$("$B" impact --v 0.05 $rest $opt 2>"$T/err"); rc=$?
  name=${opt%% *}
  check "impact $rest $opt: exit 2, one line naming $name, no stdout ($(head -c 160 "$T/err"))" \
    '[ $rc = 2 ] && [ "$(wc -l <"$T/err")" = 1 ] && grep -q -- "$name" "$T/err" && [ -z "$so" ]'
done
exit $fail
