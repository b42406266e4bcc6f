#!/usr/bin/env bash
# gaitlab against MuJoCo, side by side in one run on this machine: MuJoCo's RK4
# mj_step on the same five-link model (tools/mujoco), then gaitlab's criterion
# benchmarks, then MuJoCo again (the machine is shared and noisy: two MuJoCo runs
# bracket gaitlab's). Prints medians, the recorded/unrecorded ratio, the real-time
# factor of the whole `gaitlab run` path and the ratio to MuJoCo.
# Usage: tools/bench-vs-mujoco.sh   (from the repository root; needs PyPI for mujoco)
set -euo pipefail
cd "$(dirname "$0")/.."
cargo bench --no-default-features --bench dynamics --no-run -q
# the CLI without the GUI crates, in its own target folder (the default one holds the app)
nogui="${GAITLAB_NOGUI_TARGET:-target/nogui}"
cargo build -q --release --no-default-features --bin gaitlab --target-dir "$nogui"
# the whole CLI path, process start and every sample recorded included: best of 7
cli_path() {
  python3 - "$nogui/release/gaitlab" <<'PY'
import subprocess, sys, time
best = min(
    (lambda t: (subprocess.run([sys.argv[1], "run", "--preset", "case1", "--steps", "100"],
                               stdout=subprocess.DEVNULL, check=True),
                time.perf_counter() - t)[1])(time.perf_counter())
    for _ in range(7))
print(f"cli_case1_100_steps_s={best:.4f}")
PY
}
mj1="$(tools/mujoco/run.sh | grep -E '^mj_(step_rk4|forward)_us')"
cli1="$(cli_path)"
cargo bench --no-default-features --bench dynamics -- --warm-up-time 1 --measurement-time 4 \
  'rk4 step with controller|ten simulated seconds' >/dev/null
cli2="$(cli_path)"
mj2="$(tools/mujoco/run.sh | grep -E '^mj_(step_rk4|forward)_us')"
python3 - "$mj1" "$mj2" "$cli1 $cli2" <<'PY'
import json, re, sys, pathlib
crit = pathlib.Path("target/criterion")
def median_ns(group, bench):
    for d in crit.iterdir():
        if d.name == re.sub(r"[^\w\-]", "_", group) or d.name == group:
            for b in d.iterdir():
                if b.name == re.sub(r"[^\w\-]", "_", bench) or b.name == bench:
                    est = json.loads((b / "new" / "estimates.json").read_text())
                    return est["median"]["point_estimate"]
    raise SystemExit(f"no criterion result for {group}/{bench}")
def mj(text, name):
    return [float(m) for m in re.findall(name + r" median=([0-9.]+)", text)]
mj_step = mj(sys.argv[1], "mj_step_rk4_us") + mj(sys.argv[2], "mj_step_rk4_us")
mj_fwd = mj(sys.argv[1], "mj_forward_us") + mj(sys.argv[2], "mj_forward_us")
mj_med = sorted(mj_step)[len(mj_step) // 2] if len(mj_step) % 2 else sum(sorted(mj_step)[len(mj_step)//2-1:len(mj_step)//2+1]) / 2
print(f"MuJoCo mj_step (RK4, 1 ms): medians {', '.join(f'{v:.3f}' for v in mj_step)} us; "
      f"mj_forward: {', '.join(f'{v:.3f}' for v in mj_fwd)} us")
print(f"{'preset':<10} {'unrecorded us':>14} {'sampled us':>11} {'recorded us':>12} {'ratio':>6} {'run path us/step':>17} {'real time x':>12} {'MuJoCo / unrec.':>16}")
for preset in ["case1", "case2-smc"]:
    g = f"rk4 step with controller ({preset})"
    un = median_ns(g, "unrecorded") / 1e3
    smp = median_ns(g, "sampled") / 1e3
    rec = median_ns(g, "recorded") / 1e3
    run = median_ns(f"ten simulated seconds ({preset})", "gaitlab run path (stream + summary)") / 1e3
    print(f"{preset:<10} {un:>14.3f} {smp:>11.3f} {rec:>12.3f} {rec/un:>6.2f} {run/10000:>17.3f} {1e7/run:>12.0f} {mj_med/un:>16.1f}")
cli = [float(v) for v in re.findall(r"cli_case1_100_steps_s=([0-9.]+)", sys.argv[3])]
per_step = [v / 100_000 * 1e6 for v in cli]
print(f"gaitlab run --preset case1 --steps 100 (100,000 RK4 steps, process start included), best of 7: "
      f"{', '.join(f'{v * 1e3:.1f} ms' for v in cli)} = {', '.join(f'{v:.3f}' for v in per_step)} us a step; "
      f"MuJoCo's median / gaitlab's best: {mj_med / min(per_step):.1f}x")
print("ratio = recorded (advance + sample + metrics) / unrecorded (advance); run path = "
      "gaitlab run's stream + summary over 10 simulated s, set-up included")
PY
