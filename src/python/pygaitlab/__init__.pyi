"""pygaitlab: gaitlab's five-link exoskeleton in Python (type stubs)."""

import os
from typing import Any, Dict, Iterable, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

from . import _native as _native
from ._native import ConfigError as ConfigError
from ._native import SimulationError as SimulationError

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

Config = Union[str, os.PathLike[str], Mapping[str, Any], None]
Overrides = Optional[Mapping[str, float]]
_Array = npt.NDArray[np.float64]

def presets() -> List[str]: ...
def preset(name: str) -> str: ...
def keys() -> List[Dict[str, Optional[str]]]: ...
def resolve_config(
    config: Config = None,
    *,
    preset: Optional[str] = None,
    overrides: Overrides = None,
    steps: Optional[int] = None,
) -> str: ...

class Run:
    columns: Dict[str, _Array]
    summary: Dict[str, Any]
    error: Optional[str]
    n_samples: int
    def __init__(
        self,
        names: Sequence[str],
        arrays: Sequence[_Array],
        summary: Dict[str, Any],
        error: Optional[str],
    ) -> None: ...
    @property
    def t(self) -> _Array: ...
    @property
    def q(self) -> _Array: ...
    @property
    def q_des(self) -> _Array: ...
    @property
    def q_dot(self) -> _Array: ...
    @property
    def e(self) -> _Array: ...
    @property
    def tau(self) -> _Array: ...
    @property
    def completed(self) -> bool: ...
    def to_pandas(self) -> Any: ...

def run(
    config: Config = None,
    *,
    preset: Optional[str] = None,
    overrides: Overrides = None,
    steps: Optional[int] = None,
    every: int = 1,
    effort: bool = False,
    feasibility: bool = False,
) -> Run: ...

class Map:
    csv_text: str
    x_spec: str
    y_spec: Optional[str]
    header: List[str]
    rows: List[List[str]]
    def __init__(self, csv_text: str, x: str, y: Optional[str]) -> None: ...
    def to_csv(self) -> str: ...
    @property
    def metrics(self) -> List[str]: ...
    def column(self, name: str) -> _Array: ...
    @property
    def status(self) -> List[str]: ...
    @property
    def x(self) -> _Array: ...
    @property
    def y(self) -> Optional[_Array]: ...
    def grid(self, metric: str) -> _Array: ...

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
) -> Map: ...
def model(
    theta: Iterable[float],
    theta_dot: Optional[Iterable[float]] = None,
    *,
    tau_theta: Optional[Iterable[float]] = None,
    config: Config = None,
    preset: Optional[str] = None,
) -> Dict[str, _Array]: ...
def _sweep_part(
    config: Any,
    preset: Optional[str],
    overrides: Optional[Dict[str, float]],
    steps: Optional[int],
    x: str,
    y: Optional[str],
    k: int,
    n: int,
) -> Tuple[str, str]: ...

class Tuned:
    params: List[str]
    csv_text: str
    preset_text: Optional[str]
    best: Optional[Dict[str, Any]]
    def __init__(
        self,
        params: Sequence[str],
        csv_text: str,
        preset_text: Optional[str],
        best: Optional[Tuple[int, float, List[float]]],
    ) -> None: ...
    def to_csv(self) -> str: ...
    def column(self, name: str) -> _Array: ...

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
) -> Tuned: ...
def _compare_item(item: Config, i: int) -> Tuple[str, Tuple[str, Any]]: ...
def compare(
    *configs: Config,
    labels: Optional[Sequence[str]] = None,
    steps: Optional[int] = None,
    every: int = 1,
    effort: bool = False,
) -> Dict[str, Run]: ...
