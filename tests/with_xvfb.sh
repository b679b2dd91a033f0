#!/usr/bin/env bash
# Runs a command under a private Xvfb and exits with the command's own status.
# xvfb-run was used before; it replaced the status with its own (5) when cleaning up its
# temporary directory failed, and `-a` raced for display numbers between parallel tests.
# Here the server picks a free display itself (-displayfd) and nothing is written to disk.
# usage: with_xvfb.sh COMMAND [ARGS...]
set -u
fifo=$(mktemp -u /tmp/tarmac-xvfb.XXXXXX)
mkfifo "$fifo" || exit 1
Xvfb -displayfd 3 -screen 0 1600x1200x24 -nolisten tcp 3>"$fifo" 2>/dev/null &
server=$!
read -r -t 20 display <"$fifo"
rm -f "$fifo"
if [ -z "${display:-}" ]; then
    echo "with_xvfb.sh: Xvfb did not start" >&2
    kill "$server" 2>/dev/null
    exit 1
fi
DISPLAY=":$display" "$@"
status=$?
kill "$server" 2>/dev/null
wait "$server" 2>/dev/null
exit $status
