"""``tune`` and ``compare`` from Python equal the CLI's outputs."""

from __future__ import annotations

import json

import numpy as np
import pytest

import pygaitlab
from conftest import read_csv_columns


def test_tune_writes_the_clis_convergence_csv_and_preset(gaitlab, tmp_path):
    out = tmp_path / "tuned.toml"
    csv = tmp_path / "tuned.csv"
    gaitlab(
        "tune", "--preset", "case2-smc", "--steps", "1", "--params", "controller.k,controller.phi",
        "--budget", "24", "--seed", "3", "--out", str(out), "--csv", str(csv),
    )
    tuned = pygaitlab.tune(
        preset="case2-smc", steps=1, params=["controller.k", "controller.phi"], budget=24, seed=3
    )
    assert tuned.to_csv() == csv.read_text()
    assert tuned.preset_text == out.read_text()
    assert tuned.best is not None
    assert set(tuned.best["values"]) == {"controller.k", "controller.phi"}
    objective = tuned.column("objective")
    assert tuned.best["objective"] == np.nanmin(objective)
    # the tuned preset runs with the tuned gains
    best = pygaitlab.run(tuned.preset_text, steps=1)
    assert best.completed
    assert best.summary["config"]["controller"]["k"][0] == tuned.best["values"]["controller.k"]


def test_tune_refuses_a_bad_bound_and_an_unknown_key():
    with pytest.raises(pygaitlab.ConfigError, match="bounds"):
        pygaitlab.tune(params=["controller.k"], bounds=["controller.k=5"])
    with pytest.raises(pygaitlab.ConfigError, match="close valid keys"):
        pygaitlab.tune(params=["controller.kk"], budget=4)


def test_compare_runs_in_lock_step_as_the_cli(gaitlab, tmp_path):
    summary = tmp_path / "cmp.json"
    gaitlab(
        "compare", "--preset", "case2-ctc", "--preset", "case2-smc", "--steps", "1",
        "--summary", str(summary), "--csv-dir", str(tmp_path),
    )
    runs = pygaitlab.compare("case2-ctc", "case2-smc", steps=1)
    assert list(runs) == ["case2-ctc", "case2-smc"]
    report = json.loads(summary.read_text())
    assert report["labels"] == list(runs)
    for (label, run), cli_summary in zip(runs.items(), report["runs"]):
        assert run.summary == cli_summary
        columns = read_csv_columns(tmp_path / f"{label}.csv")
        assert list(run.columns) == list(columns)
        for name, values in columns.items():
            assert run.columns[name].tobytes() == values.tobytes(), (label, name)


def test_compare_needs_two_and_distinct_labels():
    with pytest.raises(pygaitlab.ConfigError, match="at least two"):
        pygaitlab.compare("case1")
    with pytest.raises(pygaitlab.ConfigError, match="share a label"):
        pygaitlab.compare("case1", "case1")
    runs = pygaitlab.compare("case1", "case1", labels=["a", "b"], steps=1)
    assert runs["a"].columns["q0"].tobytes() == runs["b"].columns["q0"].tobytes()
