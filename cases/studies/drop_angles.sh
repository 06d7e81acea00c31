#!/usr/bin/env bash
# The paper's figures 12 and 13: the oil drop spreading on the floor from its tangent circle,
# for contact angles of 30 to 150 degrees: its contact length against time (figure 12) and at
# rest against the circular cap of the same area (figure 13), with the angles and heights. The
# drag of the validation runs (1e4 / s) brings each drop to rest in the 2 ms, the last quarter
# averaged. Five runs of the wetting case; a few minutes with --jobs 2 on 2 cores.
#   cases/studies/drop_angles.sh [OUT]   (default out/studies/drop_angles); figures in OUT/plots
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-out/studies/drop_angles}
droplab=${DROPLAB:-build/app/droplab}
"$droplab" sweep cases/wetting.toml --set surface.contact_angle=30:150:30 \
  --set damping.rate=1e4 --set time.end=2e-3 \
  --jobs "${JOBS:-2}" --out "$out"
"$droplab" plot "$out"
