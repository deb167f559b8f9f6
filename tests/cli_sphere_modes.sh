#!/bin/bash
# modes --body sphere: the 3D sphere's mode table as CSV (issue 15), read back
# by numpy; frequencies checked against Lamb's closed forms computed here.
set -u
B=${DI_BIN:?}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
check() { if eval "$2"; then echo "PASS: $1"; else echo "FAIL: $1"; fail=1; fi; }
probe=$("$B" modes --body sphere --lmax 1 --wmax 6 2>&1 >/dev/null); rc=$?
if [ $rc = 2 ] && grep -q -- "--body" <<<"$probe"; then
  echo "SKIP: 'modes --body sphere' is not hooked into app/cmd_modes.c yet ($probe)"
  exit 77
fi
"$B" modes --body sphere --sigma 0.25 --lmax 12 --wmax 20 --out "$T/m.csv"; rc=$?
check "modes --body sphere --sigma 0.25 --out: exit 0, file written" '[ $rc = 0 ] && [ -s "$T/m.csv" ]'
check "columns family,n,l,omega_ct first" '[ "$(head -n 1 "$T/m.csv" | cut -d, -f1-4)" = "family,n,l,omega_ct" ]'
check "provenance line 2" '[ "$(sed -n 2p "$T/m.csv" | cut -c1-13)" = "# diskimpact " ]'
check "sigma in the parameter lines" 'grep -q "^# .*sigma = 0.25" "$T/m.csv"'
PY=
for p in "${PYTHON:-}" python3 /usr/bin/python3; do
  [ -n "$p" ] && "$p" -c 'import numpy' 2>/dev/null && { PY=$p; break; }
done
[ -n "$PY" ] || { echo "SKIP: no python3 with numpy (apt-get install python3-numpy)"; exit 77; }
"$PY" - "$T/m.csv" <<'PY'; rc=$?
import sys, math
import numpy as np
d = np.genfromtxt(sys.argv[1], names=True, comments='#', delimiter=',', dtype=None, encoding='utf-8')
s = 0.25
rlt = math.sqrt(2 * (1 - s) / (1 - 2 * s))
def roots(f, hi):   # own scan + bisection of a closed form
    out, x, h = [], 0.3, 1e-3
    while x + h <= hi:
        if (f(x) < 0) != (f(x + h) < 0):
            a, b = x, x + h
            for _ in range(60):
                m = 0.5 * (a + b)
                if (f(a) < 0) != (f(m) < 0): b = m
                else: a = m
            out.append(0.5 * (a + b))
        x += h
    return out
breath = roots(lambda K: (4 - K * K) * math.sin(K / rlt) - 4 * (K / rlt) * math.cos(K / rlt), 20)
tors1 = roots(lambda K: (3 - K * K) * math.sin(K) - 3 * K * math.cos(K), 20)
fam, l, n, w = d['family'], d['l'], d['n'], d['omega_ct']
ok = True
def check(what, cond):
    global ok
    print(("PASS: " if cond else "FAIL: ") + what)
    ok = ok and bool(cond)
b = np.sort(w[(fam == 'spheroidal') & (l == 0)])
t1 = np.sort(w[(fam == 'torsional') & (l == 1)])
check("breathing rows = Lamb's k cot k = 1 - K^2/4 (%d roots, max err %.1e)" % (len(breath), np.max(np.abs(b - breath)) if len(b) == len(breath) else -1),
      len(b) == len(breath) >= 3 and np.max(np.abs(b - breath)) < 1e-9)
check("torsional l=1 rows = zeros of j_2 (%d roots)" % len(tors1), len(t1) == len(tors1) >= 5 and np.max(np.abs(t1 - tors1)) < 1e-9)
check("omega_cl = omega_ct c_t/c_l", np.allclose(d['omega_cl'] * rlt, w, rtol=1e-14))
check("multiplicity = 2l+1", np.all(d['multiplicity'] == 2 * l + 1))
check("no torsional l=0, no rigid modes (all omega_ct > 2)", not np.any((fam == 'torsional') & (l == 0)) and np.all(w > 2.0))
check("cutoff and lmax respected", np.all(w <= 20) and np.all(l <= 12) and set(fam) == {'spheroidal', 'torsional'})
seq = all(sorted(n[(fam == f) & (l == k)]) == list(range(np.sum((fam == f) & (l == k)))) for f in ('spheroidal', 'torsional') for k in range(13))
check("n = 0, 1, ... within each (family, l), ordered by omega", seq and all(np.all(np.diff(w[(fam == f) & (l == k)]) > 0) for f in ('spheroidal', 'torsional') for k in range(13)))
l2 = w[(fam == 'spheroidal') & (l == 2) & (n == 0)]
check("Lamb's gravest spheroidal l=2 at sigma 1/4: 2.640 (got %.5f)" % l2[0], abs(l2[0] - 2.640) < 6e-4)
sys.exit(0 if ok else 1)
PY
[ $rc = 0 ] || fail=1
out=$("$B" modes --body sphere --lmax 3 --wmax 8 2>/dev/null); rc=$?
check "stdout form (default sigma 1/3): 1/3 in the parameters" '[ $rc = 0 ] && grep -q "sigma = 0.3333333333333333," <<<"$out"'
for bad in "--sigma 0.5" "--sigma -1" "--lmax -1" "--lmax 401" "--wmax 0" "--wmax 1" "--wmax x" "--bogus 1"; do
  so=$("$B" modes --body sphere $bad --out "$T/bad.csv" 2>"$T/err"); rc=$?
  opt=${bad%% *}
  check "modes --body sphere $bad: exit 2, one line naming $opt, no stdout, no file" \
    '[ $rc = 2 ] && [ "$(wc -l <"$T/err")" = 1 ] && grep -q -- "$opt" "$T/err" && [ -z "$so" ] && [ ! -e "$T/bad.csv" ] && [ -z "$(ls "$T" | grep tmp)" ]'
done
exit $fail
