#!/usr/bin/env bash
# The repository stands alone: a copy of its files (tracked, and untracked but not
# ignored), with nothing beside it, configures, builds and passes the whole suite.
# Usage: standalone_check.sh SOURCE_DIR WORK_DIR
set -euo pipefail
src=$1
work=$2
rm -rf "$work"
mkdir -p "$work/repo"
cd "$src"
git ls-files -co --exclude-standard -z | while IFS= read -r -d '' f; do [ -e "$f" ] && printf '%s\0' "$f"; done |
    tar -c --null -T - | tar -x -C "$work/repo"
[ ! -e "$work/shared" ] || { echo "standalone_check: $work/shared exists"; exit 1; }
cd "$work/repo"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build --parallel "$(nproc)" >/dev/null
build/tarmac --help >/dev/null # where the README's Quick start runs it
ctest --test-dir build -E '^Standalone\.' --output-on-failure
