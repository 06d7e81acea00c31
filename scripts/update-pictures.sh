#!/usr/bin/env bash
# Makes the README's pictures (assets/images/CASE.png and CASE_smooth.png) anew from real runs:
# the last frame of `droplab record` for each paper case, 640x360, phase colours, interface and
# caption, in the particle and the smooth style; the shear case also shows the velocity arrows;
# then the window under Xvfb (gui.png) and the shear frames of README "The shear drive". About
# five minutes on 2 cores. Run it, and look at the
# pictures, when a change moves results (scripts/update-tables.sh does not run it).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for c in tank wetting shear; do
  overlays=interface,caption
  [[ $c == shear ]] && overlays=interface,velocity,caption
  for style in particles smooth; do
    echo "update-pictures.sh: $c, $style" >&2
    if ! build/app/droplab record "cases/$c.toml" --size 640x360 --overlay "$overlays" \
      --style "$style" --png "$work/$c-$style" >/dev/null 2>"$work/$c.log"; then
      cat "$work/$c.log" >&2
      exit 1
    fi
    last=$(ls "$work/$c-$style" | sort | tail -n 1)
    name=$c
    [[ $style == smooth ]] && name=${c}_smooth
    cp "$work/$c-$style/$last" "assets/images/$name.png"
  done
done
# The window (README "The window"), as the X server shows it: droplab gui under Xvfb running
# a session to 0.2 ms with the panels on, dumped with xwd once its screenshot is written.
echo "update-pictures.sh: the window" >&2
cat > "$work/window.session" <<'SCRIPT'
load wetting
show panels on
select "Style" "smooth"
set "Until (ms)" 0.2
click "Go"
wait t=0.2e-3
screenshot ready.png
wait frames=1000000
SCRIPT
cat > "$work/window.sh" <<SHOT
build/app/droplab gui --session "$work/window.session" --out "$work/window" 2>"$work/window.log" &
pid=\$!
for _ in \$(seq 1200); do
  [ -f "$work/window/ready.png" ] && break
  kill -0 \$pid 2>/dev/null || break
  sleep 0.1
done
[ -f "$work/window/ready.png" ] || { cat "$work/window.log" >&2; kill -9 \$pid 2>/dev/null; exit 1; }
xwd -root -silent > "$work/window.xwd"
kill -INT \$pid; wait \$pid || true
SHOT
xvfb-run -a -s "-screen 0 1280x720x24" bash "$work/window.sh"
/usr/bin/python3 tests/gui/xwd_image.py "$work/window.xwd" assets/images/gui.png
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
