"""pygaitlab: gaitlab's five-link exoskeleton in Python.

The simulation, gain maps and the model's matrices of gaitlab (Kumar & Hote's planar
five-link biped under computed-torque or sliding-mode control), computed by the same
Rust code as the ``gaitlab`` command line: a run's columns are the values that
``gaitlab run --csv`` writes, bit for bit; a map's CSV is the text ``gaitlab sweep``
writes, byte for byte, whether it ran here or on a Dask cluster.

>>> import pygaitlab
>>> run = pygaitlab.run(preset="case2-smc", steps=2)
>>> run.q.shape
(2001, 5)
"""

from __future__ import annotations

import json
import os
from typing import Any, Dict, Iterable, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _native
from ._native import ConfigError, SimulationError

__all__ = [
    "ConfigError",
    "Map",
    "Run",
    "SimulationError",
    "Tuned",
    "compare",
    "keys",
    "model",
    "preset",
    "presets",
    "resolve_config",
    "run",
    "sweep",
    "tune",
]

Config = Union[str, "os.PathLike[str]", Mapping[str, Any], None]
Overrides = Optional[Mapping[str, float]]


def presets() -> List[str]:
    """The names of the built-in presets (``case1``, ``case2-ctc``, ...)."""
    return list(_native.presets())


def preset(name: str) -> str:
    """A built-in preset's TOML text, as ``gaitlab preset NAME`` prints it.

    Raises ConfigError for a name that is not a preset.
    """
    return _native.preset(name)


def keys() -> List[Dict[str, Optional[str]]]:
    """Every preset key with its unit, meaning and default, as ``gaitlab preset --keys``.

    Each item is a dict ``{"key", "unit", "meaning", "default"}``; ``default`` is the
    TOML text of the paper's value (None where the key has none).
    """
    return [
        {"key": k, "unit": u, "meaning": m, "default": d} for (k, u, m, d) in _native.keys()
    ]


def _config_arg(config: Config) -> Union[str, Mapping[str, Any], None]:
    """TOML text or a dict as the native side takes it: a path is read."""
    if config is None or isinstance(config, Mapping):
        return config
    if isinstance(config, os.PathLike):
        with open(os.fspath(config), encoding="utf-8") as f:
            return f.read()
    if isinstance(config, str):
        # TOML text has a line break or an `=`; a file name has neither
        if "\n" not in config and "=" not in config and "[" not in config:
            if not os.path.exists(config):
                raise ConfigError(f"config: no file {config!r} (give TOML text, a path or a dict)")
            with open(config, encoding="utf-8") as f:
                return f.read()
        return config
    raise ConfigError("config: give TOML text, a path or a dict of tables")


def resolve_config(
    config: Config = None,
    *,
    preset: Optional[str] = None,
    overrides: Overrides = None,
    steps: Optional[int] = None,
) -> str:
    """The TOML of the configuration that ``run`` would run with these arguments."""
    return _native.resolve_config(
        _config_arg(config), preset=preset, overrides=_overrides(overrides), steps=steps
    )


def _overrides(overrides: Overrides) -> Optional[Dict[str, float]]:
    return None if overrides is None else dict(overrides)


class Run:
    """One run: its columns, named as ``gaitlab run --csv`` names them, and its summary.

    ``columns`` maps each CSV column (``t``, ``step``, ``q0`` .. ``q4``, ``qdes0``, ...,
    ``tau0``, ..., ``hip_x``, ...) to a float64 array with the CSV's values, bit for bit.
    ``summary`` is the dict that ``--summary`` writes as JSON. ``t``, ``q``, ``q_des``,
    ``q_dot``, ``e``, ``tau`` are views (n, or n x 5).
    """

    def __init__(self, names: Sequence[str], arrays: Sequence[np.ndarray], summary: Dict[str, Any], error: Optional[str]):
        # one n x columns array; each column and each joint group a view of it
        self._matrix = np.column_stack(arrays) if arrays else np.empty((0, len(names)))
        self.columns: Dict[str, np.ndarray] = {
            name: self._matrix[:, i] for i, name in enumerate(names)
        }
        self.summary: Dict[str, Any] = summary
        self.error: Optional[str] = error
        self._index = {name: i for i, name in enumerate(names)}
        self.n_samples: int = self._matrix.shape[0]

    def _joints(self, prefix: str) -> np.ndarray:
        first = self._index[f"{prefix}0"]
        return self._matrix[:, first : first + 5]

    @property
    def t(self) -> np.ndarray:
        """Time of each sample, s."""
        return self.columns["t"]

    @property
    def q(self) -> np.ndarray:
        """Joint angles q0..q4 (rad), n x 5."""
        return self._joints("q")

    @property
    def q_des(self) -> np.ndarray:
        """Desired joint angles (rad), n x 5."""
        return self._joints("qdes")

    @property
    def q_dot(self) -> np.ndarray:
        """Joint rates (rad/s), n x 5."""
        return self._joints("qdot")

    @property
    def e(self) -> np.ndarray:
        """Tracking errors q - q_des (rad), n x 5."""
        return self._joints("e")

    @property
    def tau(self) -> np.ndarray:
        """Joint torques (N m), n x 5."""
        return self._joints("tau")

    @property
    def completed(self) -> bool:
        """True when the run walked every step."""
        return bool(self.summary.get("completed", False))

    def to_pandas(self) -> Any:
        """The columns as a pandas DataFrame (needs pandas)."""
        import pandas as pd

        return pd.DataFrame(self.columns)

    def __repr__(self) -> str:
        return f"Run({self.n_samples} samples, {len(self.columns)} columns, {self.summary.get('outcome')!r})"


def run(
    config: Config = None,
    *,
    preset: Optional[str] = None,
    overrides: Overrides = None,
    steps: Optional[int] = None,
    every: int = 1,
    effort: bool = False,
    feasibility: bool = False,
) -> Run:
    """Walks a configuration, as ``gaitlab run`` does, and returns its ``Run``.

    config: TOML text, a path to a TOML file, or a dict of tables; or ``preset``, the
    name of a built-in preset (neither: Case 1). overrides: dotted keys set after it,
    as ``sweep`` takes them (``{"controller.kp": 80.0, "controller.lambda[3]": 5.0}``).
    steps: steps to walk (1 to 1000000). every: keep one sample in ``every`` (the run
    streams; memory grows with the samples kept only). effort, feasibility: the CSV's
    optional columns (``--effort``, ``--feasibility``).

    Raises ConfigError for a configuration gaitlab refuses (``.key`` names the key),
    SimulationError when the run diverged (``.run`` holds it up to the stop). The GIL
    is released while it runs; Ctrl+C raises KeyboardInterrupt.
    """
    names, arrays, summary, error = _native.run(
        _config_arg(config),
        preset=preset,
        overrides=_overrides(overrides),
        steps=steps,
        every=every,
        effort=effort,
        feasibility=feasibility,
    )
    result = Run(names, arrays, json.loads(summary), error)
    if error is not None:
        exc = SimulationError(error)
        exc.run = result  # type: ignore[attr-defined]
        raise exc
    return result


class Map:
    """A gain map: one row per cell, as ``gaitlab sweep --csv`` writes it."""

    def __init__(self, csv_text: str, x: str, y: Optional[str]):
        self.csv_text = csv_text
        self.x_spec = x
        self.y_spec = y
        lines = [line for line in csv_text.splitlines() if not line.startswith("#")]
        self.header: List[str] = lines[0].split(",")
        self.rows: List[List[str]] = [line.split(",") for line in lines[1:]]

    def to_csv(self) -> str:
        """The CSV text, byte for byte what ``gaitlab sweep --csv`` writes."""
        return self.csv_text

    @property
    def metrics(self) -> List[str]:
        """The metric columns (``rms_e``, ``max_abs_e``, ...)."""
        axes = 2 if self.y_spec else 1
        return self.header[1 + axes : -1]

    def column(self, name: str) -> np.ndarray:
        """One column over the cells, in cell order (empty fields are NaN)."""
        i = self.header.index(name)
        return np.array([float(r[i]) if r[i] else np.nan for r in self.rows])

    @property
    def status(self) -> List[str]:
        """Each cell's status (``ok``, ``diverged``, ...)."""
        return [r[-1] for r in self.rows]

    def _axis(self, spec: Optional[str]) -> Tuple[str, int]:
        assert spec is not None
        key, rng = spec.split("=", 1)
        return key, int(rng.split(":")[2])

    @property
    def x(self) -> np.ndarray:
        """The x axis's values."""
        key, n = self._axis(self.x_spec)
        return self.column(key)[:n]

    @property
    def y(self) -> Optional[np.ndarray]:
        """The y axis's values (None for a 1-D map)."""
        if self.y_spec is None:
            return None
        key, ny = self._axis(self.y_spec)
        _, nx = self._axis(self.x_spec)
        return self.column(key)[::nx][:ny]

    def grid(self, metric: str) -> np.ndarray:
        """A metric as a 2-D array, rows over y and columns over x (1 x n for 1-D)."""
        _, nx = self._axis(self.x_spec)
        values = self.column(metric)
        return values.reshape(-1, nx)

    def __repr__(self) -> str:
        return f"Map({len(self.rows)} cells, x={self.x_spec!r}, y={self.y_spec!r})"


def _sweep_part(config: Any, preset: Optional[str], overrides: Optional[Dict[str, float]], steps: Optional[int], x: str, y: Optional[str], k: int, n: int) -> Tuple[str, str]:
    """One part of a map (a Dask task): its name and CSV text."""
    text = _native.sweep_csv(config, preset=preset, overrides=overrides, steps=steps, x=x, y=y, shard=(k, n))
    return (f"part {k}/{n}", text)


def sweep(
    config: Config = None,
    *,
    preset: Optional[str] = None,
    overrides: Overrides = None,
    x: str = "controller.k=0:40:32",
    y: Optional[str] = None,
    steps: Optional[int] = None,
    client: Any = None,
    chunks: Optional[int] = None,
    retries: int = 2,
) -> Map:
    """A gain map, as ``gaitlab sweep`` computes it: one run per cell.

    The configuration as ``run`` takes it; x and y the axes as the CLI's ``--x`` and
    ``--y`` (``KEY=FROM:TO:N``). Without ``client``, every cell on every core here.
    With a ``dask.distributed.Client``, the cells go to the cluster's workers in
    ``chunks`` parts (the shards of ``--shard K/N``; default four per worker), each
    retried up to ``retries`` times when its worker fails, and are merged: the map is
    the local one, byte for byte.
    """
    cfg = _config_arg(config)
    ov = _overrides(overrides)
    if client is None:
        return Map(_native.sweep_csv(cfg, preset=preset, overrides=ov, steps=steps, x=x, y=y), x, y)
    cells = _native.sweep_cells(cfg, preset=preset, overrides=ov, steps=steps, x=x, y=y)
    if chunks is None:
        workers = max(1, len(client.scheduler_info().get("workers", {})))
        chunks = 4 * workers
    n = max(1, min(int(chunks), cells))
    futures = client.map(
        _sweep_part,
        [cfg] * n,
        [preset] * n,
        [ov] * n,
        [steps] * n,
        [x] * n,
        [y] * n,
        list(range(1, n + 1)),
        [n] * n,
        pure=False,
        retries=retries,
    )
    parts = client.gather(futures)
    return Map(_native.merge_parts(list(parts)), x, y)


def model(
    theta: Iterable[float],
    theta_dot: Optional[Iterable[float]] = None,
    *,
    tau_theta: Optional[Iterable[float]] = None,
    config: Config = None,
    preset: Optional[str] = None,
) -> Dict[str, np.ndarray]:
    """The dynamics at one state, the numbers ``gaitlab model`` prints.

    theta: the five absolute link angles (rad); theta_dot their rates (rad/s, zero if
    omitted). Returns ``D``, ``C``, ``G`` (absolute angles, eq. 3), ``Dq``, ``Cq``,
    ``Gq`` (relative joint angles) and, with ``tau_theta``, ``theta_ddot``.
    """
    return dict(
        _native.model(
            [float(v) for v in theta],
            None if theta_dot is None else [float(v) for v in theta_dot],
            tau_theta=None if tau_theta is None else [float(v) for v in tau_theta],
            config=_config_arg(config),
            preset=preset,
        )
    )


class Tuned:
    """A search's result, as ``gaitlab tune`` writes it: the convergence CSV and the
    tuned preset."""

    def __init__(self, params: Sequence[str], csv_text: str, preset_text: Optional[str], best: Optional[Tuple[int, float, List[float]]]):
        self.params: List[str] = list(params)
        self.csv_text = csv_text
        self.preset_text: Optional[str] = preset_text
        self.best: Optional[Dict[str, Any]] = None
        if best is not None:
            index, objective, values = best
            self.best = {"index": index, "objective": objective, "values": dict(zip(self.params, values))}

    def to_csv(self) -> str:
        """The convergence CSV, the text ``gaitlab tune --csv`` writes."""
        return self.csv_text

    def column(self, name: str) -> np.ndarray:
        """One column of the convergence CSV over the evaluations (empty: NaN)."""
        lines = self.csv_text.splitlines()
        i = lines[0].split(",").index(name)
        fields = [line.split(",")[i] for line in lines[1:]]
        return np.array([float(f) if f else np.nan for f in fields])

    def __repr__(self) -> str:
        return f"Tuned(params={self.params!r}, best={self.best!r})"


def tune(
    config: Config = None,
    *,
    preset: Optional[str] = None,
    overrides: Overrides = None,
    params: Sequence[str],
    bounds: Sequence[str] = (),
    objective: str = "rms_e=1",
    budget: int = 200,
    seed: int = 0,
    steps: Optional[int] = None,
) -> Tuned:
    """Tunes ``params`` (dotted keys) as ``gaitlab tune`` does: a particle swarm over
    ``bounds`` (``KEY=LO:HI``) for the lowest ``objective`` (``METRIC=WEIGHT,...``) in
    ``budget`` evaluations from ``seed``. Returns the convergence CSV and the tuned
    preset's TOML (``preset_text``; None when no evaluation was feasible), the CLI's
    texts for the same arguments.
    """
    csv_text, preset_text, best = _native.tune(
        _config_arg(config),
        preset=preset,
        overrides=_overrides(overrides),
        steps=steps,
        params=list(params),
        bounds=list(bounds),
        objective=objective,
        budget=budget,
        seed=seed,
    )
    return Tuned(params, csv_text, preset_text, best)


def _compare_item(item: Config, i: int) -> Tuple[str, Tuple[str, Any]]:
    if isinstance(item, str) and item in _native.presets():
        return item, ("preset", item)
    if isinstance(item, os.PathLike) or (isinstance(item, str) and os.path.exists(item)):
        return os.path.splitext(os.path.basename(os.fspath(item)))[0], ("config", _config_arg(item))
    return f"run {i + 1}", ("config", _config_arg(item))


def compare(
    *configs: Config,
    labels: Optional[Sequence[str]] = None,
    steps: Optional[int] = None,
    every: int = 1,
    effort: bool = False,
) -> Dict[str, Run]:
    """Runs two or more configurations in lock step on one clock, as ``gaitlab
    compare`` does, and returns each ``Run`` by its label.

    Each configuration is a preset's name, a path, TOML text or a dict; its label is
    the preset's name, the file's stem, or ``run N`` (or ``labels``). A run that
    diverges stops there (its ``error`` says why) while the others go on.
    """
    items = [_compare_item(c, i) for i, c in enumerate(configs)]
    names = list(labels) if labels is not None else [label for label, _ in items]
    if len(names) != len(items):
        raise ConfigError(f"labels: {len(names)} labels for {len(items)} configurations")
    if len(set(names)) != len(names):
        raise ConfigError(f"labels: two runs share a label ({names}); give labels=")
    out = _native.compare([spec for _, spec in items], steps=steps, every=every, effort=effort)
    return {
        label: Run(n, arrays, json.loads(summary), error)
        for label, (n, arrays, summary, error) in zip(names, out)
    }
