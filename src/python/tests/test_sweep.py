"""A map from Python equals ``gaitlab sweep``'s CSV, byte for byte: here, in parts, and
on a Dask cluster whose worker dies mid-sweep."""

from __future__ import annotations

import os
import threading
import time

import numpy as np
import pytest

import pygaitlab

X = "controller.k=0:40:6"
Y = "controller.phi=0.05:1:3"


def _cli_sweep(gaitlab, tmp_path, *args):
    out = tmp_path / "map.csv"
    gaitlab("sweep", *args, "--csv", str(out))
    return out.read_text()


def test_a_one_and_a_two_axis_map_are_the_clis_csv(gaitlab, tmp_path):
    one = _cli_sweep(gaitlab, tmp_path, "--preset", "case2-smc", "--steps", "1", "--x", X)
    m = pygaitlab.sweep(preset="case2-smc", steps=1, x=X)
    assert m.to_csv() == one
    two = _cli_sweep(gaitlab, tmp_path, "--preset", "case2-smc", "--steps", "1", "--x", X, "--y", Y)
    m2 = pygaitlab.sweep(preset="case2-smc", steps=1, x=X, y=Y)
    assert m2.to_csv() == two
    grid = m2.grid("rms_e")
    assert grid.shape == (3, 6)
    assert np.array_equal(m2.x, np.linspace(0, 40, 6))
    assert np.allclose(m2.y, [0.05, 0.525, 1.0])
    # the grid's cell (row j, column i) is the CSV's cell j * 6 + i
    assert grid[2, 4] == m2.column("rms_e")[2 * 6 + 4]
    assert set(m2.status) == {"ok"}
    assert "rms_e" in m2.metrics


def test_parts_merge_into_the_whole_map(gaitlab, tmp_path):
    whole = pygaitlab.sweep(preset="case2-smc", steps=1, x=X, y=Y).to_csv()
    parts = [pygaitlab._sweep_part(None, "case2-smc", None, 1, X, Y, k, 4) for k in (3, 1, 4, 2)]
    cli_part = tmp_path / "part.csv"
    gaitlab("sweep", "--preset", "case2-smc", "--steps", "1", "--x", X, "--y", Y, "--shard", "3/4", "--csv", str(cli_part))
    assert parts[0][1] == cli_part.read_text()
    assert pygaitlab._native.merge_parts(parts) == whole
    with pytest.raises(pygaitlab.ConfigError, match="sweep merge"):
        pygaitlab._native.merge_parts(parts[:3])


def test_a_bad_axis_is_a_config_error():
    with pytest.raises(pygaitlab.ConfigError, match="x: "):
        pygaitlab.sweep(x="controller.k=0:40")
    with pytest.raises(pygaitlab.ConfigError, match="close valid keys"):
        pygaitlab.sweep(x="controller.kk=0:40:3")


@pytest.fixture(scope="module")
def cluster():
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(
        n_workers=2, processes=True, threads_per_worker=1, dashboard_address=None
    ) as c, distributed.Client(c) as client:
        yield c, client


def test_a_dask_cluster_makes_the_clis_map(gaitlab, tmp_path, cluster):
    _, client = cluster
    cli = _cli_sweep(gaitlab, tmp_path, "--preset", "case2-smc", "--steps", "1", "--x", X, "--y", Y)
    m = pygaitlab.sweep(preset="case2-smc", steps=1, x=X, y=Y, client=client)
    assert m.to_csv() == cli


def test_a_worker_killed_mid_sweep_leaves_the_map_complete(gaitlab, tmp_path, cluster):
    _, client = cluster
    x, y = "controller.k=0:40:16", "controller.phi=0.05:1:8"
    args = ["--preset", "case2-smc", "--steps", "3", "--x", x, "--y", y]
    cli = _cli_sweep(gaitlab, tmp_path, *args)
    before = set(client.scheduler_info()["workers"])
    result = {}

    def sweep():
        result["map"] = pygaitlab.sweep(preset="case2-smc", steps=3, x=x, y=y, client=client, chunks=16)

    t = threading.Thread(target=sweep)
    t.start()
    # wait until a worker holds a part, then kill that worker's process
    victim = None
    deadline = time.time() + 30
    while victim is None and time.time() < deadline:
        processing = client.processing()
        victim = next((w for w, tasks in processing.items() if tasks), None)
        time.sleep(0.05)
    assert victim is not None, "no worker ever held a part"
    try:
        client.run(os._exit, 1, workers=[victim])
    except Exception:
        pass  # the worker dies before it answers
    t.join(timeout=120)
    assert not t.is_alive(), "the sweep did not finish after a worker died"
    assert result["map"].to_csv() == cli
    client.wait_for_workers(2, timeout=60)
    after = set(client.scheduler_info()["workers"])
    assert victim in before and victim not in after, "the worker was not replaced"
