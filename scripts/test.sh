#!/usr/bin/env bash
# Builds DropLab if needed and runs every test (unit, interface and the paper's cases).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cd build
ctest --output-on-failure --timeout 900 "$@"
