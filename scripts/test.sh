#!/usr/bin/env bash
# Builds DropLab if needed and runs every test:
#   1. the threaded parts under ThreadSanitizer (scripts/tsan.sh),
#   2. the input readers, short engine tests, recorder and sessions under AddressSanitizer,
#      LeakSanitizer and UndefinedBehaviorSanitizer (scripts/asan.sh),
#   3. each libFuzzer target for 30 s from its seed corpus (scripts/fuzz.sh 30),
#   4. the whole suite with ctest (unit, interface, the paper's cases, renderer, recording,
#      sessions, golden frames).
# Any sanitizer report, fuzzer crash or failed test fails it. Extra arguments go to ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
phase() { echo "test.sh: $1 ($(( $(date +%s) - start )) s so far)" >&2; }
# What only the tests need: VTK's Python reader for the VTK files, a one-node Slurm, an X
# server for the window (xvfb-run) and xwd to read it back, pytest, nbclient and
# ipykernel for the Python module and its notebooks.
scripts/install-packages.sh python3-vtk9 munge slurm-wlm xvfb xauth x11-apps python3-pytest \
  python3-nbclient python3-ipykernel
scripts/setup.sh
phase "ThreadSanitizer"
scripts/tsan.sh
phase "AddressSanitizer and UndefinedBehaviorSanitizer"
scripts/asan.sh
phase "fuzzing"
scripts/fuzz.sh 30
phase "ctest"
# OpenMP threads that wait at a barrier sleep at once instead of spinning. On a machine busy with
# other work a spinning thread takes the core its partner needs: tank_60 took 143 s beside a CPU
# hog with libgomp's default and 75 s with this; alone, 43 s and 52 s. Results do not change.
export OMP_WAIT_POLICY=PASSIVE
cd build
ctest --output-on-failure --timeout 900 "$@"
