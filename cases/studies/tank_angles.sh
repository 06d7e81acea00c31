#!/usr/bin/env bash
# The paper's figures 6 and 7: how far the water climbs the side walls of the tank (and how far
# its middle falls) against the walls' contact angle, 30 to 150 degrees, with the meniscus arc
# of METHOD.md dashed. The side walls take the swept angle, the lid and floor stay neutral
# (90), and the drag of the validation runs (250 / s for 60 ms, the last fifth averaged) brings
# each level to rest. Five runs of the tank; about a minute and a half with --jobs 2 on 2 cores.
#   cases/studies/tank_angles.sh [OUT]   (default out/studies/tank_angles); figures in OUT/plots
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-out/studies/tank_angles}
droplab=${DROPLAB:-build/app/droplab}
"$droplab" sweep cases/tank.toml --set surface.contact_angle=30:150:30 \
  --set walls.top.contact_angle=90 --set walls.bottom.contact_angle=90 \
  --set damping.rate=250 --set time.end=60e-3 --set time.output_interval=1e-3 \
  --jobs "${JOBS:-2}" --out "$out"
"$droplab" plot "$out"
