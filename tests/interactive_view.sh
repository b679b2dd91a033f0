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
for _ in $(seq 50); do wid=$(xdotool search --name '^tarmac' 2>/dev/null | head -1); [ -n "$wid" ] && break; sleep 0.2; done
[ -n "$wid" ] || fail "no window appeared"
sleep 1
before=$(xdotool getwindowname "$wid")
xdotool key --window "$wid" h
for _ in 1 2 3 4 5; do xdotool keydown --window "$wid" w; sleep 0.2; xdotool keyup --window "$wid" w; done
xdotool key --window "$wid" F12
sleep 1.5
after=$(xdotool getwindowname "$wid")
altitude() { sed -E 's/.*\|  ([0-9.]+) m above ground.*/\1/' <<<"$1"; }
xdotool key --window "$wid" 3; sleep 1
top=$(xdotool getwindowname "$wid")
xdotool key --window "$wid" p; sleep 1
playing=$(xdotool getwindowname "$wid")
xdotool key --window "$wid" r; sleep 1
reset=$(xdotool getwindowname "$wid")
xdotool key --window "$wid" Escape
wait $pid; rc=$?
echo "before: $before"; echo "after:  $after"; echo "top:    $top"; echo "play:   $playing"; echo "reset:  $reset"
[ $rc -eq 0 ] || fail "exit code $rc"
[[ "$after" == *"above ground"* ]] || fail "the title shows no altitude"
[ "$before" != "$after" ] || fail "the camera did not move"
grep -q "screenshot: tarmac-screenshot-1.png" out.txt || fail "no screenshot line"
awk -v a="$(altitude "$top")" 'BEGIN { exit !(a > 500) }' || fail "3 did not go to the top view"
[[ "$playing" == *"approach"* ]] || fail "P did not play the approach"
awk -v a="$(altitude "$reset")" 'BEGIN { exit !(a > 2.9 && a < 3.1) }' || fail "R did not reset to the touchdown view"
[ -s tarmac-screenshot-1.png ] || fail "no screenshot file"
grep -q "validation errors: 0" err.txt || fail "validation not clean"
echo "1 passed, 0 failed"
