#!/usr/bin/env bash
# The threaded parts under ThreadSanitizer: the engine thread and scripted sessions (engine and
# render threads), built in build-tsan/. OpenMP runs on one thread here: libgomp is not
# instrumented, and its own synchronisation would be reported as races. Every session test runs
# but the slider one: its 0.4 ms of simulation takes a quarter of an hour instrumented, and the
# threads it uses are the ones the others use.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDROPLAB_BENCH=OFF \
  -DCMAKE_CXX_FLAGS="-fsanitize=thread" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread" >/dev/null
cmake --build build-tsan -j"$(nproc)" --target app_tests
DROPLAB_SOURCE_DIR="$PWD" OMP_NUM_THREADS=1 TSAN_OPTIONS="halt_on_error=1 report_signal_unsafe=0" \
  build-tsan/tests/app_tests --gtest_filter='EngineThread.*:Session.*:-Session.SliderReachesTheEngineAndTheDropPullsBack'
