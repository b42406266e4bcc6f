#!/usr/bin/env bash
# pygaitlab in a fresh virtual environment: `pip install ./src/python` (maturin builds
# the crate gaitlab-py in release, in the workspace's target folder), mypy's stubtest
# of the stubs, the pytest suite (against the CLI binary GAITLAB_BIN, by default
# target/debug/gaitlab), and the notebook docs/notebooks/tuning.py run as a script.
# Usage: tools/python-check.sh [VENV]   (default: a new one in a temporary folder)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
work="$(mktemp -d)"
venv="${1:-$work/venv}"
python3 -m venv "$venv"
"$venv/bin/pip" install -q --upgrade pip
"$venv/bin/pip" install -q pytest pandas "dask[distributed]" mypy matplotlib
CARGO_TARGET_DIR="$root/target" "$venv/bin/pip" install -q "$root/src/python"
# the wheel: one for every CPython from 3.9 (the stable ABI), from the same build
"$venv/bin/pip" install -q "maturin>=1.9,<2"
CARGO_TARGET_DIR="$root/target" "$venv/bin/maturin" build --release -q \
  -m "$root/src/python/Cargo.toml" --out "$work/wheels" 2>&1 | tail -n 2
wheel="$(ls "$work/wheels"/pygaitlab-*.whl)"
echo "wheel: $(basename "$wheel")"
case "$(basename "$wheel")" in
  *-cp39-abi3-*) ;;
  *) echo "the wheel is not abi3 from CPython 3.9: $wheel" >&2; exit 1 ;;
esac
# outside the source folder, so that `import pygaitlab` is the installed package
cd "$work"
echo "stubtest: $("$venv/bin/python" -m mypy.stubtest pygaitlab 2>&1 | tail -n1)"
"$venv/bin/python" -m mypy.stubtest pygaitlab >/dev/null
export GAITLAB_BIN="${GAITLAB_BIN:-$root/target/debug/gaitlab}"
timeout 600 "$venv/bin/pytest" -q -p no:cacheprovider "$root/src/python/tests"
mkdir -p "$work/notebook"
GAITLAB_NOTEBOOK_OUT="$work/notebook" timeout 300 "$venv/bin/python" "$root/docs/notebooks/tuning.py"
test -s "$work/notebook/tuning.png" || { echo "the notebook saved no figure" >&2; exit 1; }
echo "pygaitlab: OK"
