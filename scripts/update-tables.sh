#!/usr/bin/env bash
# Regenerates the measured tables in README.md and the key reference in cases/README.md from
# real runs on this machine:
#   accuracy and run times   build/app/droplab validate        (about 5 minutes on 2 cores)
#   speed                    build/bench/droplab_bench         (about 2 minutes)
#   case-file keys           build/app/droplab keys
# Each table is replaced between its <!-- NAME:begin --> and <!-- NAME:end --> markers.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh

replace() {  # replace FILE NAME < new-content
  local file=$1 name=$2 body
  body=$(cat)
  BODY="$body" awk -v name="$name" '
    $0 == "<!-- " name ":begin -->" { print; print ENVIRON["BODY"]; skip = 1; next }
    $0 == "<!-- " name ":end -->" { skip = 0 }
    !skip { print }' "$file" > "$file.tmp"
  mv "$file.tmp" "$file"
}

build/app/droplab keys | replace cases/README.md keys

machine="$(lscpu | sed -n 's/^Model name: *//p' | head -n1), $(nproc) cores"
{
  echo "Measured on $machine, $(date -u +%Y-%m-%d), by \`scripts/update-tables.sh\`."
  echo
  build/app/droplab validate --out out/validate
} | replace README.md accuracy

{
  echo "Measured on $machine, $(date -u +%Y-%m-%d), by \`scripts/update-tables.sh\`"
  echo "(\`build/bench/droplab_bench\`: the wetting case, all physics on, 2 s of steps per row)."
  echo
  echo "| particles | threads | ms per step | particle-steps/s |"
  echo "| --- | --- | --- | --- |"
  build/bench/droplab_bench --benchmark_format=csv 2>/dev/null |
    awk -F, 'NR > 1 && $1 ~ /WettingStep/ {
      # columns: name,iterations,real_time,cpu_time,time_unit,bytes,items,label,error_occurred,error_message,particle_steps_per_second,particles,threads
      printf "| %d | %d | %.2f | %.3g |\n", $12, $13, $3, $11 }'
} | replace README.md speed
echo "tables updated" >&2
