#!/usr/bin/env bash
# Regenerates the measured tables in README.md and the key reference in cases/README.md from
# real runs on this machine (about 30 minutes on 2 cores):
#   accuracy and run times   build/app/droplab validate
#   solver speed             build/bench/droplab_bench
#   render speed             build/bench/droplab_render_bench
#   recording overhead       droplab run against droplab record of each paper case
#   session speed            droplab run against droplab session of the wetting case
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

{
  echo "Measured on $machine, $(date -u +%Y-%m-%d), by \`scripts/update-tables.sh\`"
  echo "(\`build/bench/droplab_render_bench\`: a snapshot of each paper case after 20 steps, phase"
  echo "colours, interface line and caption; encoding is H.264 through libx264, ultrafast)."
  echo
  echo "| case | particles | frame | render only (frames/s) | render and encode (frames/s) |"
  echo "| --- | --- | --- | --- | --- |"
  build/bench/droplab_render_bench --benchmark_format=csv 2>/dev/null |
    awk -F, 'NR > 1 && $1 ~ /RenderFrame/ {
      # columns: name,iterations,real_time,cpu_time,time_unit,bytes,items,label,error_occurred,error_message,frames_per_second,particles
      split($1, a, "/"); sub("case:", "", a[2]); sub("width:", "", a[3]); sub("encode:", "", a[4]);
      name[0] = "tank"; name[1] = "wetting"; name[2] = "shear";
      key = a[2] "/" a[3]; fps[key, a[4]] = $11; parts[key] = $12
      if (!(key in seen)) { seen[key] = 1; order[++n] = key }
    }
    END {
      for (k = 1; k <= n; ++k) {
        split(order[k], b, "/");
        printf "| %s | %d | %sx%s | %.1f | %.1f |\n", name[b[1]], parts[order[k]], b[2],
               b[2] == 1280 ? 720 : 1080, fps[order[k], 0], fps[order[k], 1]
      }
    }'
} | replace README.md render_speed

{
  echo "Measured on $machine, $(date -u +%Y-%m-%d), by \`scripts/update-tables.sh\`: each paper case"
  echo "run bare (\`droplab run\`) and recorded (\`droplab record\`, 1280x720 MP4, phase colours,"
  echo "interface and caption, a frame every \`time.output_interval\`), 2 threads."
  echo
  echo "| case | simulated (ms) | frames | bare run (s) | recording (s) | ratio |"
  echo "| --- | --- | --- | --- | --- | --- |"
  for c in tank wetting shear; do
    t0=$(date +%s.%N)
    build/app/droplab run "cases/$c.toml" --quiet --out "out/overhead/$c"
    t1=$(date +%s.%N)
    frames=$(build/app/droplab record "cases/$c.toml" --overlay interface,caption \
      --mp4 "out/overhead/$c.mp4" 2>&1 | sed -n 's/.*: \([0-9]*\) frames$/\1/p')
    t2=$(date +%s.%N)
    end=$(sed -n 's/^end = //p' "cases/$c.toml")
    awk -v c="$c" -v e="$end" -v f="$frames" -v a="$t0" -v b="$t1" -v d="$t2" 'BEGIN {
      printf "| %s | %.3g | %s | %.1f | %.1f | %.2f |\n", c, e * 1e3, f, b - a, d - b, (d - b) / (b - a) }'
  done
} | replace README.md recording
{
  echo "Measured on $machine, $(date -u +%Y-%m-%d), by \`scripts/update-tables.sh\`: the wetting case"
  echo "(0.6 ms) run bare, then as a session with the panels drawn into every 1280x720 frame"
  echo "(\`bench/wetting.session\`), then the teaching demo, which also drags the contact angle and"
  echo "records an MP4. Sessions run in lock-step: the engine waits while a frame is drawn."
  echo
  echo "| run | steps | wall (s) | steps/s | engine stepping (s) |"
  echo "| --- | --- | --- | --- | --- |"
  build/app/droplab run cases/wetting.toml --quiet --out out/session_speed/run
  sed -n 's/.*"steps": \([0-9]*\).*/\1/p; s/.*"wall_time": \([0-9.]*\).*/\1/p' out/session_speed/run/summary.json |
    paste - - | awk '{ printf "| droplab run | %d | %.1f | %.0f | %.1f |\n", $1, $2, $1 / $2, $2 }'
  for s in bench/wetting.session cases/sessions/teaching.session; do
    build/app/droplab session "$s" --out out/session_speed 2>&1 |
      sed -n 's/^session: [0-9]* frames, \([0-9]*\) steps in \([0-9.]*\) s: \([0-9.]*\) steps\/s; engine stepping \([0-9.]*\) s$/\1 \2 \3 \4/p' |
      awk -v s="$s" '{ printf "| droplab session %s | %d | %.1f | %.0f | %.1f |\n", s, $1, $2, $3, $4 }'
  done
} | replace README.md session_speed
echo "tables updated" >&2
