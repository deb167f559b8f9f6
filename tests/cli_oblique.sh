#!/usr/bin/env bash
# impact --vt --omega --wall (docs/oblique.md) through the CLI: the rigid wall's
# frictionless identities read back from the JSON (vt_out = vt_in, e_n = the normal
# impact's e, e_t = -1), mirror symmetry of the lattice wall (vt -> -vt flips vt_out
# and omega_out), its energy accounts (translation + rotation + vibration of disk and
# wall = energy_total_in within the energy error), the normal impact's JSON without
# the oblique keys, and bad input (exit 2, one line naming the option, nothing on stdout).
set -eu
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"   # BIN, $tmp, pass/fail, ok
key() { "${PYTHON:-python3}" -c 'import json,sys; d=json.load(open(sys.argv[1])); print(repr(d[sys.argv[2]]))' "$1" "$2"; }
A="--radius 6 --a0 25 --integrator sym4"
"$BIN" impact --v 0.1 $A --json > "$tmp/n.json"
"$BIN" impact --v 0.1 $A --vt 0.05 --json > "$tmp/r.json"
desc="normal impact JSON has no oblique keys"; ok bash -c "! grep -q '\"e_n\"' '$tmp/n.json'"
desc="rigid: vt_out = vt_in to 1e-12"
ok "${PYTHON:-python3}" -c 'import json,sys; d=json.load(open(sys.argv[1])); sys.exit(0 if abs(d["vt_out"]-d["vt_in"]) <= 1e-12*0.05 and d["vt_in"] == 0.05 else 1)' "$tmp/r.json"
desc="rigid: e_n equals the normal impact's e to 1e-10, e = e_n, e_t = -1, tan_psi = 0.5"
ok "${PYTHON:-python3}" -c 'import json,sys; a=json.load(open(sys.argv[1])); b=json.load(open(sys.argv[2])); sys.exit(0 if abs(b["e_n"]-a["e"]) <= 1e-10 and b["e"] == b["e_n"] and abs(b["e_t"]+1) < 1e-10 and abs(b["tan_psi"]-0.5) < 1e-12 else 1)' "$tmp/n.json" "$tmp/r.json"
L="--radius 6 --a0 25 --integrator verlet --dt 0.02 --wall lattice"
"$BIN" impact --v 0.1 $L --vt 0.05 --json > "$tmp/p.json"
"$BIN" impact --v 0.1 $L --vt -0.05 --json > "$tmp/m.json"
desc="lattice wall mirror: vt_out and omega_out flip, e_n kept (round-off)"
ok "${PYTHON:-python3}" -c 'import json,sys; a=json.load(open(sys.argv[1])); b=json.load(open(sys.argv[2])); sys.exit(0 if abs(a["vt_out"]+b["vt_out"]) < 1e-13 and abs(a["omega_out"]+b["omega_out"]) < 1e-12*abs(a["omega_out"]) and abs(a["e_n"]-b["e_n"]) < 1e-12 and a["omega_out"] != 0 else 1)' "$tmp/p.json" "$tmp/m.json"
desc="lattice wall: translation + rotation + disk and wall vibration = energy_total_in (within the energy error)"
ok "${PYTHON:-python3}" -c 'import json,sys; d=json.load(open(sys.argv[1])); s=d["translational_energy_out"]+d["rotational_energy_out"]+d["vibration_energy_disk"]+d["vibration_energy_wall"]; E=d["energy_total_in"]; sys.exit(0 if abs(s-E) <= (d["energy_error"]+1e-12)*E and d["vibration_energy_wall"] > 0.01*E and d["wall_points"] > 0 else 1)' "$tmp/p.json"
desc="lattice wall: e_n < 1 and e_t defined"
ok "${PYTHON:-python3}" -c 'import json,sys; d=json.load(open(sys.argv[1])); sys.exit(0 if 0 < d["e_n"] < 1 and d["e_t"] is not None and d["wall_type"] == "lattice" else 1)' "$tmp/p.json"
# model B (docs/modal_oblique.md): slip alone leaves e_n at the normal impact's e; --omega
# builds the body with parity all (the sin modes carry the deformation round) unless
# --parity is given; the mirror image flips vt_out and omega_out.
B="--model modal --modes 437"
"$BIN" impact --v 0.1 $B --json > "$tmp/bn.json"
"$BIN" impact --v 0.1 $B --vt 0.05 --json > "$tmp/bt.json"
"$BIN" impact --v 0.1 $B --vt 0.05 --omega 0.1 --json > "$tmp/bp.json"
"$BIN" impact --v 0.1 $B --vt -0.05 --omega -0.1 --json > "$tmp/bm.json"
desc="model B slip: vt_out = vt_in and e_n = the normal impact's e to 1e-12"
ok "${PYTHON:-python3}" -c 'import json,sys; a=json.load(open(sys.argv[1])); b=json.load(open(sys.argv[2])); sys.exit(0 if abs(b["e_n"]-a["e"]) <= 1e-12 and abs(b["vt_out"]-0.05) <= 1e-14 and abs(b["e_t"]+1) < 1e-12 else 1)' "$tmp/bn.json" "$tmp/bt.json"
desc="model B spin: parity all chosen (more modes), the wall torques the spin (|omega change| > 1e-3 relative), mirror flips vt_out and omega_out"
ok "${PYTHON:-python3}" -c 'import json,sys; a=json.load(open(sys.argv[1])); p=json.load(open(sys.argv[2])); m=json.load(open(sys.argv[3])); sys.exit(0 if p["n_modes"] > a["n_modes"] and abs(p["omega_out"]-0.1) > 1e-4 and abs(p["omega_out"]+m["omega_out"]) <= 1e-14 and abs(p["vt_out"]+m["vt_out"]) <= 1e-14 and abs(p["e_n"]-m["e_n"]) < 1e-12 else 1)' "$tmp/bn.json" "$tmp/bp.json" "$tmp/bm.json"
# a contact point that does not slide before (v_t = -R omega): e_t is undefined, never a number
# made of round-off (it printed -9.9e14 when v_t + R omega cancelled to 3e-17)
"$BIN" impact --v 0.1 $A --vt 0.05 --omega -0.05 --json > "$tmp/c0.json"
"$BIN" impact --v 0.1 $A --vt 0.05 --omega -0.05 > "$tmp/c0.txt"
desc="v_c,in = 0: e_t null in the JSON, 'undefined' in the text, e_n finite"
ok "${PYTHON:-python3}" -c 'import json,sys,math; d=json.load(open(sys.argv[1])); sys.exit(0 if d["e_t"] is None and math.isfinite(d["e_n"]) and "e_t            undefined" in open(sys.argv[2]).read() else 1)' "$tmp/c0.json" "$tmp/c0.txt"
# bad input
bad() {   # expected-word args...
  local want=$1; shift
  set +e; (cd "$tmp" && "$BIN" impact --v 0.1 "$@" > "$tmp/out" 2> "$tmp/err"); local st=$?; set -e
  desc="bad input ($*): exit 2, one line naming $want, no stdout"
  ok [ "$st" -eq 2 ] && [ ! -s "$tmp/out" ] && [ "$(wc -l < "$tmp/err")" -eq 1 ] && grep -q -- "$want" "$tmp/err"
}
bad "--wall" --radius 6 --wall soft
bad "--wall-thickness" --radius 6 --wall lattice --wall-thickness -1
bad "--wall-width" --radius 6 --wall lattice --wall-width 0
bad "--wall-kappa" --radius 6 --wall rigid --wall-kappa 4
bad "--wall-mass" --radius 6 --wall-mass 2
bad "--wall-width" --radius 6 --wall lattice --vt 0.3 --wall-width 2
bad "--wall lattice" --model modal --wall lattice
bad "--parity" --model modal --modes 437 --omega 0.1 --parity cos
bad "--trace" --radius 6 --wall lattice --trace t.csv
desc="no file left by a refused run"; ok [ ! -e "$tmp/t.csv" ]
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
