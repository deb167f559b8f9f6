#!/bin/bash
# --body disk|sphere on impact, sweep, modes, compress (issue 15), and --help
# naming each model/body once:
#  - sweep --body sphere: the rows of an orientation sweep are the impacts of
#    `impact --theta` at the same angles (an independent route: one body per
#    run), they differ between orientations (the sphere's own theta field is
#    set, not the disk's), the header and --json name the body;
#  - compress --body sphere runs and its header names the body, the 3D Hertz
#    series period differs from the 2D one printed for a disk;
#  - modes --body disk / sphere / cube: disk table, sphere table, exit 2;
#  - extrapolate --body sphere: its grid cells are the impacts of those bodies
#    (impact --model modal --body sphere --lmax K --wmax K --a0 A), e and N;
#  - --help of impact, sweep, compress: every option once, and within a line
#    no model/body label twice (the duplicate "lattice: ...; lattice: ..." of
#    two registered bodies).
set -u
B=${DI_BIN:?}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
check() { if eval "$2"; then echo "PASS: $1"; else echo "FAIL: $1"; fail=1; fi; }
LAT="--model lattice --body sphere --radius 4"

# sweep over three orientations vs three single impacts
"$B" sweep $LAT --v 0.05 --orientations 3 --quiet --out "$T/sw.csv" >"$T/sw.txt" 2>"$T/sw.err"; rc=$?
check "sweep $LAT --orientations 3: exit 0" '[ $rc = 0 ] && [ -s "$T/sw.csv" ]'
check "sweep header names the body" 'grep -q "^# model lattice, body sphere, points" "$T/sw.csv"'
for th in 2.5 5 7.5; do
  "$B" impact $LAT --v 0.05 --theta $th --json >"$T/i$th.json" 2>/dev/null
done
"$B" sweep $LAT --v 0.05 --theta 5 --quiet --json >"$T/swj.json" 2>/dev/null; rc=$?
check "sweep --theta 5 --json: exit 0" '[ $rc = 0 ]'
"${PYTHON:-python3}" - "$T" <<'PY' || fail=1
import json, sys
T = sys.argv[1]
bad = 0
def check(what, ok):
    global bad
    print(("PASS: " if ok else "FAIL: ") + what); bad |= not ok
rows = [l.split(",") for l in open(f"{T}/sw.csv") if l[0].isdigit()]
e = {float(r[2]): float(r[5]) for r in rows}
for th in (2.5, 5.0, 7.5):
    j = json.load(open(f"{T}/i{th:g}.json"))
    check(f"sweep row theta {th}: e {e.get(th)} = impact --theta {th}: {j['e']} (to 1e-12)", abs(e.get(th, 9) - j["e"]) < 1e-12)
check(f"the three orientations differ (spread {max(e.values()) - min(e.values()):.2g} > 1e-4)", max(e.values()) - min(e.values()) > 1e-4)
s = json.load(open(f"{T}/swj.json"))
check(f"sweep --json names the body ({s.get('body')}) and theta 5: e {s['speeds'][0]['e_mean']} = impact {json.load(open(f'{T}/i5.json'))['e']}",
      s.get("body") == "sphere" and s["theta_deg"] == [5] and abs(s["speeds"][0]["e_mean"] - json.load(open(f"{T}/i5.json"))["e"]) < 1e-12)
sys.exit(bad)
PY

# a disk sweep's header is unchanged (no body word)
"$B" sweep --model modal --nmax 6 --kmax 6 --v 0.1 --quiet --out "$T/swd.csv" >/dev/null 2>&1
check "disk sweep header has no body word" 'grep -q "^# model modal, modes" "$T/swd.csv"'

# compress
"$B" compress --model modal --body sphere --lmax 10 --wmax 10 --g 0.01 --tmax 60 --out "$T/c.csv" >"$T/c.txt" 2>"$T/c.err"; rc=$?
check "compress --model modal --body sphere: exit 0, header names the body, 3D Hertz in series" \
  '[ $rc = 0 ] && grep -q "^# compress (Fig. 4): model modal, body sphere, modes" "$T/c.csv" && grep -q "3D Hertz compliance" "$T/c.txt"'
"$B" compress --model modal --nmax 6 --kmax 6 --g 0.01 --tmax 60 >"$T/cd.txt" 2>&1
check "compress of a disk: the 2D Hertz compliance" 'grep -q "2D Hertz compliance" "$T/cd.txt"'
"$B" compress $LAT --g 0.01 --tmax 5 >"$T/cl.txt" 2>&1; rc=$?
check "compress $LAT: exit 0 (lattice sphere)" '[ $rc = 0 ] && grep -q "lattice sphere (points" "$T/cl.txt"'

# extrapolate --body sphere: every grid cell is the impact of that body (lmax = wmax = K, a0, dt scaled by 500/a0)
"$B" extrapolate --body sphere --v 0.1 --a0 500,1000 --nk 8,12 --quiet --out "$T/ex.csv" >/dev/null 2>"$T/ex.err"; rc=$?
check "extrapolate --body sphere: exit 0, header names the body" '[ $rc = 0 ] && grep -q "^# model modal, body sphere" "$T/ex.csv"'
for cell in "8 500 0.005" "12 1000 0.0025"; do
  set -- $cell
  "$B" impact --model modal --body sphere --lmax $1 --wmax $1 --a0 $2 --dt $3 --v 0.1 --json >"$T/ex_$1.json" 2>/dev/null
done
"${PYTHON:-python3}" - "$T" <<'PY' || fail=1
import json, sys
T = sys.argv[1]
rows = {(int(l.split(",")[1]), float(l.split(",")[0])): l.split(",") for l in open(f"{T}/ex.csv") if l[0].isdigit()}
bad = 0
for K, a0 in ((8, 500.0), (12, 1000.0)):
    j = json.load(open(f"{T}/ex_{K}.json")); r = rows[(K, a0)]
    ok = abs(float(r[5]) - j["e"]) < 1e-12 and int(r[2]) == j["n_modes"]
    print(("PASS: " if ok else "FAIL: ") + f"extrapolate cell K {K}, a0 {a0}: e {r[5]}, N {r[2]} = impact e {j['e']}, n_modes {j['n_modes']}")
    bad |= not ok
sys.exit(bad)
PY
so=$("$B" extrapolate --body sphere --sigma 0.6 2>"$T/err"); rc=$?
check "extrapolate --body sphere --sigma 0.6: exit 2, one line naming --sigma" '[ $rc = 2 ] && [ "$(wc -l <"$T/err")" = 1 ] && grep -q -- "--sigma" "$T/err" && [ -z "$so" ]'

# modes --body
"$B" modes --body disk --nmax 3 --kmax 6 --out "$T/md.csv" 2>/dev/null; rc=$?
check "modes --body disk: the disk table (columns n,l,parity)" '[ $rc = 0 ] && head -1 "$T/md.csv" | grep -q "^n,l,parity"'
"$B" modes --body sphere --lmax 3 --wmax 8 --out "$T/ms.csv" 2>/dev/null; rc=$?
check "modes --body sphere: the sphere table (family,n,l,omega_ct)" '[ $rc = 0 ] && head -1 "$T/ms.csv" | grep -q "^family,n,l,omega_ct"'
so=$("$B" modes --body cube 2>"$T/err"); rc=$?
check "modes --body cube: exit 2, one line naming --body, no stdout" '[ $rc = 2 ] && [ "$(wc -l <"$T/err")" = 1 ] && grep -q -- "--body" "$T/err" && [ -z "$so" ]'

# --help: each option once; no model/body label twice in one line
for cmd in impact sweep compress; do
  "$B" $cmd --help >"$T/h.txt" 2>&1
  d=$(awk '$1 ~ /^--/ {print $1}' "$T/h.txt" | sort | uniq -d | tr '\n' ' ')
  check "$cmd --help: every option once (duplicates: '$d')" '[ -z "$d" ]'
  "${PYTHON:-python3}" - "$T/h.txt" "$cmd" <<'PY' || fail=1
import re, sys
bad = []
for line in open(sys.argv[1]):
    # a label as the help writes it: "lattice disk: ...", "modal sphere = ...", "... in R/c", "... sym4"
    labels = re.findall(r"\b((?:lattice|modal) (?:disk|sphere))(?=:| =| in |\s+(?:verlet|sym4|rkn4|bm4|rk4)\b)", line)
    dup = {x for x in labels if labels.count(x) > 1}
    bare = re.findall(r"(?<!--wall )\b(lattice|modal):", line)   # an unlabelled body (the old form); "--wall lattice:" names a wall, not a body
    if dup or bare: bad.append((line.split()[0], sorted(dup), bare))
ok = not bad
print(("PASS: " if ok else "FAIL: ") + f"{sys.argv[2]} --help: each model/body label at most once per option {bad[:3]}")
for opt in ("--a0", "--radius", "--sigma", "--temperature", "--dt"):
    line = next((l for l in open(sys.argv[1]) if l.split()[:1] == [opt]), "")
    if sys.argv[2] == "impact" and opt in ("--a0", "--temperature", "--dt"):
        n = sum(x in line for x in ("lattice disk", "modal disk", "lattice sphere", "modal sphere"))
        print(("PASS: " if n == 4 else "FAIL: ") + f"impact --help {opt} names all four model/body pairs ({n})")
        ok &= n == 4
sys.exit(0 if ok else 1)
PY
done
exit $fail
