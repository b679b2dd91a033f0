#!/usr/bin/env bash
# Runs a command under a private Xvfb and exits with the command's own status.
# xvfb-run was used before; it replaced the status with its own (5) when cleaning up its
# temporary directory failed, and `-a` raced for display numbers between parallel tests.
# Here the server picks a free display itself (-displayfd).
# A display number is trusted only once a client connected to it sees this server's own
# screen size: CI once had Xvfb report :0 and the window then fail to open :0 (a server
# that died at once, or another machine-wide server answering on :0's abstract socket).
# So the server is checked, and on failure started again on a random high display, with
# its log printed. A parallel suite (ctest -j) then failed so once more (2026-12-24): each
# server now has a screen size of its own, so that the check cannot be answered by another
# test's server, and starts on a random high display from the first attempt (never :0).
# usage: with_xvfb.sh COMMAND [ARGS...]
set -u
width=$((1600 + RANDOM % 400)) height=$((1200 + RANDOM % 400))
geometry="$width $height"
log=$(mktemp /tmp/tarmac-xvfb-log.XXXXXX) || exit 1
server=""
start_server() { # [DISPLAY]: sets $display and $server, or returns 1
    local fifo
    fifo=$(mktemp -u /tmp/tarmac-xvfb.XXXXXX)
    mkfifo "$fifo" || return 1
    Xvfb "$1" -displayfd 3 -screen 0 "${width}x${height}x24" -nolisten tcp 3>"$fifo" 2>"$log" &
    server=$!
    display=""
    read -r -t 20 display <"$fifo"
    rm -f "$fifo"
    [ -n "$display" ] || return 1
    # Up to 10 s for the server to answer with its own screen size.
    for _ in $(seq 100); do
        kill -0 "$server" 2>/dev/null || return 1
        [ "$(DISPLAY=":$display" xdotool getdisplaygeometry 2>/dev/null)" = "$geometry" ] && return 0
        sleep 0.1
    done
    return 1
}
stop_server() {
    [ -n "$server" ] && kill "$server" 2>/dev/null && wait "$server" 2>/dev/null
    server=""
}
started=""
for attempt in 1 2 3; do
    start_server ":$((100 + RANDOM % 800))" && { started=1; break; }
    echo "with_xvfb.sh: attempt $attempt: Xvfb did not answer on :${display:-?}; its log:" >&2
    cat "$log" >&2
    stop_server
done
if [ -z "$started" ]; then
    rm -f "$log"
    echo "with_xvfb.sh: Xvfb did not start" >&2
    exit 1
fi
DISPLAY=":$display" "$@"
status=$?
stop_server
rm -f "$log"
exit $status
