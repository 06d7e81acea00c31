#!/usr/bin/env bash
# The default job: builds DropLab if needed and runs the wetting case (an oil drop spreading on a
# wall at 60 degrees), writing out/wetting/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
echo "Running cases/wetting.toml; outputs:" >&2
build/app/droplab run cases/wetting.toml --out out/wetting
