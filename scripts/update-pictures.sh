#!/usr/bin/env bash
# Makes the README's pictures (assets/images/CASE.png) anew from real runs: the last frame of
# `droplab record` for each paper case, 640x360, phase colours, interface and caption; the shear
# case also shows the velocity arrows; then the shear frames of README "The shear drive". About
# three minutes on 2 cores. Run it, and look at the
# pictures, when a change moves results (scripts/update-tables.sh does not run it).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for c in tank wetting shear; do
  overlays=interface,caption
  [[ $c == shear ]] && overlays=interface,velocity,caption
  echo "update-pictures.sh: $c" >&2
  if ! build/app/droplab record "cases/$c.toml" --size 640x360 --overlay "$overlays" \
    --png "$work/$c" >/dev/null 2>"$work/$c.log"; then
    cat "$work/$c.log" >&2
    exit 1
  fi
  last=$(ls "$work/$c" | sort | tail -n 1)
  cp "$work/$c/$last" "assets/images/$c.png"
done
# The shear case's frames at 0.30 and 0.34 ms (the paper's fig. 15), zoomed on the drop: the
# paper's one-off velocity (shear.toml) and the hysteresis window with the drive
# (shear_hysteresis.toml).
for c in shear shear_hysteresis; do
  echo "update-pictures.sh: $c frames" >&2
  if ! build/app/droplab record "cases/$c.toml" --size 640x360 --frame-dt 1e-5 \
    --zoom 0.2555e-3,-0.025e-3,0.7445e-3,0.25e-3 --overlay interface,velocity,caption \
    --png "$work/frames_$c" >/dev/null 2>"$work/frames_$c.log"; then
    cat "$work/frames_$c.log" >&2
    exit 1
  fi
  cp "$work/frames_$c/frame_000030.png" "assets/images/${c}_030.png"
  cp "$work/frames_$c/frame_000034.png" "assets/images/${c}_034.png"
done
ls -l assets/images/
