#!/usr/bin/env bash
# Installs missing packages, builds everything (Release) and runs the whole test suite with CTest
# (GUI tests under xvfb-run). The sanitizer and fuzz runs are .ci/sanitizers.sh, which CI (.ci/run)
# runs after this script; PARTSCOPE_SANITIZERS=1 ./test.sh runs them here too.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
start=$(date +%s)
stage() { echo "== $1 == (at $(( $(date +%s) - start )) s)"; }
cmake/install-deps.sh
jobs=$(nproc)

stage "build (Release)"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DPARTSCOPE_BUILD_TESTS=ON -DPARTSCOPE_WERROR=ON >/dev/null
cmake --build build -j "$jobs"

stage "tests"
xvfb-run -a -s "-screen 0 1280x1024x24" ctest --test-dir build --output-on-failure -j "$jobs"

if [ "${PARTSCOPE_SANITIZERS:-0}" = "1" ]; then
  .ci/sanitizers.sh
fi
echo "test.sh finished in $(( $(date +%s) - start )) s"
