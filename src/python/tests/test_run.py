"""A run from Python equals ``gaitlab run``: every column bit for bit, the summary."""

from __future__ import annotations

import json
import threading
import time

import numpy as np
import pytest

import pygaitlab
from conftest import read_csv_columns

FOOT = pygaitlab.preset("case1") + '\n[ground]\ncontact = "foot"\n'


def _cli_run(gaitlab, tmp_path, args, config_text=None):
    csv_path, summary_path = tmp_path / "run.csv", tmp_path / "run.json"
    if config_text is not None:
        cfg = tmp_path / "config.toml"
        cfg.write_text(config_text)
        args = ["--config", str(cfg), *args]
    gaitlab("run", *args, "--csv", str(csv_path), "--summary", str(summary_path))
    return read_csv_columns(csv_path), json.loads(summary_path.read_text())


def _assert_same_columns(run, columns):
    assert list(run.columns) == list(columns)
    for name, values in columns.items():
        got = run.columns[name]
        assert got.dtype == np.float64
        # bit for bit: the same doubles (NaN where the CLI writes NaN)
        assert got.tobytes() == values.tobytes(), name


@pytest.mark.parametrize("preset", pygaitlab.presets())
@pytest.mark.parametrize("extra", [[], ["--effort", "--feasibility"]])
def test_every_column_and_the_summary_equal_the_clis(gaitlab, tmp_path, preset, extra):
    columns, summary = _cli_run(gaitlab, tmp_path, ["--preset", preset, "--steps", "2", *extra])
    run = pygaitlab.run(
        preset=preset,
        steps=2,
        effort="--effort" in extra,
        feasibility="--feasibility" in extra,
    )
    _assert_same_columns(run, columns)
    assert run.summary == summary
    assert run.q.shape == (2001, 5)
    assert np.array_equal(run.q[:, 3], columns["q3"])
    assert np.array_equal(run.tau[:, 0], columns["tau0"])


def test_a_foot_run_that_falls_is_a_result_with_its_ground_section(gaitlab, tmp_path):
    columns, summary = _cli_run(gaitlab, tmp_path, ["--feasibility"], FOOT)
    run = pygaitlab.run(FOOT, feasibility=True)
    _assert_same_columns(run, columns)
    assert "foot_limited" in run.columns
    assert run.summary == summary
    assert run.summary["ground"]["fell"] is True
    assert run.summary["ground"]["cause"] in ("tip-toe", "tip-heel", "slip", "lift")


def test_overrides_and_a_dict_config_are_the_same_run_as_the_edited_file(gaitlab, tmp_path):
    text = pygaitlab.preset("case2-smc").replace(
        "phi = [1.0, 1.0, 1.0, 1.0, 1.0]", "phi = [0.2, 0.2, 0.2, 0.2, 0.2]"
    )
    assert text != pygaitlab.preset("case2-smc"), "the preset's phi line moved"
    columns, summary = _cli_run(gaitlab, tmp_path, ["--steps", "1"], text)
    by_override = pygaitlab.run(preset="case2-smc", overrides={"controller.phi": 0.2}, steps=1)
    _assert_same_columns(by_override, columns)
    assert by_override.summary == summary
    by_path = pygaitlab.run(tmp_path / "config.toml", steps=1)
    _assert_same_columns(by_path, columns)
    by_dict = pygaitlab.run({"controller": {"kind": "ctc"}}, steps=1)
    assert by_dict.summary["config"]["controller"]["kind"] == "ctc"


def test_one_lane_override_sets_one_joint(tmp_path):
    run = pygaitlab.run(preset="case2-smc", overrides={"controller.lambda[3]": 5.0}, steps=1)
    lam = run.summary["config"]["controller"]["lambda"]
    assert lam[3] == 5.0 and lam[0] != 5.0


def test_every_keeps_one_sample_in_n(gaitlab, tmp_path):
    columns, _ = _cli_run(gaitlab, tmp_path, ["--preset", "case1", "--steps", "2"])
    run = pygaitlab.run(preset="case1", steps=2, every=10)
    assert run.n_samples == 201
    for name, values in columns.items():
        assert run.columns[name].tobytes() == values[::10].tobytes(), name
    # the summary is the whole run's, whatever is kept
    assert run.summary["metrics"]["samples"] == 2001


def test_a_diverged_run_raises_simulation_error_with_the_partial_run():
    with pytest.raises(pygaitlab.SimulationError, match="diverged") as info:
        pygaitlab.run(preset="case2-ctc", overrides={"disturbance.amplitude_nm": 1e4}, steps=2)
    assert isinstance(info.value, RuntimeError)
    partial = info.value.run
    assert 1 < partial.n_samples < 2001
    assert partial.summary["completed"] is False


def test_config_errors_name_the_key_and_the_line():
    with pytest.raises(pygaitlab.ConfigError, match="close valid keys: controller.kp") as info:
        pygaitlab.run(overrides={"controller.kpp": 1.0})
    assert isinstance(info.value, ValueError)
    assert info.value.key == "controller.kpp"
    with pytest.raises(pygaitlab.ConfigError) as info:
        pygaitlab.run("[gait]\nstep_length_m = \"long\"\n")
    assert info.value.key == "gait.step_length_m" and info.value.line == 2
    assert "line 2: gait.step_length_m: invalid type" in str(info.value)
    with pytest.raises(pygaitlab.ConfigError) as info:
        pygaitlab.run(preset="case1", overrides={"model.shank.mass_kg": -1.0})
    assert info.value.key == "model.shank.mass_kg"
    assert str(info.value).startswith("invalid parameters: model.shank.mass_kg")
    with pytest.raises(pygaitlab.ConfigError, match="no preset named 'case9'"):
        pygaitlab.run(preset="case9")
    with pytest.raises(pygaitlab.ConfigError, match="steps") as info:
        pygaitlab.run(steps=0)
    assert info.value.key == "simulation.steps"
    with pytest.raises(pygaitlab.ConfigError, match="every"):
        pygaitlab.run(every=0)


def test_the_clis_words_for_a_bad_file(gaitlab, tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text('[gait]\nstep_length_m = "long"\n')
    cli = gaitlab("run", "--config", str(bad), check=False)
    assert cli.returncode == 1
    with pytest.raises(pygaitlab.ConfigError) as info:
        pygaitlab.run(bad)
    assert str(info.value) in cli.stderr


def test_presets_and_keys_are_the_clis(gaitlab):
    for name in pygaitlab.presets():
        assert pygaitlab.preset(name) == gaitlab("preset", name).stdout
    listed = gaitlab("preset", "--keys").stdout
    keys = pygaitlab.keys()
    assert len(keys) > 50
    for k in keys:
        assert f"\n{k['key']} = " in "\n" + listed, k["key"]
    assert keys[0] == {
        "key": "model.shank.mass_kg",
        "unit": "kg",
        "meaning": "shank mass m₁ = m₅ (Table II)",
        "default": "3.02",
    }


def test_the_model_is_the_clis(gaitlab):
    theta = [-0.1, 0.2, 0.05, -0.3, 0.4]
    theta_dot = [0.5, -1, 0.2, 1.5, -2]
    tau = [1, 2, 3, 4, 5]
    cli = json.loads(
        gaitlab(
            "model",
            "--theta=" + ",".join(map(str, theta)),
            "--theta-dot=" + ",".join(map(str, theta_dot)),
            "--tau-theta=" + ",".join(map(str, tau)),
        ).stdout
    )
    m = pygaitlab.model(theta, theta_dot, tau_theta=tau)
    for name in ("D", "C", "G", "Dq", "Cq", "Gq", "theta_ddot"):
        assert np.array_equal(m[name], np.array(cli[name])), name
    assert m["D"].shape == (5, 5)
    assert np.allclose(m["D"], m["D"].T)


def test_to_pandas_has_the_columns():
    pd = pytest.importorskip("pandas")
    run = pygaitlab.run(preset="case1", steps=1)
    frame = run.to_pandas()
    assert isinstance(frame, pd.DataFrame)
    assert list(frame.columns) == list(run.columns)
    assert frame["q2"].to_numpy().tobytes() == run.columns["q2"].tobytes()


def _one_run():
    pygaitlab.run(preset="case2-smc", steps=120, every=1000)


def test_the_gil_is_released_while_a_run_computes():
    _one_run()  # warm
    start = time.perf_counter()
    _one_run()
    one = time.perf_counter() - start
    threads = [threading.Thread(target=_one_run) for _ in range(2)]
    start = time.perf_counter()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    two = time.perf_counter() - start
    # two runs in two threads on two cores: clearly less than twice one run's time
    # (with the GIL held they would take twice as long, or more)
    assert two < 1.6 * one, f"one run {one:.3f} s, two at once {two:.3f} s"


def test_the_joint_groups_are_views_of_the_columns():
    run = pygaitlab.run(preset="case1", steps=1)
    assert np.shares_memory(run.q, run.columns["q0"])
    assert np.array_equal(run.q[:, 2], run.columns["q2"])
    assert np.array_equal(run.e, run.q - run.q_des)
