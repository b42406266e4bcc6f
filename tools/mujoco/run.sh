#!/usr/bin/env bash
# MuJoCo timing baseline for gaitlab's biped: see README.md beside this file.
# Usage: tools/mujoco/run.sh   (from anywhere; needs python3, gcc and PyPI)
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
venv="${MUJOCO_VENV:-/tmp/mujoco-venv}"
build="${MUJOCO_BUILD:-/tmp/mujoco-bench}"

if [[ ! -x "$venv/bin/python" ]]; then
  python3 -m venv "$venv"
fi
if ! "$venv/bin/python" -c 'import mujoco' 2>/dev/null; then
  "$venv/bin/pip" install --quiet mujoco
fi

pkg="$("$venv/bin/python" -c 'import mujoco, os; print(os.path.dirname(mujoco.__file__))')"
ver="$("$venv/bin/python" -c 'import mujoco; print(mujoco.__version__)')"

# The wheel ships the shared library (libmujoco.so.X.Y.Z) and the C headers
# (include/mujoco/*.h) inside the package folder.
lib="$(find "$pkg" -maxdepth 1 -name 'libmujoco.so*' | sort | head -n1)"
inc="$pkg/include"
if [[ -z "$lib" ]]; then
  echo "no libmujoco.so* in $pkg" >&2
  exit 1
fi
if [[ ! -f "$inc/mujoco/mujoco.h" ]]; then
  echo "no $inc/mujoco/mujoco.h in the mujoco $ver wheel" >&2
  exit 1
fi

mkdir -p "$build"
# Link against the versioned file by its full path; rpath lets it load without
# LD_LIBRARY_PATH.
gcc -O2 -std=c11 -D_POSIX_C_SOURCE=199309L -D_DEFAULT_SOURCE -I"$inc" \
  "$here/bench.c" -o "$build/bench" \
  "$lib" -Wl,-rpath,"$pkg" -lm

echo "mujoco python package $ver at $pkg"
echo "library: $(basename "$lib")"
"$build/bench" "$here/biped.xml"
