#!/usr/bin/env bash
# Makes the golden frames anew on purpose, after an intended change (tests/golden/README.md):
# runs every session under tests/golden/ into out/goldens/new (and draws the sweep figure of
# tests/golden/plots), compares the new stills with
# tests/golden/frames exactly (droplab compare, name by name), writes a diff of each changed
# frame to out/goldens/diff for review, then copies the new stills over the goldens. Review
# the diffs and `git diff --stat tests/golden/frames` before committing. Never run in CI.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ -n "${CI:-}" ]; then
  echo "update-goldens.sh: refusing to run in CI; goldens are made on purpose, by a person" >&2
  exit 1
fi
scripts/setup.sh
rm -rf out/goldens
mkdir -p out/goldens/new tests/golden/frames
for s in tests/golden/*.session; do
  echo "session $s" >&2
  build/app/droplab session "$s" --out out/goldens/new
done
status=0
build/app/droplab compare tests/golden/frames out/goldens/new --diff out/goldens/diff || status=$?
if [ "$status" -eq 2 ]; then
  echo "update-goldens.sh: the comparison could not be made; goldens left as they were" >&2
  exit 2
fi
rm -f tests/golden/frames/*.png
cp out/goldens/new/*.png tests/golden/frames/
# The sweep figure of Plot.DrawsASweepAsItsGolden, from the sweep kept under tests/cli/.
mkdir -p out/goldens/plots out/goldens/diff
build/app/droplab plot tests/cli/sweep_fixture --x surface.contact_angle --y contact_length \
  --size 640x360 --out out/goldens/plots/sweep_contact_length.png >/dev/null
if ! build/app/droplab compare tests/golden/plots/sweep_contact_length.png \
  out/goldens/plots/sweep_contact_length.png --diff out/goldens/diff/sweep_contact_length.png; then
  status=1
fi
cp out/goldens/plots/sweep_contact_length.png tests/golden/plots/
if [ "$status" -eq 0 ]; then
  echo "update-goldens.sh: no golden frame changed" >&2
else
  echo "update-goldens.sh: goldens replaced; the changed frames' diffs are in out/goldens/diff" >&2
fi
