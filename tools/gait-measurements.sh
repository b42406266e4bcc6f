#!/bin/bash
# The measured gait's figures (issue 19): the shipped normative gait and the paper's,
# under Case 2's CTC and SMC (boundary layer) with the disturbance of eq. (50), 10 steps:
# RMS error and peak torque per joint, the gait check, the feasibility summary.
# Usage: tools/gait-measurements.sh [GAITLAB_BINARY]   (prints Markdown)
set -euo pipefail
BIN=${1:-target/release/gaitlab}
DATA=assets/gaits/schwartz2008-free.csv
T=$(mktemp -d)
for law in ctc smc; do
  "$BIN" gait import "$DATA" --base "case2-$law" --out "$T/person-$law.toml" >/dev/null
  "$BIN" run --config "$T/person-$law.toml" --steps 10 --feasibility --summary "$T/person-$law.json" >/dev/null
  "$BIN" run --preset "case2-$law" --steps 10 --feasibility --summary "$T/paper-$law.json" >/dev/null
  "$BIN" gait export --preset "case2-$law" --csv "$T/paper.csv" >/dev/null
  "$BIN" gait check "$T/paper.csv" --json > "$T/paper-check.json" || true
done
python3 - "$T" <<'PY'
import json, sys, os
t = sys.argv[1]
joints = ["ankle", "stance knee", "stance hip", "swing hip", "swing knee"]
print("| gait | law | RMS e per joint [°] | Σ RMS e [°] | peak |τ| per joint [N·m] | feasible samples |")
print("|---|---|---|---|---|---|")
for gait in ["paper", "person"]:
    for law in ["ctc", "smc"]:
        s = json.load(open(os.path.join(t, f"{gait}-{law}.json")))
        m = s["metrics"]
        rms = [e * 57.29577951308232 for e in m["rms_error_rad"]]
        tau = m["max_abs_torque_nm"]
        f = s["feasibility"]
        print(f"| {gait} | {law.upper()} | {', '.join(f'{v:.3f}' for v in rms)} | {sum(rms):.3f} | "
              f"{', '.join(f'{v:.0f}' for v in tau)} | {100*(1-f['infeasible_fraction']):.0f} % "
              f"(lift {100*f['lift_fraction']:.0f}, slip {100*f['slip_fraction']:.0f}, tip {100*f['tip_fraction']:.0f} %) |")
print()
print("| gait | step length [m] | hip height [m] | swing ankle at mid-swing [cm] | lowest [cm] | at the switch [cm] | ideal peak torque per joint [N·m] |")
print("|---|---|---|---|---|---|---|")
for gait, path in [("paper", "paper-check.json"), ("person", None)]:
    c = json.load(open(os.path.join(t, path))) if path else json.load(open(os.path.join(t, "person-ctc.json")))["gait"]
    print(f"| {gait} | {c['step_length_m']:.3f} | {c['hip_height_range_m'][0]:.3f}-{c['hip_height_range_m'][1]:.3f} | "
          f"{100*c['mid_swing_clearance_m']:+.1f} | {100*c['lowest_swing_ankle']['height_m']:+.1f} | {100*c['switch_height_m']:+.1f} | "
          f"{', '.join(f'{v:.0f}' for v in c['peak_torque_nm'])} |")
PY
