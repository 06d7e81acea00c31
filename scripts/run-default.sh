#!/usr/bin/env bash
# The default job: builds DropLab if needed, then films the wetting case (an oil drop spreading
# on a wall at 60 degrees; phase colours in the smooth style, the interface line and a caption)
# to out/wetting/wetting.mp4, 120 frames at 30 per second. README "Smooth rendering" says why
# the smooth style.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
echo "Filming cases/wetting.toml; the movie:" >&2
build/app/droplab record cases/wetting.toml --style smooth --overlay interface,caption \
  --mp4 out/wetting/wetting.mp4
