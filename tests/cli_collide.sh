#!/usr/bin/env bash
# diskimpact collide (two bodies, CM frame): JSON keys present and finite (e_t null head-on,
# never NaN), momentum conserved to round-off in the output, the mirror pair (theta = 0 and its
# own mirror image) at relative speed v against the wall impact at v/2 with wall stiffness
# 2 a0 (docs/collide.md: equal up to 1.06e-6, the non-mirror pairs and the taper; asserted
# 1e-5, a change of the law or of the speed mapping moves it by >1e-3), b > 0 gives a finite
# e_t and spins and an impulse turned off the y axis, B-B (model B) mirror pair = B-wall at
# (v/2, 2 a0) to 1e-12, B-B off-centre/spinning/thermal (parity all automatic, conservation, seeds),
# B-B of different disks (--radius2, --density2, --young2: label exchange in converted units, mass
# and spin units, conservation with unequal masses, one large stiff disk -> the wall at rate 1/r),
# the text report, bad input (exit 2,
# one line naming the option, nothing on stdout), numerical failure (exit 3).
set -eu
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"   # BIN, $tmp, pass/fail, ok
PY=${PYTHON:-python3}   # PYTHON: the interpreter CMake found (DI_PYTHON)
command -v "$PY" >/dev/null || { echo "SKIP: no python3 to read JSON"; exit 77; }
jq_() { "$PY" -c "import json,sys,math; d=json.load(open('$1')); sys.exit(0 if ($2) else 1)"; }
jget() { "$PY" -c "import json; d=json.load(open('$1')); print(repr($2))"; }

R=5
"$BIN" collide --v 0.2 --radius $R --integrator sym4 --dt 0.01 --json > "$tmp/head.json"
desc="head-on: JSON keys present"
ok jq_ "$tmp/head.json" "all(k in d for k in ['e','e_t','e_imp','contact_time','peak_force','energy_left','n_points','bodies','k_in','dP','dL','energy_error','pair','integrator','dt','seed','version','git','argv','units'])"
desc="head-on: e, contact time, peak force, energy left finite and physical (0 < e < 1, energy left > 0)"
ok jq_ "$tmp/head.json" "0 < d['e'] < 1 and d['contact_time'] > 0 and d['peak_force'] > 0 and all(math.isfinite(x) and x > 0 for x in d['energy_left'])"
desc="head-on: e_t and the top-level spins null (no tangential motion to measure), not NaN"
ok jq_ "$tmp/head.json" "d['e_t'] is None and d['omega_out'] == [None, None]"
desc="head-on: no NaN or Infinity anywhere in the JSON text"
ok bash -c "! grep -Eiq 'nan|infinity' '$tmp/head.json'"
desc="n_points of each body: 91 (R = 5) in the array and in each body object"
ok jq_ "$tmp/head.json" "d['n_points'] == [91, 91] and [b['n_points'] for b in d['bodies']] == [91, 91] and [b['model'] for b in d['bodies']] == ['lattice'] * 2"
desc="momentum conserved to round-off: dP <= 1e-12 N v, dL <= 1e-11 N v"
ok jq_ "$tmp/head.json" "d['dP'] <= 1e-12 * 91 * 0.2 and d['dL'] <= 1e-11 * 91 * 0.2"
desc="energy balance of the output (theta = 0: no spin): e^2 + energy left / K_in = 1 within the run's energy error"
ok jq_ "$tmp/head.json" "abs(1 - d['e']**2 - sum(d['energy_left_fraction'])) <= 10 * d['energy_error'] + 1e-9 and max(abs(b['omega_out']) for b in d['bodies']) < 1e-12"
desc="identical mirror bodies: equal energy left (to 1e-9 K_in)"
ok jq_ "$tmp/head.json" "abs(d['energy_left'][0] - d['energy_left'][1]) <= 1e-9 * d['k_in']"

# the mirror image: relative speed v = each disk meeting the midline at v/2; pair a0 -> wall 2 a0
"$BIN" impact --v 0.1 --radius $R --a0 50 --integrator sym4 --dt 0.01 --json > "$tmp/wall.json"
ew=$(jget "$tmp/wall.json" "d['e']"); ec=$(jget "$tmp/head.json" "d['e']")
desc="mirror pair at v = 0.2 (pair a0 25) = wall impact at v/2 = 0.1 (wall a0 50): e $ec vs $ew within 1e-5"
ok awk -v a="$ec" -v b="$ew" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= 1e-5) }'
"$BIN" impact --v 0.2 --radius $R --a0 50 --integrator sym4 --dt 0.01 --json > "$tmp/wall2.json"
ew2=$(jget "$tmp/wall2.json" "d['e']")
desc="the mapping is v/2, not v: the wall at v = 0.2 differs from the pair by > 1e-3 ($ew2)"
ok awk -v a="$ec" -v b="$ew2" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d > 1e-3) }'

# B-B (model B, di_collide_modal_run): the mirror pair is the B-wall at (v/2, 2 a0) exactly (coll-b: 6e-15)
"$BIN" collide --model modal --v 0.2 --json > "$tmp/bb.json"
"$BIN" impact --model modal --v 0.1 --a0 1000 --integrator sym4 --dt 0.005 --json > "$tmp/bw.json"
eb=$(jget "$tmp/bb.json" "d['e']"); ebw=$(jget "$tmp/bw.json" "d['e']")
desc="B-B mirror pair at v = 0.2 (rim law a0 500) = B-wall at v/2 (a0 1000): e $eb vs $ebw within 1e-12"
ok awk -v a="$eb" -v b="$ebw" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= 1e-12) }'
desc="B-B JSON: n_modes of both bodies, kind B-B, e_t and the top-level spins null (body spins 0), pair a0 = the modal a0 500"
ok jq_ "$tmp/bb.json" "d['kind'] == 'B-B' and d['n_modes'] == [424, 424] and d['e_t'] is None and d['omega_out'] == [None, None] and d['bodies'][0]['omega_out'] == 0 and d['pair']['a0'] == 500 and d['pair']['r0'] is None"

# B-B off-centre, spinning, thermal (collide_modal_obl.c): built with parity all for b > 0 or a spin
"$BIN" collide --model modal --nmax 10 --kmax 10 --v 0.2 --b 0.3 --omega1 0.1 --json > "$tmp/bbo.json"
desc="B-B b = 0.3, omega1 0.1: parity all (99 modes each), e, e_imp, e_t, both spins finite; spin 1 kept to 2%, spin 2 torqued"
ok jq_ "$tmp/bbo.json" "d['n_modes'] == [99, 99] and all(isinstance(x, float) and math.isfinite(x) for x in [d['e'], d['e_t'], d['e_imp']] + d['omega_out']) and 0 < d['e'] < 1 and abs(d['omega_out'][0] - 0.1) < 0.002 and 1e-6 < abs(d['omega_out'][1]) < 1e-2"
desc="B-B b = 0.3: momentum and angular momentum (orbital + p_theta) conserved to round-off"
ok jq_ "$tmp/bbo.json" "d['dP'] <= 1e-14 and d['dL'] <= 1e-14"
"$BIN" collide --model modal --nmax 10 --kmax 10 --v 0.2 --b 0.3 --omega1 0.1 --parity all --json > "$tmp/bbo2.json"
desc="B-B: --parity all given explicitly = the automatic choice (same e)"
ok jq_ "$tmp/bbo2.json" "d['e'] == $(jget "$tmp/bbo.json" "d['e']")"
"$BIN" collide --model modal --nmax 10 --kmax 10 --v 0.2 --temperature2 1e-7 --seed 4 --json > "$tmp/bbt.json"
"$BIN" collide --model modal --nmax 10 --kmax 10 --v 0.2 --temperature2 1e-7 --seed 5 --json > "$tmp/bbt5.json"
desc="B-B thermal body 2 (T 1e-7, 99 modes): energy in ~ 2T per mode (0.7-1.3), body 1 at rest, seed in the provenance; seed 5 another sample"
ok jq_ "$tmp/bbt.json" "0.7 < d['bodies'][1]['energy_in'] / (2e-7 * 99) < 1.3 and d['bodies'][0]['energy_in'] == 0 and d['seed'] == 4 and d['e_t'] is None and d['e'] != $(jget "$tmp/bbt5.json" "d['e']")"

# B-B of two different disks: body 2's --radius2, --density2, --young2 as ratios to body 1's, the
# run in body 1's units (R, M, c of body 1; spins in c/R_k, rim speed over body 1's c)
jq2() { "$PY" -c "import json,sys,math; a=json.load(open('$1')); b=json.load(open('$2')); sys.exit(0 if ($3) else 1)"; }
"$BIN" collide --model modal --v 0.2 --radius2 2 --json > "$tmp/r2.json"
# the same collision with the labels exchanged, in the big disk's units (R' = 2R, M' = 4M, same c):
# dt' = dt/2, a0' = 2 a0, lambda' = lambda R'/M' = 125
"$BIN" collide --model modal --v 0.2 --radius2 0.5 --dt 0.0025 --pair-a0 1000 --pair-v0 125 --json > "$tmp/r2s.json"
desc="B-B R2 = 2 R1: body 2's radius 2 and mass 4 (rho R^2) in body 1's units, K_in = mu v^2/2 with mu = 4/5"
ok jq_ "$tmp/r2.json" "[b['radius'] for b in d['bodies']] == [1, 2] and [b['mass'] for b in d['bodies']] == [1, 4] and abs(d['k_in'] - 0.5 * 0.8 * 0.04) <= 1e-15 and d['reference'].startswith('body 1')"
desc="B-B label exchange head-on, (R, 2R) against (2R, R) with the units converted: e to 1e-12, t_c x2, energies x4 swapped to 1e-9"
ok jq2 "$tmp/r2.json" "$tmp/r2s.json" "abs(a['e'] - b['e']) <= 1e-12 and abs(a['contact_time'] - 2 * b['contact_time']) <= 1e-9 * a['contact_time'] and all(abs(a['energy_left'][k] - 4 * b['energy_left'][1 - k]) <= 1e-9 * a['energy_left'][k] for k in (0, 1))"
desc="B-B R2 = 2 R1 head-on: energy balance of the output, 1 - e^2 = (E_left1 + E_left2)/K_in within the run's energy error; the big disk holds 9x the small one's"
ok jq_ "$tmp/r2.json" "abs(1 - d['e']**2 - sum(d['energy_left_fraction'])) <= 10 * d['energy_error'] + 1e-9 and d['energy_left'][1] > 3 * d['energy_left'][0]"
# general engine: off-centre, both spinning, body 2 of another material (M2 = 2 M1, c2 = 2 c1);
# exchanged: units R' = 2R, M' = 2M, c' = 2c, so v' = v/2, dt' = dt, a0' = 2 a0, lambda' = lambda R'/(M' c'^2),
# spins (rim speed over c) halved and exchanged, energies / 8
G="--model modal --nmax 10 --kmax 10 --b 0.3"
"$BIN" collide $G --v 0.2 --radius2 2 --density2 0.5 --young2 2 --omega1 0.05 --omega2 -0.03 --json > "$tmp/g2.json"
"$BIN" collide $G --v 0.1 --radius2 0.5 --density2 2 --young2 0.5 --omega1 -0.015 --omega2 0.025 --pair-a0 1000 --pair-v0 62.5 --json > "$tmp/g2s.json"
desc="B-B b 0.3, spins, R2 2, rho2 0.5, Y2 2: body 2's mass 2, c 2, omega_in as given (c/R2, rim speed over c1)"
ok jq_ "$tmp/g2.json" "d['bodies'][1]['mass'] == 2 and d['bodies'][1]['c'] == 2 and [b['omega_in'] for b in d['bodies']] == [0.05, -0.03]"
desc="B-B b 0.3 label exchange of unequal spinning disks: e, e_t, e_imp to 1e-10, spins (c/R, rim speed over c) halved and exchanged, energies x8"
ok jq2 "$tmp/g2.json" "$tmp/g2s.json" "all(abs(a[k] - b[k]) <= 1e-10 for k in ('e', 'e_t', 'e_imp')) and all(abs(a['omega_out'][k] - 2 * b['omega_out'][1 - k]) <= 1e-10 for k in (0, 1)) and all(abs(a['energy_left'][k] - 8 * b['energy_left'][1 - k]) <= 1e-8 * a['energy_left'][k] for k in (0, 1))"
desc="B-B b 0.3, unequal masses: momentum and angular momentum conserved to round-off ((M1 + M2) v = 0.6)"
ok jq_ "$tmp/g2.json" "d['dP'] <= 1e-14 * 0.6 and d['dL'] <= 1e-14 and 0 < d['e'] < 1"
"$BIN" collide $G --v 0.2 --radius2 2 --density2 0.5 --young2 2 --temperature2 1e-7 --json > "$tmp/g2t.json"
desc="B-B thermal body 2 of another material: --temperature2 in body 1's M c^2, energy in ~ 2T per mode (0.7-1.3; T in body 2's own M c^2 = 8 M1 c1^2 would give 8)"
ok jq_ "$tmp/g2t.json" "0.7 < d['bodies'][1]['energy_in'] / (2e-7 * 99) < 1.3"
# one large stiff disk is the wall (collide_modal.h (c)): R2 = r R1, Y2 = r^2 Y1 (c2/R2 = c1/R1), wall at
# the same a0 and v; e - e_wall ~ 0.057/r (docs/collide_modal.md §4.2, library: 1.84e-3, 4.47e-4)
"$BIN" impact --model modal --v 0.1 --integrator sym4 --dt 0.005 --json > "$tmp/bw1.json"
for r in 32 128; do
  "$BIN" collide --model modal --v 0.1 --radius2 $r --young2 $((r * r)) --nmax2 10 --kmax2 10 --json > "$tmp/big$r.json"
done
ewl=$(jget "$tmp/bw1.json" "d['e']"); e32=$(jget "$tmp/big32.json" "d['e']"); e128=$(jget "$tmp/big128.json" "d['e']")
desc="B-B one large stiff disk (r = 32, 128) -> B-wall at the same a0: e - e_wall = $e32 - $ewl, $e128 - $ewl > 0, ratio in [3, 5.5] (1/r), last <= 1e-3"
ok awk -v a="$e32" -v b="$e128" -v w="$ewl" 'BEGIN { d1 = a - w; d2 = b - w; exit !(d1 > 0 && d2 > 0 && d1 / d2 >= 3 && d1 / d2 <= 5.5 && d2 <= 1e-3) }'

"$BIN" collide --v 0.2 --radius $R --b 0.4 --integrator sym4 --dt 0.01 --json > "$tmp/off.json"
desc="b = 0.4: e, e_t, e_imp and both spins finite"
ok jq_ "$tmp/off.json" "all(isinstance(x, float) and math.isfinite(x) for x in [d['e'], d['e_t'], d['e_imp']] + d['omega_out']) and 0 < d['e'] <= 1"
desc="b = 0.4: the impulse is turned off the y axis towards +x (n_imp x > 0.05) and the bodies spin"
ok jq_ "$tmp/off.json" "d['n_imp'][0] > 0.05 and all(abs(w) > 1e-4 for w in d['omega_out'])"
desc="b = 0.4: momentum and angular momentum conserved to round-off"
ok jq_ "$tmp/off.json" "d['dP'] <= 1e-12 * 91 * 0.2 and d['dL'] <= 1e-11 * 91 * 0.2"

"$BIN" collide --v 0.2 --radius1 5 --radius2 6 --theta2 10 --omega1 0.05 --temperature2 1e-5 --integrator verlet --dt 0.01 --json > "$tmp/mixed.json"
desc="per-body options: radii 5, 6 (91, 127 points), theta2 10 deg, spin and temperature reach their body"
ok jq_ "$tmp/mixed.json" "d['n_points'] == [91, 127] and d['bodies'][1]['theta_deg'] == 10 and abs(d['bodies'][0]['omega_in'] - 0.05) < 1e-12 and d['bodies'][1]['energy_in'] > 0 and d['bodies'][0]['energy_in'] < 1e-12"

"$BIN" collide --v 0.2 --radius $R --integrator sym4 --dt 0.01 > "$tmp/text"
desc="text report: e line equal to the JSON e"
ok grep -q "^e  *$(printf '%.12f' "$ec")" "$tmp/text"

bad() {   # bad input: exit 2, one line on stderr naming the option, nothing on stdout
  local want=$1; shift
  set +e
  "$BIN" collide "$@" > "$tmp/bo" 2> "$tmp/be"
  local st=$?
  set -e
  desc="bad input '$*': exit 2 (got $st), one line naming $want, nothing on stdout"
  ok [ "$st" -eq 2 ] && [ ! -s "$tmp/bo" ] && [ "$(wc -l < "$tmp/be")" -eq 1 ] && grep -q -- "$want" "$tmp/be"
}
bad --b --v 0.2 --radius 5 --b 1
bad --b --v 0.2 --radius 5 --b -0.1
bad --v --v -0.1 --radius 5
bad --v --radius 5
bad --model --v 0.2 --model foo
bad "--model: collide supports lattice+lattice (A-A), modal+modal (B-B)" --v 0.2 --model1 lattice --model2 modal
bad --nmax2 --v 0.2 --radius 5 --nmax2 10
bad --radius2 --v 0.2 --radius2 1.5
bad --integrator --v 0.2 --radius 5 --integrator rk4
bad --omega1 --v 0.2 --radius 5 --omega1 abc
bad --temperature1 --v 0.2 --radius 5 --temperature1 -1
bad "unknown option '--a0'" --v 0.2 --radius 5 --a0 50
bad "--parity: body 1 has the cos parity only" --v 0.2 --model modal --b 0.2 --parity cos
bad "--parity: body 2 has the cos parity only" --v 0.2 --model modal --omega1 0.1 --parity2 cos
bad --pair-cut --v 0.2 --model modal --pair-cut 20
bad --radius --v 0.2 --model modal --radius 5
bad "--radius1: a B-B collision is in body 1's units" --v 0.2 --model modal --radius1 2
bad --radius2 --v 0.2 --model modal --radius2 0
bad --radius2 --v 0.2 --model modal --radius2 -1
bad --radius2 --v 0.2 --model modal --radius2 2e4
bad --density2 --v 0.2 --model modal --density2 0
bad --young2 --v 0.2 --model modal --young2 abc
bad "--density2 applies to B-B" --v 0.2 --radius 5 --density2 2
bad "--young2 applies to B-B" --v 0.2 --radius 5 --young2 2
bad "--pair-a0 500: the pair law reaches .* smaller disk of radius 0.1 R" --v 0.2 --model modal --radius2 0.1
bad "--dt 0.005: body 2's own step" --v 0.2 --model modal --young2 1e4
bad "--dt 0.005: body 2's own step" --v 0.2 --model modal --radius2 0.001 --pair-a0 1e6

set +e
"$BIN" collide --v 0.2 --radius 5 --dt 2 > "$tmp/no" 2> "$tmp/ne"; st=$?
set -e
desc="numerical failure (dt 2): exit 3 (got $st), nothing on stdout, reduce --dt named"
ok [ "$st" -eq 3 ] && [ ! -s "$tmp/no" ] && grep -q 'reduce --dt' "$tmp/ne"
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
