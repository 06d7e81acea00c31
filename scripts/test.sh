#!/usr/bin/env bash
# Builds DropLab if needed and runs every test: first the threaded parts under ThreadSanitizer
# (scripts/tsan.sh), then the whole suite with ctest (unit, interface, the paper's cases,
# renderer, recording, sessions).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/tsan.sh
cd build
ctest --output-on-failure --timeout 900 "$@"
