#!/usr/bin/env bash
# The threaded parts under ThreadSanitizer, built in build-tsan/: the engine thread, scripted
# sessions (engine and render threads) and droplab record (engine thread, snapshot queue, render
# thread, the MP4 and PNG writers; the interrupt tests of record and session run the
# instrumented binary and stop it with SIGINT; the other Record tests exercise no threads of
# their own and run under ASan). Every session
# test runs but the slider one: its 0.4 ms of simulation takes a quarter of an hour instrumented,
# and the threads it uses are the ones the others use. The solver's stages are built without
# instrumentation (engine/CMakeLists.txt, DROPLAB_SOLVER_FLAGS): with OpenMP on one thread they
# run on the engine thread alone, so no race can lie inside them, and instrumented they made
# these tests ten times slower. Everything that hands data between threads (snapshots, the
# engine thread, the queue, the renderer, the writers) is instrumented. Reports go to
# build-tsan/reports/ (scripts/sanitizer-env.sh) and fail the script; the suppressions name
# libraries only.
set -euo pipefail
cd "$(dirname "$0")/.."
# -O1 -g1 (line tables) halves the compile time of -O2 -g; the solver's stages keep -O2.
cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDROPLAB_BENCH=OFF -DDROPLAB_PYTHON=OFF \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DCMAKE_CXX_FLAGS="-fsanitize=thread" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread" \
  -DDROPLAB_SOLVER_FLAGS="-fno-sanitize=thread;-O2" >/dev/null
cmake --build build-tsan -j"$(nproc)" --target interactive_tests cli_tests droplab
source scripts/sanitizer-env.sh "$PWD/build-tsan/reports"
status=0
build-tsan/tests/interactive_tests \
  --gtest_filter='EngineThread.*:Session.*:-Session.SliderReachesTheEngineAndTheDropPullsBack' \
  || status=$?
build-tsan/tests/cli_tests --gtest_filter='Record.SameRecording*:Interrupt.Record*:Interrupt.Session*' \
  || status=$?
sanitizer_reports || status=1
exit "$status"
