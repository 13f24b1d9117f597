#!/usr/bin/env bash
# The memory and undefined-behaviour checks, run by CI after ./test.sh: builds the core and I/O
# tests with ASan+UBSan in build-asan/ and runs them, then the app and view tests (with the window
# and the two programs) in the same build under xvfb-run, then runs each parser fuzzer for a bounded
# time (PARTSCOPE_FUZZ_SECONDS, default 10) in build-fuzz/. Any failure fails the script.
# Kept out of ./test.sh so that the developer's suite stays well under 30 minutes on a fresh
# machine; PARTSCOPE_SANITIZERS=1 ./test.sh runs it at the end of the suite.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
start=$(date +%s)
stage() { echo "== $1 == (at $(( $(date +%s) - start )) s)"; }
cmake/install-deps.sh
jobs=$(nproc)

stage "core and I/O tests under AddressSanitizer + UndefinedBehaviorSanitizer"
# -O1 -g1 (line tables only) instead of RelWithDebInfo's -O2 -g: ASan's recommended level, and the
# build takes 6.7 instead of 14.5 minutes on 2 cores (full debug info of Eigen/Boost-heavy code
# dominated it); the reports keep file:line.
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPARTSCOPE_BUILD_GUI=ON \
      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1" \
      -DPARTSCOPE_SANITIZE=address,undefined -DPARTSCOPE_BUILD_TESTS=ON >/dev/null
cmake --build build-asan -j "$jobs" --target core-tests
# QtTest aborts a test function after 300 s by default; under the sanitizers the co-segmentation
# pipeline test's variants function (18 candidate variants on five octopuses, 26 s in Release) takes longer, so
# the limit per function is raised here; CTest's per-test TIMEOUT (tests/CMakeLists.txt) still bounds each test.
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  QTEST_FUNCTION_TIMEOUT=900000 ctest --test-dir build-asan --output-on-failure -L "core" -LE slow -j "$jobs"

stage "app and view tests under AddressSanitizer + UndefinedBehaviorSanitizer"
# The window, the tools, the view and the two programs they start, instrumented; Qt, VTK and Mesa are
# not. Leak detection is off here: libdbus (under Qt) and a library unloaded before exit (the GL
# driver, an "<unknown module>" to LeakSanitizer) keep allocations it reports as leaks (1,144 bytes in
# test_mesh_view), which no suppression by name can match; use-after-free, overflows and UBSan's
# checks (the vptr check found members called on half-destroyed widgets) stay on and stop the run.
cmake --build build-asan -j "$jobs" --target gui-tests
ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  QTEST_FUNCTION_TIMEOUT=900000 xvfb-run -a -s "-screen 0 1280x1024x24" \
  ctest --test-dir build-asan --output-on-failure -L "app|gui" -j "$jobs"

if [ -f fuzz/smoke.sh ] && command -v clang++ >/dev/null 2>&1; then
  stage "fuzz smoke run"
  CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1" \
      -DPARTSCOPE_BUILD_GUI=OFF -DPARTSCOPE_BUILD_TESTS=OFF -DPARTSCOPE_BUILD_FUZZERS=ON \
      -DPARTSCOPE_SANITIZE=address,undefined >/dev/null
  cmake --build build-fuzz -j "$jobs" --target partscope-fuzzers
  bash fuzz/smoke.sh build-fuzz "${PARTSCOPE_FUZZ_SECONDS:-10}"
fi
echo "sanitizers.sh finished in $(( $(date +%s) - start )) s"
