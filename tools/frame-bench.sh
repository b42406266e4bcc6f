#!/usr/bin/env bash
# gaitlab's frame beside a trivial eframe frame (issue 23), in one run, alternating:
# both under one Xvfb screen with Mesa's lavapipe, 1280x800 (or SIZE), N frames each,
# twice.
#
#   tools/frame-bench.sh [PROFILE [N [GAITLAB ARGS...]]]   # PROFILE: debug (default) or release
#   SIZE=1600x1000 tools/frame-bench.sh release 300 --view presenter,one-plot-per-joint
#
# Build first: cargo build [--release] && cargo build [--release] --example trivial_frame.
# Prints each run's lines: the frame-to-frame median and p95, and gaitlab's own work per
# frame by part (its ui), and the trivial app's.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
profile="${1:-debug}"
n="${2:-300}"
shift $(( $# > 2 ? 2 : $# ))
bin="$root/target/$profile"
export HOME="$(mktemp -d)" XDG_RUNTIME_DIR="$(mktemp -d)"
rm -f /tmp/.X79-lock
size="${SIZE:-1280x800}"
Xvfb :79 -screen 0 "${size}x24" >/dev/null 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null; wait $xvfb 2>/dev/null' EXIT
sleep 1
export DISPLAY=:79
for round in 1 2; do
    echo "== round $round"
    "$bin/examples/trivial_frame" "$n" "$size" 2>/dev/null | grep -E "trivial"
    "$bin/gaitlab" app --bench-frames "$n" --window-size "$size" "$@" 2>/dev/null | grep -E "frames:|own work|eframe|idle, |while |the work:|the window:"
done
