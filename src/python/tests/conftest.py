"""Shared fixtures: the ``gaitlab`` command line that pygaitlab is compared with."""

from __future__ import annotations

import csv
import os
import subprocess
from pathlib import Path
from typing import Dict, List

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[3]


def _binary() -> Path:
    given = os.environ.get("GAITLAB_BIN")
    if given:
        return Path(given)
    for profile in ("debug", "release"):
        p = ROOT / "target" / profile / "gaitlab"
        if p.exists():
            return p
    raise RuntimeError(
        "no gaitlab binary to compare with: run `cargo build --bin gaitlab` or set GAITLAB_BIN"
    )


@pytest.fixture(scope="session")
def gaitlab():
    """Runs the CLI with its arguments; returns the completed process (checked)."""
    binary = _binary()

    def call(*args: str, check: bool = True) -> subprocess.CompletedProcess:
        return subprocess.run(
            [str(binary), *args], check=check, capture_output=True, text=True
        )

    return call


def read_csv_columns(path: Path) -> Dict[str, np.ndarray]:
    """A CSV's columns as float64 arrays (Python's float() reads Rust's shortest
    round-trip form back to the same double)."""
    with open(path, newline="") as f:
        rows: List[List[str]] = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    return {
        name: np.array([float(r[i]) for r in body], dtype=np.float64)
        for i, name in enumerate(header)
    }
