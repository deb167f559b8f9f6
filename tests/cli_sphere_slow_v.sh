#!/bin/bash
# A slow sphere impact must end by separation, not by the time cap (adversarial pass, issue 15):
# at v = 1e-4 c the modal sphere turns inside the exponential wall's tail and the contact lasts
# ~ 2 ln(100)/(a0 v) = 184 R/c plus the turn (240 R/c measured), longer than the contact span
# di_impact_tmax allowed (224 R/c): exit 3 "no separation by t = 1146". The run is elastic in
# that limit (quasi-static, no mode is excited at 1e-4 c): e = 1 to 1e-6, energy conserved.
set -u
B=${DI_BIN:?}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
"$B" impact --v 1e-4 --body sphere --model modal --lmax 6 --wmax 10 --json >"$T/j" 2>"$T/err"; rc=$?
"${PYTHON:-python3}" - "$T/j" "$rc" "$T/err" <<'PY'
import json, sys
rc = int(sys.argv[2])
if rc != 0:
    print(f"FAIL: impact --v 1e-4 --body sphere --model modal: exit {rc}: {open(sys.argv[3]).read().strip()}"); sys.exit(1)
j = json.load(open(sys.argv[1]))
ok = abs(j["e"] - 1.0) < 1e-6 and j["energy_error"] < 1e-6 and j["contact_time"] > 0.5 * 2 * 4.6 / (500 * 1e-4)
print(("PASS" if ok else "FAIL") + f": v = 1e-4 modal sphere: e {j['e']}, energy error {j['energy_error']:.2g}, contact time {j['contact_time']:.4g} R/c")
sys.exit(0 if ok else 1)
PY
