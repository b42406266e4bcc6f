#!/usr/bin/env bash
# The app as a class sees it: a real window under Xvfb at 1024x640, 1280x800 and
# 1600x1000, in the default view and in presenter mode (View > Presenter mode, clicked
# with xdotool), each screenshot taken with the app's own Ctrl+S after some seconds of
# the paper's default case. Open them and look: every plot's axes labelled (three ticks
# at least), the ground's metre labels there, no text over text.
#
#   tools/class-screenshots.sh [BINARY] [OUT]   # default: target/release/gaitlab, class-shots/
#
# Needs Xvfb and xdotool (apt-get install xvfb xdotool) and a GPU adapter (Mesa's
# lavapipe: apt-get install mesa-vulkan-drivers). WAIT=seconds before the shot (8).
set -euo pipefail
BIN=$(realpath "${1:-target/release/gaitlab}")
OUT=$(realpath -m "${2:-class-shots}")
mkdir -p "$OUT"
DISPLAY_NUM=${DISPLAY_NUM:-:77}
shot() { # W H MODE
    local w=$1 h=$2 mode=$3 dir
    dir=$(mktemp -d)
    (
        cd "$dir"
        export HOME=$dir XDG_RUNTIME_DIR=$dir/run
        mkdir -p "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
        Xvfb "$DISPLAY_NUM" -screen 0 "${w}x${h}x24" >/dev/null 2>&1 &
        local xvfb=$!
        sleep 1
        export DISPLAY=$DISPLAY_NUM
        "$BIN" app >app.log 2>&1 &
        local app=$!
        local wid=""
        for _ in $(seq 1 120); do
            wid=$(xdotool search --onlyvisible --name gaitlab 2>/dev/null | head -1 || true)
            [ -n "$wid" ] && break
            sleep 0.5
        done
        xdotool windowmove "$wid" 0 0 windowsize "$wid" "$w" "$h"
        sleep 4
        xdotool windowfocus "$wid" 2>/dev/null || true
        if [ "$mode" = presenter ]; then
            # the View menu, then its last item, Presenter mode
            xdotool mousemove 101 12 click 1
            sleep 1.5
            xdotool mousemove 150 324 click 1
            sleep 1.5
            xdotool key Escape
        fi
        sleep "${WAIT:-8}"
        xdotool key ctrl+s
        sleep 4
        kill "$app" 2>/dev/null || true
        sleep 1
        kill "$xvfb" 2>/dev/null || true
        mv gaitlab-window-*.png "$OUT/${w}x${h}-${mode}.png"
    )
    rm -rf "$dir"
    echo "$OUT/${w}x${h}-${mode}.png"
}
for size in "1024 640" "1280 800" "1600 1000"; do
    for mode in default presenter; do
        # shellcheck disable=SC2086
        shot $size "$mode"
    done
done
