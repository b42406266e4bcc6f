#!/usr/bin/env python3
"""The controller on a computer, measured (issue 31; docs/src/hardware.md).

For the paper's Case 2 (4 steps, dt = 1 ms) and each law (SMC sign, SMC boundary
layer, CTC, adaptive), Sigma RMS e (degrees) and the torque's total variation
(N.m over the run) on each clock: continuous, 1 kHz, 500 Hz, 250 Hz, then 250 Hz with
a 4 ms delay, with 4096-count encoders and a 40 Hz filter on the differenced rates,
and with a 30 Hz actuator. Then the lowest rate 1000/m Hz at which each law still
walks its 4 steps (exact sensors, no delay).

    tools/hardware-measurements.py [BINARY]     # default: target/debug/gaitlab
"""
import json
import math
import os
import subprocess
import sys
import tempfile

BIN = sys.argv[1] if len(sys.argv) > 1 else "target/debug/gaitlab"
STEPS = 4
LAWS = [
    ("SMC sign", "case2-smc-sign", None),
    ("SMC boundary layer", "case2-smc", None),
    ("CTC", "case2-ctc", None),
    ("adaptive", "case2-smc", "adaptive"),
]
SENSORS = {"encoder_counts_per_rev": 4096, "velocity": "difference", "velocity_cutoff_hz": 40.0}
CLOCKS = [
    ("continuous", {}),
    ("1 kHz", {"controller": {"rate_hz": 1000.0}}),
    ("500 Hz", {"controller": {"rate_hz": 500.0}}),
    ("250 Hz", {"controller": {"rate_hz": 250.0}}),
    ("+ 4 ms delay", {"controller": {"rate_hz": 250.0, "delay_s": 0.004}}),
    ("+ 4096 counts, 40 Hz filter",
     {"controller": {"rate_hz": 250.0, "delay_s": 0.004}, "sensors": SENSORS}),
    ("+ 30 Hz actuator",
     {"controller": {"rate_hz": 250.0, "delay_s": 0.004}, "sensors": SENSORS,
      "actuators": {"bandwidth_hz": 30.0}}),
]


def config(preset, kind, extra):
    """The preset's TOML with the tables of `extra` (and the law `kind`) set."""
    src = subprocess.run([BIN, "preset", preset], capture_output=True, text=True,
                         check=True).stdout
    add = {t: dict(kv) for t, kv in extra.items()}
    if kind:
        add.setdefault("controller", {})["kind"] = kind
    out, table = [], None

    def flush(t):
        for k, v in add.pop(t, {}).items():
            out.append(f"{k} = {json.dumps(v)}")

    for line in src.splitlines():
        s = line.strip()
        if s.startswith("[") and s.endswith("]"):
            flush(table)
            table = s[1:-1]
        if table in add and "=" in s and not s.startswith("#"):
            key = s.split("=")[0].strip()
            if key in add[table]:
                out.append(f"{key} = {json.dumps(add[table].pop(key))}")
                continue
        out.append(line)
    flush(table)
    for t in list(add):
        out.append(f"[{t}]")
        flush(t)
    return "\n".join(out) + "\n"


def run(preset, kind, extra, workdir):
    """Sigma RMS e in degrees and the total variation of tau, or the failure."""
    path = os.path.join(workdir, "c.toml")
    summary = os.path.join(workdir, "s.json")
    with open(path, "w") as f:
        f.write(config(preset, kind, extra))
    r = subprocess.run([BIN, "run", "--config", path, "--steps", str(STEPS),
                        "--summary", summary], capture_output=True, text=True)
    if r.returncode != 0:
        return None, r.stderr.strip().splitlines()[-1]
    s = json.load(open(summary))
    rms = math.degrees(sum(s["metrics"]["rms_error_rad"]))
    tv = s["metrics"]["effort"]["chattering_total_nm_per_s"] * s["duration_s"]
    return (rms, tv), None


def main():
    with tempfile.TemporaryDirectory() as work:
        print("| law | clock | Σ RMS e [°] | TV of τ [N·m] |\n|---|---|---|---|")
        for law, preset, kind in LAWS:
            for name, extra in CLOCKS:
                got, failure = run(preset, kind, extra, work)
                if got is None:
                    print(f"| {law} | {name} | failed: {failure[:90]} | |")
                else:
                    print(f"| {law} | {name} | {got[0]:.3f} | {got[1]:,.0f} |")
        print("\nlowest rate that walks 4 steps (exact sensors, no delay):")
        for law, preset, kind in LAWS:
            walked = None
            for m in [1, 2, 4, 5, 8, 10, 16, 20, 25, 40, 50, 100]:
                rate = 1000.0 / m
                got, _ = run(preset, kind, {"controller": {"rate_hz": rate}}, work)
                if got is None:
                    print(f"  {law}: walks at {walked:g} Hz, fails at {rate:g} Hz")
                    break
                walked = rate
            else:
                print(f"  {law}: walks at every rate tried, down to {walked:g} Hz")


if __name__ == "__main__":
    main()
