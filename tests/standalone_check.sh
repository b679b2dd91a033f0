#!/usr/bin/env bash
# The repository stands alone, as a user clones it: nothing in it reads the shared folder
# that a developer's checkout (and CI's clone) has beside it. Without a second build and
# run of the whole suite (CI's own fresh clone already proves the tracked files build):
# 1. no source, build file, script or test names that folder;
# 2. the tests that read data files (unit, goldens, apt.dat, the shared glTF files; not
#    the sanitized builds of the same unit tests, which read the same files) pass with the
#    folder hidden: a mount namespace binds an empty folder over it, so the same paths
#    reach nothing.
# Usage: standalone_check.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src=$(cd "$1" && pwd)
build=$2
cd "$src"
named=$(git ls-files -co --exclude-standard -z |
    grep -zE '(\.(cpp|h|hpp|cmake|sh|py|in|frag|vert|json)|CMakeLists\.txt|CMakePresets\.json|^\.ci/.*)$' |
    xargs -0 grep -nE '\.\./shared|/shared/(data|notes)' -- 2>/dev/null | grep -v '^tests/standalone_check\.sh:' || true)
if [ -n "$named" ]; then
    printf '%s\n' "$named"
    echo "standalone_check: the files above name the shared folder beside the checkout"
    exit 1
fi
echo "standalone_check: no file names the shared folder"
# Both runs: every unit test, and the render tests that read data files.
run_data_tests='
    ctest --test-dir "$1" -E "^Standalone\." --output-on-failure -L "^unit$"
    ctest --test-dir "$1" -E "^Standalone\." --output-on-failure -R "^(Golden|Apt|Cli\.EveryShared|Loader)"
'
shared="$(dirname "$src")/shared"
if [ -d "$shared" ]; then
    echo "standalone_check: running the data-reading tests with $shared hidden"
    exec unshare -m bash -ec 'mount --bind "$(mktemp -d)" "$2"; [ -z "$(ls -A "$2")" ]; '"$run_data_tests" \
        standalone "$build" "$shared"
fi
echo "standalone_check: no shared folder beside the checkout; running the data-reading tests as they are"
bash -ec "$run_data_tests" standalone "$build"
