"""The native half of pygaitlab (Rust, pyo3): see the package's functions."""

from typing import Any, Dict, List, Mapping, Optional, Tuple, Union

import numpy as np
import numpy.typing as npt

__all__ = [
    "presets",
    "preset",
    "keys",
    "resolve_config",
    "run",
    "sweep_csv",
    "sweep_cells",
    "merge_parts",
    "model",
    "tune",
    "compare",
    "ConfigError",
    "SimulationError",
]

class ConfigError(ValueError):
    """A configuration, key or argument gaitlab refuses."""

    key: Optional[str]
    line: Optional[int]

class SimulationError(RuntimeError):
    """A run that stopped early (it diverged)."""

_Config = Union[str, Mapping[str, Any], None]

def presets() -> List[str]: ...
def preset(name: str) -> str: ...
def keys() -> List[Tuple[str, str, str, Optional[str]]]: ...
def resolve_config(
    config: _Config = None,
    *,
    preset: Optional[str] = None,
    overrides: Optional[Mapping[str, float]] = None,
    steps: Optional[int] = None,
) -> str: ...
def run(
    config: _Config = None,
    *,
    preset: Optional[str] = None,
    overrides: Optional[Mapping[str, float]] = None,
    steps: Optional[int] = None,
    every: int = 1,
    effort: bool = False,
    feasibility: bool = False,
) -> Tuple[List[str], List[npt.NDArray[np.float64]], str, Optional[str]]: ...
def sweep_cells(
    config: _Config = None,
    *,
    preset: Optional[str] = None,
    overrides: Optional[Mapping[str, float]] = None,
    steps: Optional[int] = None,
    x: str,
    y: Optional[str] = None,
) -> int: ...
def sweep_csv(
    config: _Config = None,
    *,
    preset: Optional[str] = None,
    overrides: Optional[Mapping[str, float]] = None,
    steps: Optional[int] = None,
    x: str,
    y: Optional[str] = None,
    shard: Optional[Tuple[int, int]] = None,
) -> str: ...
def merge_parts(parts: List[Tuple[str, str]]) -> str: ...
def model(
    theta: List[float],
    theta_dot: Optional[List[float]] = None,
    *,
    tau_theta: Optional[List[float]] = None,
    config: _Config = None,
    preset: Optional[str] = None,
) -> Dict[str, npt.NDArray[np.float64]]: ...
def tune(
    config: _Config = None,
    *,
    preset: Optional[str] = None,
    overrides: Optional[Mapping[str, float]] = None,
    steps: Optional[int] = None,
    params: List[str],
    bounds: List[str] = ...,
    objective: str = ...,
    budget: int = ...,
    seed: int = 0,
    source: Optional[str] = None,
) -> Tuple[str, Optional[str], Optional[Tuple[int, float, List[float]]]]: ...
def compare(
    configs: List[Tuple[str, Any]],
    *,
    steps: Optional[int] = None,
    every: int = 1,
    effort: bool = False,
) -> List[Tuple[List[str], List[npt.NDArray[np.float64]], str, Optional[str]]]: ...
