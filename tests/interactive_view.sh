#!/usr/bin/env bash
# Drives `tarmac view` as a person would, under Xvfb with xdotool: the help overlay (so its
# pass runs under synchronization validation too), a few steps forward, an F12 screenshot
# (with the overlay in it), Esc. Fails unless the window opened, the camera moved,
# the screenshot was written, validation stayed clean and the exit code was 0.
# usage: interactive_view.sh TARMAC WORKDIR   (run inside with_xvfb.sh)
set -u
tarmac=$1 work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
# The same pins as runTarmac (tests/test_support.cpp): lavapipe, validation, synchronization validation.
export VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json VK_INSTANCE_LAYERS=VK_LAYER_KHRONOS_validation
export VK_LAYER_ENABLES=VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT:VALIDATION_CHECK_ENABLE_SYNCHRONIZATION_VALIDATION_QUEUE_SUBMIT
"$tarmac" view --size 640x360 >out.txt 2>err.txt &
pid=$!
fail() { echo "FAIL: $*"; cat err.txt; kill $pid 2>/dev/null; exit 1; }
wid=""
# Each step waits for what the window reports (its title, its stdout), never a fixed
# time: on a loaded machine a frame can take seconds. Polls every 0.1 s, up to 60 s.
until_true() { # DESCRIPTION COMMAND...
    local what=$1; shift
    for _ in $(seq 600); do "$@" && return 0; kill -0 $pid 2>/dev/null || fail "tarmac exited while waiting: $what"; sleep 0.1; done
    fail "timed out waiting: $what"
}
found_window() { wid=$(xdotool search --name '^tarmac' 2>/dev/null | head -1); [ -n "$wid" ]; }
title() { xdotool getwindowname "$wid"; }
altitude() { sed -E 's/.*\|  ([0-9.]+) m above ground.*/\1/' <<<"$1"; }
title_has() { [[ "$(title)" == *"$1"* ]]; }
position() { sed -E 's/.*\|  (\([^)]*\))  \|.*/\1/' <<<"$1"; }
moved_from() { [ "$(position "$(title)")" != "$1" ]; }
altitude_between() { awk -v a="$(altitude "$(title)")" -v lo="$1" -v hi="$2" 'BEGIN { exit !(a > lo && a < hi) }'; }
until_true "a window" found_window
until_true "the first frame's title" title_has "above ground"
before=$(title)
xdotool key --window "$wid" h
# Held keys move the camera for as long as they are down: that time is the input itself.
for _ in 1 2 3 4 5; do xdotool keydown --window "$wid" w; sleep 0.2; xdotool keyup --window "$wid" w; done
until_true "the camera to move" moved_from "$(position "$before")"
after=$(title)
xdotool key --window "$wid" F12
until_true "the screenshot line" grep -q "screenshot: tarmac-screenshot-1.png" out.txt
xdotool key --window "$wid" 3
until_true "3 to go to the top view" altitude_between 500 1e9
top=$(title)
xdotool key --window "$wid" p
until_true "P to play the approach" title_has "approach"
playing=$(title)
xdotool key --window "$wid" r
until_true "R to reset to the touchdown view" altitude_between 2.9 3.1
reset=$(title)
xdotool key --window "$wid" Escape
wait $pid; rc=$?
echo "before: $before"; echo "after:  $after"; echo "top:    $top"; echo "play:   $playing"; echo "reset:  $reset"
[ $rc -eq 0 ] || fail "exit code $rc"
[[ "$after" == *"above ground"* ]] || fail "the title shows no altitude"
[ -s tarmac-screenshot-1.png ] || fail "no screenshot file"
grep -q "validation errors: 0" err.txt || fail "validation not clean"
echo "1 passed, 0 failed"
