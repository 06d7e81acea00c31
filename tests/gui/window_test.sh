#!/usr/bin/env bash
# droplab gui under Xvfb (run by ctest through xvfb-run, tests/CMakeLists.txt):
# 1. a session script run in the window writes the same screenshots, byte for byte, as the
#    same script run headless by droplab session;
# 2. the free-running window, dumped from the X server (xwd), shows the panels and the
#    particles: ImGui's title bars and the two phases' colours where the window is;
# 3. with no display, droplab gui says so and names droplab session.
# Usage: window_test.sh DROPLAB SOURCE_DIR WORK_DIR
set -euo pipefail
droplab=$1 source=$2 work=$3/gui_window
rm -rf "$work"
mkdir -p "$work"
cd "$source"
fail() { echo "FAIL: $*"; exit 1; }
[ -n "${DISPLAY:-}" ] || fail "no DISPLAY: run this under xvfb-run"

cat > "$work/play.session" <<'SCRIPT'
load wetting
show panels on
click "Play"
wait frames=6
screenshot panels.png
select "Mode" "pressure"
drag "Contact angle" 90
wait frames=4
click "Pause"
screenshot pressure.png
screenshot still.png 480x240
quit
SCRIPT
"$droplab" session "$work/play.session" --size 1280x720 --out "$work/headless" 2> "$work/headless.txt"
"$droplab" gui --session "$work/play.session" --size 1280x720 --out "$work/window" 2> "$work/window.txt" \
  || fail "droplab gui --session: $(cat "$work/window.txt")"
for f in panels.png pressure.png still.png; do
  cmp "$work/headless/$f" "$work/window/$f" || fail "$f differs between the window and droplab session"
done
echo "the window's session wrote the headless session's three screenshots, byte for byte"

# The free-running window: wait for the line it prints once its first frame is shown.
"$droplab" gui cases/wetting.toml --size 800x450 2> "$work/free.txt" &
pid=$!
for _ in $(seq 600); do
  grep -q "showing wetting in a 800x450 window" "$work/free.txt" && break
  kill -0 "$pid" 2>/dev/null || fail "droplab gui ended: $(cat "$work/free.txt")"
  sleep 0.1
done
grep -q "showing wetting" "$work/free.txt" || { kill -9 "$pid"; fail "the window did not show in a minute"; }
xwd -root -silent > "$work/screen.xwd"
kill -INT "$pid"
code=0
wait "$pid" || code=$?
[ "$code" -eq 130 ] || fail "droplab gui ended with $code on SIGINT, not 130"
/usr/bin/python3 - "$work/screen.xwd" "$work/screen.png" <<'PY'
import sys
sys.path.insert(0, "tests/gui")
from xwd_image import read_xwd, write_png
width, height, rows = read_xwd(sys.argv[1])
write_png(sys.argv[2], width, height, rows)
def count(colour, x0, y0, x1, y1, tol=12):
    n = 0
    for y in range(y0, y1):
        row = rows[y]
        for x in range(x0, x1):
            if all(abs(row[3 * x + k] - colour[k]) <= tol for k in range(3)):
                n += 1
    return n
# Inside the window (the top left 800x450 of the screen, Xvfb having no window manager): the
# panels and the oil (Okabe-Ito orange) and water (sky blue); outside it, the black root only.
# Title bars and slider grabs are ImGui's dark style's colours exactly; particles are drawn
# in theirs with anti-aliased rims, hence a small tolerance.
checks = {"panel title bars": ((10, 10, 10), 0, 5000),
          "slider grabs": ((61, 133, 224), 0, 500),
          "oil particles": ((230, 159, 0), 12, 2000),
          "water particles": ((86, 180, 233), 12, 5000)}
bad = 0
for what, (colour, tol, least) in checks.items():
    n = count(colour, 0, 0, 800, 450, tol)
    print(f"{what}: {n} pixels")
    if n < least:
        print(f"FAIL: fewer than {least} pixels of {what} in the window")
        bad = 1
outside = count((0, 0, 0), 800, 0, width, height, tol=0)
if outside != (width - 800) * height:
    print(f"FAIL: the screen right of the window is not all black ({outside} pixels black)")
    bad = 1
sys.exit(bad)
PY

# No display: refused with a pointer to droplab session.
out=$(env -u DISPLAY -u WAYLAND_DISPLAY "$droplab" gui 2>&1 || true)
echo "$out" | grep -q "no display" || fail "without a display: $out"
echo "$out" | grep -q "droplab session" || fail "without a display, droplab session not named: $out"
echo "PASS"
