#!/usr/bin/env bash
# AddressSanitizer, LeakSanitizer and UndefinedBehaviorSanitizer over the parts that read what a
# user types and the short engine tests, built in build-asan/. The subset, and why:
#   engine_unit_tests, engine_interface_tests  every engine stage on small lattices (seconds)
#   CaseFile, BadCaseFile, Check, Run,         the case loader, --set, the guards, state files
#   RunDriver, Interrupt                       and outputs, blow-up, Ctrl-C (short runs)
#   Record, RecordBadInput, Session            the recorder, the PNG and MP4 writers, OSMesa
#                                              and the session-script interpreter
#   Compare                                    the PNG reader behind droplab compare
#   render_tests (Renderer, Mp4, Png)          frames, the writers
# Left out, to keep this phase near six minutes, are tests that run for longer code that the
# shorter ones here run already (instrumented, each takes 25 to 45 s):
#   the slider and screenshot sessions         the session code of the other Session tests
#   Run.OneAndTwoThreads..., Run.Restart...    RunCase as in the other Run tests; the state-file
#                                              reader behind --restart is fuzzed under ASan
#   Laplace, StillFluid.LayeredFluid...        the solver's stages, as the short interface tests
#   Record.SameRecording...                    the recorder, as Record.FramesAtIntervals...
#   Interrupt.Session..., Interrupt.Validate... a session, and a run of the tank, with the
#                                              Ctrl-C check of the other Interrupt tests
#   EngineThread.*                             threading tests, for TSan; sessions here use it
# and the paper's cases (engine_case_tests, golden_tests), tens of seconds each in Release. All
# of them run in the plain ctest pass. Reports go to build-asan/reports/
# (scripts/sanitizer-env.sh) and fail the script.
set -euo pipefail
cd "$(dirname "$0")/.."
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
# -O1 -g1 (line tables) halves the compile time of -O2 -g; the solver's stages, instrumented
# like the rest, keep -O2 so that the short engine tests stay short.
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDROPLAB_BENCH=OFF -DDROPLAB_PYTHON=OFF \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DDROPLAB_SOLVER_FLAGS="-O2" \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" >/dev/null
cmake --build build-asan -j"$(nproc)" --target engine_unit_tests engine_interface_tests case_tests \
  cli_tests interactive_tests render_tests droplab
source scripts/sanitizer-env.sh "$PWD/build-asan/reports"
status=0
build-asan/tests/engine_unit_tests || status=$?
build-asan/tests/engine_interface_tests \
  --gtest_filter='-StillFluid.LayeredFluidInAWalledBoxStaysStill' \
  || status=$?
build-asan/tests/case_tests \
  --gtest_filter='-Run.OneAndTwoThreadsWriteTheSameBytes:Run.RestartContinuesBitForBit' || status=$?
build-asan/tests/cli_tests \
  --gtest_filter='-Record.SameRecordingTwiceGivesTheSameBytes:Interrupt.SessionLeavesAPlayableMovie:Interrupt.ValidateStopsAtTheRunInHand' \
  || status=$?
build-asan/tests/interactive_tests \
  --gtest_filter='-EngineThread.*:Session.SliderReachesTheEngineAndTheDropPullsBack:Session.ScreenshotsShowThePanelsOnlyWhenAskedAndRepeatExactly' \
  || status=$?
build-asan/tests/render_tests || status=$?
sanitizer_reports || status=1
exit "$status"
