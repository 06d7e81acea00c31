#!/usr/bin/env bash
# Makes the README's pictures (assets/images/CASE.png) anew from real runs: the last frame of
# `droplab record` for each paper case, 640x360, phase colours, interface and caption; the shear
# case also shows the velocity arrows. About two minutes on 2 cores. Run it, and look at the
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
ls -l assets/images/
