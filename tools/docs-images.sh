#!/usr/bin/env bash
# Redraws every image that README.md and the user guide (docs/) show, into
# docs/src/images/, through the headless paths of a gaitlab binary:
#
#   tools/docs-images.sh [BINARY]        # default: target/release/gaitlab
#
# Build the binary first (`cargo build --release`; the default features, since the app,
# `render` and the PNGs need the GUI stack). Every image needs a GPU adapter (Mesa's
# software one works: apt-get install mesa-vulkan-drivers libegl1); the app's screenshot
# also needs a display, and runs under xvfb-run (apt-get install xvfb xauth) when there
# is none, or always with GAITLAB_DOCS_XVFB=1. The same binary and inputs give the same
# images, so rerun it when the window, the renderer or the plots change, and commit
# what changed.
#
#   app.png       the window, 1280 x 800, after two simulated seconds of Case 1
#   walk.gif      Case 1 walking, three seconds (three steps) at 20 fps, 640 x 360
#   overlays.png  a frame of Case 1 with the ground reaction and the joint overlays
#   stick.png     a stick diagram of two steps of Case 1
#   gain-map.png  a 24 x 24 gain map of case2-smc, k x lambda, the summed RMS error
#   person-stick.png  a stick diagram of two steps of the shipped measured gait
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${1:-$root/target/release/gaitlab}"
if [[ ! -x "$bin" ]]; then
    echo "error: no gaitlab binary at $bin; build one with 'cargo build --release'" >&2
    echo "usage: $0 [BINARY]" >&2
    exit 1
fi
out="$root/docs/src/images"
mkdir -p "$out"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# The app's scripted screenshot: walks two simulated seconds, saves the window through
# the menu's code path and exits. A scripted run neither reads nor writes the
# remembered settings, so the picture is the same on every machine.
app=("$bin" app --preset case1 --script-seconds 2 --screenshot "$out/app.png")
if [[ -z "${DISPLAY:-}" && -z "${WAYLAND_DISPLAY:-}" ]] || [[ "${GAITLAB_DOCS_XVFB:-0}" == 1 ]]; then
    if ! command -v xvfb-run >/dev/null; then
        echo "error: no display and no xvfb-run for the app's screenshot (apt-get install xvfb xauth)" >&2
        exit 1
    fi
    XDG_RUNTIME_DIR="$tmp" xvfb-run -a -s "-screen 0 1280x800x24" "${app[@]}"
else
    "${app[@]}"
fi

# The walking GIF: kept small for the README (60 frames; GIF delays are whole
# hundredths of a second, so the fps divides 100).
"$bin" render --preset case1 --gif "$out/walk.gif" --from 0 --to 3 --fps 20 \
    --width 640 --height 360

# One frame with the teaching overlays (ground reaction, joint angles and torques).
"$bin" render --preset case1 --time 0.5 --ground --joints \
    --png "$out/overlays.png" --width 960 --height 540

# A stick diagram of two steps, a posture every 0.1 s.
"$bin" render --preset case1 --stick-diagram --every 0.1 --steps 2 \
    --png "$out/stick.png" --width 1200 --height 400

# The same of a person's gait (the shipped normative data), a posture every 0.05 s.
"$bin" gait import "$root/assets/gaits/schwartz2008-free.csv" --base case2-smc \
    --out "$tmp/person.toml" >/dev/null
"$bin" render --config "$tmp/person.toml" --stick-diagram --every 0.05 --steps 2 \
    --png "$out/person-stick.png" --width 1200 --height 400

# A gain map (its CSV is thrown away).
"$bin" sweep --preset case2-smc --x controller.k=0:40:24 --y controller.lambda=2:20:24 \
    --metric rms_e --csv "$tmp/map.csv" --png "$out/gain-map.png" --width 900 --height 675

echo "images in $out:"
ls -l "$out"
