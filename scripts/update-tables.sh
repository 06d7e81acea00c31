#!/usr/bin/env bash
# Regenerates the measured tables in README.md and the key reference in cases/README.md from
# real runs on this machine (about 45 minutes on 2 cores):
#   accuracy and run times   build/app/droplab validate
#   convergence              from the accuracy table's runs (out/validate/tables.md)
#   solver speed             build/bench/droplab_bench
#   render speed             build/bench/droplab_render_bench
#   recording overhead       droplab run against droplab record of each paper case
#   window                   droplab gui under Xvfb: frames/s and the engine's steps/s
#   session speed            droplab run against droplab session of the wetting case
#   solver profile           droplab run --profile of each paper case
#   time to answer           three runs on 1 and 2 threads, by this commit and by the commit
#                            before the speed work (07953e6, built once under out/speed-base)
#   hysteresis thresholds    scripts/bisect-threshold.sh on cases/incline.toml (gravity) and
#                            cases/shear_hysteresis.toml (peak speed), both contact models
#   studies                  cases/studies/*.sh with --jobs 2, and their figures
#   case-file keys           build/app/droplab keys
# Each table is replaced between its <!-- NAME:begin --> and <!-- NAME:end --> markers.
#   scripts/update-tables.sh                  every table
#   scripts/update-tables.sh --only NAME...   just these (keys accuracy convergence hysteresis
#                                             speed profile time_to_answer render_speed
#                                             recording window session_speed studies)
#   scripts/update-tables.sh --rows RUN...    the accuracy table's rows of these validation runs
#                                             run again and put in place of theirs (new runs
#                                             added at the end) in out/validate/tables.md, which
#                                             a whole accuracy run made before; then the
#                                             accuracy and convergence tables from it
set -euo pipefail
cd "$(dirname "$0")/.."
tables="keys accuracy convergence hysteresis speed profile time_to_answer render_speed recording window session_speed studies"
only=""
rows=""
if [[ ${1:-} == --rows ]]; then
  shift
  [[ -n ${1:-} ]] || { echo "update-tables.sh: --rows needs validation run names (droplab validate --list)" >&2; exit 1; }
  rows="$*"
  only=" accuracy convergence "
elif [[ ${1:-} == --only ]]; then
  shift
  for n in "$@"; do
    [[ " $tables " == *" $n "* ]] || { echo "update-tables.sh: no table named '$n' (tables: $tables)" >&2; exit 1; }
  done
  only=" $* "
  [[ -n ${1:-} ]] || { echo "update-tables.sh: --only needs table names ($tables)" >&2; exit 1; }
elif [[ -n ${1:-} ]]; then
  echo "usage: scripts/update-tables.sh [--only NAME... | --rows RUN...]   (tables: $tables)" >&2
  exit 1
fi
want() { [[ -z $only || $only == *" $1 "* ]]; }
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

if want keys; then build/app/droplab keys | replace cases/README.md keys; fi

machine="$(lscpu | sed -n 's/^Model name: *//p' | head -n1), $(nproc) cores"
# Each contact model's keys stated where a table runs both, so that a default does not move a
# row: the angle model with the paper's walls, the force model with impermeable ones (README,
# Contact lines).
angle=(--set surface.contact_model=angle --set walls.impermeable=false)
force=(--set surface.contact_model=force --set walls.impermeable=true)
if want accuracy; then
mkdir -p out/validate
# A run that blows up is a row of the table that says so (validate then exits 1): the table is
# still written, and the other tables made from it.
if [[ -z $rows ]]; then
  build/app/droplab validate --out out/validate > out/validate/tables.md ||
    echo "update-tables.sh: some validation runs failed; their rows say how" >&2
  echo "Measured on $machine, $(date -u +%Y-%m-%d), by \`scripts/update-tables.sh\`." > out/validate/measured.txt
else
  [[ -f out/validate/tables.md && -f out/validate/measured.txt ]] ||
    { echo "update-tables.sh: --rows needs a whole accuracy run first (--only accuracy)" >&2; exit 1; }
  # shellcheck disable=SC2086  # run names are words
  build/app/droplab validate $rows --out out/validate > out/validate/rows.md ||
    echo "update-tables.sh: some validation runs failed; their rows say how" >&2
  # Each of the two tables (quantities, then timings) begins at a "| run |" header; a run's rows
  # in rows.md take the place of its rows in tables.md, a run new to it goes at its table's end.
  awk -F'|' '
    function trim(x) { gsub(/^ +| +$/, "", x); return x }
    function flush() { for (k = 1; k <= count[t]; ++k) if (!done[t, order[t, k]]) printf "%s", fresh[t, order[t, k]] }
    FNR == NR {
      if ($0 ~ /^\| run \|/) ++t
      else if (t && $0 ~ /^\| / && $0 !~ /^\| ---/) {
        r = trim($2); if (!((t, r) in fresh)) order[t, ++count[t]] = r
        fresh[t, r] = fresh[t, r] $0 "\n"
      }
      next
    }
    FNR == 1 { t = 0 }
    /^\| run \|/ { if (t) flush(); ++t; print; next }
    t && /^\| / && !/^\| ---/ {
      r = trim($2)
      if ((t, r) in fresh) { if (!done[t, r]) printf "%s", fresh[t, r]; done[t, r] = 1; next }
    }
    t && !/^\|/ { flush(); for (k = 1; k <= count[t]; ++k) done[t, order[t, k]] = 1 }
    { print }
    END { flush() }' out/validate/rows.md out/validate/tables.md > out/validate/tables.md.new
  # Rows of runs the validation files no longer declare (a variant taken out or renamed) go.
  known=$(build/app/droplab validate --list | awk -F' [|] ' 'NR > 2 { sub(/^[|] /, "", $1); printf "%s ", $1 }')
  awk -F'|' -v known="$known" '
    BEGIN { n = split(known, w, " "); for (k = 1; k <= n; ++k) listed[w[k]] = 1 }
    function trim(x) { gsub(/^ +| +$/, "", x); return x }
    /^\| run \|/ { t = 1; print; next }
    t && /^\| / && !/^\| ---/ && !(trim($2) in listed) { next }
    { print }' out/validate/tables.md.new > out/validate/tables.md
  rm out/validate/tables.md.new
  awk -v rows="$rows" -v known="$known" -v today="$(date -u +%Y-%m-%d)" '
    # The line says when each row was last made: "Measured on MACHINE, DATE", then "; the rows
    # of RUN... on DATE" by date, each run once, at the date it was last made.
    BEGIN { n = split(known, kw, " "); for (k = 1; k <= n; ++k) listed[kw[k]] = 1 }
    { line = line $0 }
    END {
      sub(/[;,] by `scripts.*$/, "", line)
      n = split(line, seg, "; the rows of ")
      for (k = 2; k <= n; ++k) {
        m = split(seg[k], w, " ")
        for (i = 1; i <= m - 2; ++i) {
          if (!(w[i] in listed)) continue
          if (!(w[i] in date)) order[++count] = w[i]
          date[w[i]] = w[m]
        }
      }
      m = split(rows, w, " ")
      for (i = 1; i <= m; ++i) { if (!(w[i] in date)) order[++count] = w[i]; date[w[i]] = today }
      out = seg[1]
      for (done = 0; done < count;) {
        d = ""
        for (i = 1; i <= count; ++i) if (!(order[i] in used) && (d == "" || date[order[i]] < d)) d = date[order[i]]
        list = ""
        for (i = 1; i <= count; ++i)
          if (!(order[i] in used) && date[order[i]] == d) { list = list " " order[i]; used[order[i]] = 1; ++done }
        out = out "; the rows of" list " on " d
      }
      print out "; by `scripts/update-tables.sh`."
    }
  ' out/validate/measured.txt > out/validate/measured.txt.new
  mv out/validate/measured.txt.new out/validate/measured.txt
fi
{
  cat out/validate/measured.txt
  echo
  cat out/validate/tables.md
} | replace README.md accuracy
fi

# From the accuracy table's runs (out/validate/tables.md): each quantity at each resolution and
# the observed order between successive halvings of dx, log2(|error at dx| / |error at dx/2|).
if want convergence; then
[[ -f out/validate/tables.md ]] ||
  { echo "update-tables.sh: convergence needs out/validate/tables.md: run --only accuracy first" >&2; exit 1; }
{
  echo "Made by \`scripts/update-tables.sh\` from the accuracy table's runs."
  echo
  echo "| quantity | run | dx (um) | measured | error | observed order |"
  echo "| --- | --- | --- | --- | --- | --- |"
  awk -F'|' '
    function trim(x) { gsub(/^ +| +$/, "", x); return x }
    FNR == NR {
      if (NF < 6) next
      run = trim($2); q = trim($3); sub(/ \(.*/, "", q)
      measured[run, q] = trim($4); e = trim($6); error[run, q] = e
      sub(/ .*/, "", e); value[run, q] = e + 0
      next
    }
    {
      # label ; runs ; dx list ; quantity
      split($0, g, ";"); n = split(g[2], runs, " "); split(g[3], dxs, " "); q = g[4]
      for (k = 1; k <= n; ++k) {
        r = runs[k]
        if (!((r, q) in measured)) continue
        order = ""
        if (k > 1 && ((runs[k - 1], q) in value) && value[r, q] != 0 && value[runs[k - 1], q] != 0)
          order = sprintf("%.1f", log((value[runs[k - 1], q] < 0 ? -1 : 1) * value[runs[k - 1], q] / \
                                      ((value[r, q] < 0 ? -1 : 1) * value[r, q])) / log(2))
        printf "| %s | %s | %s | %s | %s | %s |\n", (k == 1 ? g[1] : ""), r, dxs[k], measured[r, q], error[r, q], order
      }
    }' out/validate/tables.md - <<'GROUPS'
Laplace jump, 12-spacing drop (Pa);laplace_12 laplace_12_half_dx laplace_12_quarter_dx;5 2.5 1.25;pressure_jump
Laplace jump, stress force (Pa);laplace_12_stress laplace_12_half_dx_stress;5 2.5;pressure_jump
n = 2 period (ms);oscillation_12 oscillation_12_half_dx;5 2.5;period
n = 2 period, stress force (ms);oscillation_12_stress oscillation_12_half_dx_stress;5 2.5;period
n = 2 decay rate (1/s);oscillation_12 oscillation_12_half_dx;5 2.5;decay_rate
n = 2 decay rate, stress force (1/s);oscillation_12_stress oscillation_12_half_dx_stress;5 2.5;decay_rate
spurious currents, largest speed (m/s);currents_12 currents_12_half_dx currents_12_quarter_dx;5 2.5 1.25;max_speed
spurious currents, largest speed, stress force (m/s);currents_12_stress currents_12_half_dx_stress;5 2.5;max_speed
spurious currents, mean speed (m/s);currents_12 currents_12_half_dx currents_12_quarter_dx;5 2.5 1.25;mean_speed
spurious currents, mean speed, stress force (m/s);currents_12_stress currents_12_half_dx_stress;5 2.5;mean_speed
30 degree drop, contact length (mm);wetting_30 wetting_30_fine;5 2.5;contact_length
30 degree drop, angle (deg);wetting_30 wetting_30_fine;5 2.5;angle_left
60 degree drop, contact length (mm);wetting_60 wetting_60_fine;5 2.5;contact_length
60 degree drop, angle (deg);wetting_60 wetting_60_fine;5 2.5;angle_left
90 degree drop, contact length (mm);wetting_90 wetting_90_fine;5 2.5;contact_length
90 degree drop, angle (deg);wetting_90 wetting_90_fine;5 2.5;angle_left
120 degree drop, contact length (mm);wetting_120 wetting_120_fine;5 2.5;contact_length
120 degree drop, angle (deg);wetting_120 wetting_120_fine;5 2.5;angle_left
150 degree drop, contact length (mm);wetting_150 wetting_150_fine;5 2.5;contact_length
150 degree drop, angle (deg);wetting_150 wetting_150_fine;5 2.5;angle_left
60 degree drop on the ceiling, contact length (mm);wetting_60_ceiling wetting_60_ceiling_fine;5 2.5;contact_length
60 degree drop on the left wall, contact length (mm);wetting_60_left_wall wetting_60_left_wall_fine;5 2.5;contact_length
30 degree tank, wall rise (mm);tank_30 tank_30_fine;62.5 31.25;rise_left
60 degree tank, wall rise (mm);tank_60 tank_60_fine;62.5 31.25;rise_left
120 degree tank, wall rise (mm);tank_120 tank_120_fine;62.5 31.25;rise_left
30 degree drop, contact length, stress force (mm);wetting_30_stress wetting_30_fine_stress;5 2.5;contact_length
30 degree drop, angle, stress force (deg);wetting_30_stress wetting_30_fine_stress;5 2.5;angle_left
60 degree drop, contact length, stress force (mm);wetting_60_stress wetting_60_fine_stress;5 2.5;contact_length
60 degree drop, angle, stress force (deg);wetting_60_stress wetting_60_fine_stress;5 2.5;angle_left
90 degree drop, contact length, stress force (mm);wetting_90_stress wetting_90_fine_stress;5 2.5;contact_length
90 degree drop, angle, stress force (deg);wetting_90_stress wetting_90_fine_stress;5 2.5;angle_left
120 degree drop, contact length, stress force (mm);wetting_120_stress wetting_120_fine_stress;5 2.5;contact_length
120 degree drop, angle, stress force (deg);wetting_120_stress wetting_120_fine_stress;5 2.5;angle_left
150 degree drop, contact length, stress force (mm);wetting_150_stress wetting_150_fine_stress;5 2.5;contact_length
150 degree drop, angle, stress force (deg);wetting_150_stress wetting_150_fine_stress;5 2.5;angle_left
60 degree drop on the ceiling, contact length, stress force (mm);wetting_60_ceiling_stress wetting_60_ceiling_fine_stress;5 2.5;contact_length
60 degree drop on the left wall, contact length, stress force (mm);wetting_60_left_wall_stress wetting_60_left_wall_fine_stress;5 2.5;contact_length
30 degree tank, wall rise, stress force (mm);tank_30_stress tank_30_fine_stress;62.5 31.25;rise_left
60 degree tank, wall rise, stress force (mm);tank_60_stress tank_60_fine_stress;62.5 31.25;rise_left
120 degree tank, wall rise, stress force (mm);tank_120_stress tank_120_fine_stress;62.5 31.25;rise_left
advancing stop at 70 degrees, contact length (mm);hysteresis_advancing hysteresis_advancing_fine;5 2.5;contact_length
receding stop at 100 degrees, contact length (mm);hysteresis_receding hysteresis_receding_fine;5 2.5;contact_length
pinned drop, contact drift (mm);hysteresis_pinned hysteresis_pinned_fine;5 2.5;contact_drift
incline at 0.8 g*, contact drift (mm);incline_0.8 incline_0.8_fine;5 2.5;contact_drift
incline at 1.25 g*, contact drift (mm);incline_1.25 incline_1.25_fine;5 2.5;contact_drift
advancing stop at 70 degrees, contact length, stress force (mm);hysteresis_advancing_stress hysteresis_advancing_fine_stress;5 2.5;contact_length
receding stop at 100 degrees, contact length, stress force (mm);hysteresis_receding_stress hysteresis_receding_fine_stress;5 2.5;contact_length
pinned drop, contact drift, stress force (mm);hysteresis_pinned_stress hysteresis_pinned_fine_stress;5 2.5;contact_drift
incline at 0.8 g*, contact drift, stress force (mm);incline_0.8_stress incline_0.8_fine_stress;5 2.5;contact_drift
incline at 1.25 g*, contact drift, stress force (mm);incline_1.25_stress incline_1.25_fine_stress;5 2.5;contact_drift
30 degree drop, contact length, contact-line force (mm);wetting_30_force wetting_30_fine_force;5 2.5;contact_length
30 degree drop, angle, contact-line force (deg);wetting_30_force wetting_30_fine_force;5 2.5;angle_left
60 degree drop, contact length, contact-line force (mm);wetting_60_force wetting_60_fine_force;5 2.5;contact_length
60 degree drop, angle, contact-line force (deg);wetting_60_force wetting_60_fine_force;5 2.5;angle_left
90 degree drop, contact length, contact-line force (mm);wetting_90_force wetting_90_fine_force;5 2.5;contact_length
90 degree drop, angle, contact-line force (deg);wetting_90_force wetting_90_fine_force;5 2.5;angle_left
120 degree drop, contact length, contact-line force (mm);wetting_120_force wetting_120_fine_force;5 2.5;contact_length
120 degree drop, angle, contact-line force (deg);wetting_120_force wetting_120_fine_force;5 2.5;angle_left
150 degree drop, contact length, contact-line force (mm);wetting_150_force wetting_150_fine_force;5 2.5;contact_length
150 degree drop, angle, contact-line force (deg);wetting_150_force wetting_150_fine_force;5 2.5;angle_left
GROUPS
} | replace README.md convergence
# The undamped drops' contact length against interFoam's (../shared/reference/vof, README there).
vof=../shared/reference/vof
if [[ -f $vof/drop_t60_n102.csv && -f out/validate/wetting_60_undamped/series.csv ]]; then
  build/app/droplab plot assets/images/spreading.png \
    --curve "DropLab 60 deg=out/validate/wetting_60_undamped/series.csv:t:contact_length" \
    --curve "DropLab 120 deg=out/validate/wetting_120_undamped/series.csv:t:contact_length" \
    --dashed "interFoam 60 deg=$vof/drop_t60_n102.csv:t_s:contact_length_m" \
    --dashed "interFoam 120 deg=$vof/drop_t120_n102.csv:t_s:contact_length_m" \
    --x-scale 1e3 --y-scale 1e3 --x-label "t (ms)" --y-label "contact length (mm)" \
    --title "Undamped drops on the floor at dx = 5 um: DropLab against interFoam"
else
  echo "update-tables.sh: no $vof or undamped runs; assets/images/spreading.png left as it was" >&2
fi
fi

# Contact-angle hysteresis: the 2D Furmidge threshold on an incline and the shear drive's
# critical peak speed, each bracketed by bisection (README, "Contact-angle hysteresis").
if want hysteresis; then
h=out/hysteresis
rm -rf "$h" && mkdir -p "$h"
build/app/droplab run cases/wetting.toml --set damping.rate=1e4 "${angle[@]}" --out "$h/floor_60" \
  --quiet > /dev/null
oil=$(sed -n 's/.*"oil": \([0-9]*\).*/\1/p' "$h/floor_60/summary.json")
g_star=$(awk -v n="$oil" 'BEGIN { pi = atan2(0, -1); c = pi / 180
  printf "%.6g", 0.050475 * (cos(40 * c) - cos(70 * c)) / (181 * n * 25e-12) }')
ratio_of() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.3f", a / b }'; }
low=$(awk -v g="$g_star" 'BEGIN { printf "%.6g", 0.8 * g }')
high=$(awk -v g="$g_star" 'BEGIN { printf "%.6g", 2 * g }')
build/app/droplab run cases/wetting.toml --set damping.rate=1e4 "${force[@]}" \
  --out "$h/floor_60_force" --quiet > /dev/null
build/app/droplab run cases/shear_hysteresis.toml --set time.end=0.265e-3 "${angle[@]}" \
  --out "$h/shear_start" --quiet > /dev/null
build/app/droplab run cases/shear_hysteresis.toml --set time.end=0.265e-3 "${force[@]}" \
  --out "$h/shear_start_force" --quiet > /dev/null
# bisect NAME ARG...: scripts/bisect-threshold.sh ARG... into $h/NAME, its lines also in
# $h/NAME.txt; sets lo and hi (the bracket) and seconds (the bisection's wall time).
bisect() {
  local name=$1 t0
  shift
  t0=$(date +%s)
  scripts/bisect-threshold.sh "$h/$name" "$@" | tee "$h/$name.txt"
  seconds=$(( $(date +%s) - t0 ))
  read -r _ lo hi < <(grep '^bracket' "$h/$name.txt")
}
bisect incline cases/incline.toml gravity.x "$low" "$high" 1.05 "$h/floor_60/state.csv" 1e-3 \
  "${angle[@]}"
g_lo=$lo g_hi=$hi incline_s=$seconds
bisect incline_force cases/incline.toml gravity.x "$(awk -v g="$g_star" 'BEGIN { printf "%.6g", 0.9 * g }')" \
  "$(awk -v g="$g_star" 'BEGIN { printf "%.6g", 1.1 * g }')" 1.05 "$h/floor_60_force/state.csv" \
  2e-3 "${force[@]}" --set damping.until=0.6e-3
gf_lo=$lo gf_hi=$hi incline_force_s=$seconds
# The shear drive's trials run 1.4 ms, long enough for the flow to reach the drop and for the
# drop to stop or slide on (README, Contact lines); the formula is the lubrication estimate.
u_star=$(scripts/shear-drag-estimate.py cases/shear_hysteresis.toml | sed -n 's/^U\* = \([0-9.]*\) m\/s.*/\1/p')
bisect shear cases/shear_hysteresis.toml events.0.peak_speed 0.3 1.32 1.1 "$h/shear_start/state.csv" 1.4e-3 \
  "${angle[@]}"
v_lo=$lo v_hi=$hi shear_s=$seconds
bisect shear_force cases/shear_hysteresis.toml events.0.peak_speed 0.6 1.32 1.1 \
  "$h/shear_start_force/state.csv" 1.4e-3 "${force[@]}"
vf_lo=$lo vf_hi=$hi shear_force_s=$seconds
{
  echo "Measured on $machine, $(date -u +%Y-%m-%d), by \`scripts/update-tables.sh\`"
  echo "(\`scripts/bisect-threshold.sh\`: each trial restarts the settled drop with one value and"
  echo "counts as sliding when both contact points moved more than half a spacing over its last"
  echo "40 %). The shear drive's formula is the lubrication estimate of"
  echo "\`scripts/shear-drag-estimate.py\` (README, Contact lines)."
  echo
  echo "| threshold | model | formula | bracket (sliding above) | bracket / formula | trials | wall time (s) |"
  echo "| --- | --- | --- | --- | --- | --- | --- |"
  echo "| incline, \`cases/incline.toml\`, window [40, 70] deg, 1 ms a trial: gravity.x (m/s^2) | angle | $g_star | $g_lo to $g_hi | $(ratio_of "$g_lo" "$g_star") to $(ratio_of "$g_hi" "$g_star") | $(grep -c ' = ' "$h/incline.txt") | $incline_s |"
  echo "| incline, window [40, 70] deg, 2 ms a trial, undamped: gravity.x (m/s^2) | force | $g_star | $gf_lo to $gf_hi | $(ratio_of "$gf_lo" "$g_star") to $(ratio_of "$gf_hi" "$g_star") | $(grep -c ' = ' "$h/incline_force.txt") | $incline_force_s |"
  echo "| shear drive, \`cases/shear_hysteresis.toml\`, window [50, 70] deg, from 0.265 ms, 1.4 ms a trial: peak speed (m/s) | angle | $u_star | $v_lo to $v_hi | $(ratio_of "$v_lo" "$u_star") to $(ratio_of "$v_hi" "$u_star") | $(grep -c ' = ' "$h/shear.txt") | $shear_s |"
  echo "| shear drive, the same | force | $u_star | $vf_lo to $vf_hi | $(ratio_of "$vf_lo" "$u_star") to $(ratio_of "$vf_hi" "$u_star") | $(grep -c ' = ' "$h/shear_force.txt") | $shear_force_s |"
  echo
  echo "The trials, as the script printed them (in the table's order):"
  echo
  echo '```'
  cat "$h/incline.txt" "$h/incline_force.txt" "$h/shear.txt" "$h/shear_force.txt"
  echo '```'
} | replace README.md hysteresis
fi

if want speed; then
{
  echo "Measured on $machine, $(date -u +%Y-%m-%d), by \`scripts/update-tables.sh\`"
  echo "(\`build/bench/droplab_bench\`: the wetting case, all physics on, 2 s of steps per row,"
  echo "three times; the fastest of the three, as the speed of this machine drifts; on AVX2 and"
  echo "on the baseline x86-64 instructions, engine/simd.h, which give the same bytes)."
  echo
  echo "| particles | threads | instructions | ms per step | particle-steps/s |"
  echo "| --- | --- | --- | --- | --- |"
  build/bench/droplab_bench --benchmark_format=csv --benchmark_repetitions=3 2>/dev/null |
    awk -F, 'NR > 1 && $1 ~ /WettingStep/ && $1 !~ /_(mean|median|stddev|cv)"?$/ {
      # columns: name,iterations,real_time,cpu_time,time_unit,bytes,items,label,error_occurred,error_message,particle_steps_per_second,particles,threads,vector_avx2
      key = $12 " " $13 " " $14
      if (!(key in best)) order[++n] = key
      if (!(key in best) || $3 < best[key]) { best[key] = $3; rate[key] = $11 }
    }
    END {
      for (k = 1; k <= n; ++k) {
        split(order[k], f, " ")
        printf "| %d | %d | %s | %.2f | %.3g |\n", f[1], f[2], f[3] ? "avx2" : "baseline", best[order[k]], rate[order[k]]
      }
    }'
} | replace README.md speed
fi

if want profile; then
{
  echo "Measured on $machine, $(date -u +%Y-%m-%d), by \`scripts/update-tables.sh\`: each paper case"
  echo "run to its \`time.end\` with \`droplab run --profile\` on 2 threads; microseconds of wall time"
  echo "per step in each stage (\`engine/solver.h\`), and its share of the run."
  echo
  echo "| stage | tank | wetting | shear |"
  echo "| --- | --- | --- | --- |"
  for c in tank wetting shear; do
    build/app/droplab run "cases/$c.toml" --quiet --profile --threads 2 --out "out/profile/$c" 2>/dev/null
  done
  for c in tank wetting shear; do
    awk -v c="$c" '
      /"steps":/ { gsub(/[^0-9]/, ""); steps = $0 }
      /"profile_seconds"/ { on = 1; next }
      on && /}/ { on = 0 }
      on { line = $0; sub(/^ *"/, "", line); name = line; sub(/".*/, "", name)
           value = line; sub(/.*: */, "", value); sub(/,$/, "", value)
           print c "\t" name "\t" value "\t" steps }' "out/profile/$c/summary.json"
  done | awk -F'\t' '
    { s[$1, $2] = $3; total[$1] += $3; steps[$1] = $4; if (!($2 in seen)) { seen[$2] = 1; order[++n] = $2 } }
    END {
      for (k = 1; k <= n; ++k) {
        row = "| " order[k]
        split("tank wetting shear", cs, " ")
        for (m = 1; m <= 3; ++m)
          row = row sprintf(" | %.0f (%.0f %%)", 1e6 * s[cs[m], order[k]] / steps[cs[m]],
                            100 * s[cs[m], order[k]] / total[cs[m]])
        print row " |"
      }
      row = "| all"
      for (m = 1; m <= 3; ++m) row = row sprintf(" | %.0f", 1e6 * total[cs[m]] / steps[cs[m]])
      print row " |"
    }'
} | replace README.md profile
fi

if want time_to_answer; then
  base=07953e6
  if [[ ! -x out/speed-base/build/app/droplab ]]; then
    rm -rf out/speed-base
    git worktree prune
    git worktree add --detach out/speed-base/src "$base" >/dev/null
    cmake -S out/speed-base/src -B out/speed-base/build -DCMAKE_BUILD_TYPE=Release >/dev/null
    cmake --build out/speed-base/build -j "$(nproc)" --target droplab >/dev/null
  fi
  answer() {  # answer BINARY CASES-DIR NAME THREADS [--set K=V]...: wall seconds of the whole command
    local bin=$1 cases=$2 name=$3 threads=$4 t0 t1
    shift 4
    local -a run
    case $name in
      wetting) run=("$cases/wetting.toml" --set time.end=2e-3) ;;
      tank) run=("$cases/tank.toml" --set walls.left.contact_angle=60 --set walls.right.contact_angle=60
                 --set walls.top.contact_angle=90 --set walls.bottom.contact_angle=90
                 --set damping.rate=250 --set time.end=60e-3 --set time.output_interval=1e-3) ;;
      shear) run=("$cases/shear.toml") ;;
    esac
    t0=$(date +%s.%N)
    "$bin" run "${run[@]}" "$@" --quiet --threads "$threads" --out "out/time_to_answer/$name" >/dev/null
    t1=$(date +%s.%N)
    awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", b - a }'
  }
  {
    echo "Measured on $machine, $(date -u +%Y-%m-%d), by \`scripts/update-tables.sh\`: wall seconds of"
    echo "the whole \`droplab run\`, by this commit and by $base (the commit before the speed work,"
    echo "issue 14), one after the other. Before is the angle model, the default then; now, the"
    echo "defaults (the force model with impermeable walls) and the paper's model as before"
    echo "(\`surface.contact_model = \"angle\"\`, \`walls.impermeable = false\`)."
    echo
    echo "| run | simulated | before, 1 thread | now, 1 thread | now, angle model, 1 thread | before, 2 threads | now, 2 threads | now, angle model, 2 threads |"
    echo "| --- | --- | --- | --- | --- | --- | --- | --- |"
    for name in wetting tank shear; do
      case $name in
        wetting) label="wetting, undamped (\`--set time.end=2e-3\`)"; span="2 ms" ;;
        tank) label="tank at 60 degrees, damped (the validation run tank_60)"; span="60 ms" ;;
        shear) label="shear (\`cases/shear.toml\`)"; span="0.34 ms" ;;
      esac
      row="| $label | $span"
      for threads in 1 2; do
        row="$row | $(answer out/speed-base/build/app/droplab out/speed-base/src/cases "$name" "$threads")"
        row="$row | $(answer build/app/droplab cases "$name" "$threads")"
        row="$row | $(answer build/app/droplab cases "$name" "$threads" "${angle[@]}")"
      done
      echo "$row |"
    done
  } | replace README.md time_to_answer
fi

if want render_speed; then
{
  echo "Measured on $machine, $(date -u +%Y-%m-%d), by \`scripts/update-tables.sh\`"
  echo "(\`build/bench/droplab_render_bench\`: a snapshot of each paper case after 20 steps, phase"
  echo "colours, interface line and caption, in the particle and the smooth style; encoding is"
  echo "H.264 through libx264, ultrafast)."
  echo
  echo "| case | particles | frame | style | render only (frames/s) | render and encode (frames/s) |"
  echo "| --- | --- | --- | --- | --- | --- |"
  build/bench/droplab_render_bench --benchmark_format=csv 2>/dev/null |
    awk -F, 'NR > 1 && $1 ~ /RenderFrame/ {
      # columns: name,iterations,real_time,cpu_time,time_unit,bytes,items,label,error_occurred,error_message,frames_per_second,particles
      split($1, a, "/"); sub("case:", "", a[2]); sub("width:", "", a[3]); sub("encode:", "", a[4]);
      sub("smooth:", "", a[5]);
      name[0] = "tank"; name[1] = "wetting"; name[2] = "shear";
      key = a[2] "/" a[3] "/" a[5]; fps[key, a[4]] = $11; parts[key] = $12
      if (!(key in seen)) { seen[key] = 1; order[++n] = key }
    }
    END {
      for (k = 1; k <= n; ++k) {
        split(order[k], b, "/");
        printf "| %s | %d | %sx%s | %s | %.1f | %.1f |\n", name[b[1]], parts[order[k]], b[2],
               b[2] == 1280 ? 720 : 1080, b[3] ? "smooth" : "particles", fps[order[k], 0],
               fps[order[k], 1]
      }
    }'
} | replace README.md render_speed
fi

if want recording; then
{
  echo "Measured on $machine, $(date -u +%Y-%m-%d), by \`scripts/update-tables.sh\`: each paper case"
  echo "run bare (\`droplab run\`) and recorded (\`droplab record\`, 1280x720 MP4, phase colours,"
  echo "interface and caption, a frame every \`time.output_interval\`) in the particle and the"
  echo "smooth style, 2 threads, one after the other."
  echo
  echo "| case | simulated (ms) | frames | bare run (s) | particles (s) | ratio | smooth (s) | ratio |"
  echo "| --- | --- | --- | --- | --- | --- | --- | --- |"
  for c in tank wetting shear; do
    t0=$(date +%s.%N)
    build/app/droplab run "cases/$c.toml" --quiet --out "out/overhead/$c"
    t1=$(date +%s.%N)
    frames=$(build/app/droplab record "cases/$c.toml" --overlay interface,caption \
      --mp4 "out/overhead/$c.mp4" 2>&1 | sed -n 's/.*: \([0-9]*\) frames$/\1/p')
    t2=$(date +%s.%N)
    build/app/droplab record "cases/$c.toml" --overlay interface,caption --style smooth \
      --mp4 "out/overhead/${c}_smooth.mp4" > /dev/null 2>&1
    t3=$(date +%s.%N)
    end=$(sed -n 's/^end = //p' "cases/$c.toml")
    awk -v c="$c" -v e="$end" -v f="$frames" -v a="$t0" -v b="$t1" -v d="$t2" -v g="$t3" 'BEGIN {
      printf "| %s | %.3g | %s | %.1f | %.1f | %.2f | %.1f | %.2f |\n", c, e * 1e3, f, b - a, d - b,
        (d - b) / (b - a), g - d, (g - d) / (b - a) }'
  done
} | replace README.md recording
fi
if want window; then
{
  echo "Measured on $machine, $(date -u +%Y-%m-%d), by \`scripts/update-tables.sh\`: \`droplab gui"
  echo "cases/wetting.toml --play\` in a 1280x720 window under Xvfb, 15 s of the engine running free"
  echo "beside it (\`time.end\` set past them), each style three times interleaved and the run with"
  echo "the most steps shown; frames and steps over the whole 15 s, start-up included."
  echo
  echo "| style | frames/s | engine steps/s |"
  echo "| --- | --- | --- |"
  # A window that does not come up (Xvfb sometimes fails to start when the last one has only
  # just gone) is tried again, up to three times, so that no style's row goes missing.
  for k in 1 2 3; do
    for style in particles smooth; do
      for try in 1 2 3; do
        line=$(xvfb-run -a -s "-screen 0 1280x800x24" timeout -s INT 15 build/app/droplab gui \
          cases/wetting.toml --play --style "$style" --set time.end=1 2>&1 |
          sed -n "s/.*: \([0-9.]*\) frames\/s, \([0-9]*\) steps\/s$/$style \1 \2/p" || true)
        [[ -n $line ]] && { echo "$line"; break; }
        echo "update-tables.sh: the $style window gave no figures (try $try of 3)" >&2
      done
    done
  done | sort -k1,1 -k3,3gr | awk '!seen[$1]++ { printf "| %s | %.1f | %d |\n", $1, $2, $3 }'
} | replace README.md window
fi
# This machine's speed drifts by 20 % from minute to minute, so the three runs are interleaved
# and repeated, and each row is the fastest of its repeats.
session_speed_row() {  # session_speed_row LABEL: the fastest of the "steps wall engine" lines on stdin
  sort -k2,2g | head -n1 |
    awk -v l="$1" '{ printf "| %s | %d | %.1f | %.0f | %.1f |\n", l, $1, $2, $1 / $2, $3 }'
}
if want session_speed; then
  repeats=3
  rm -rf out/session_speed && mkdir -p out/session_speed
  for k in $(seq "$repeats"); do
    build/app/droplab run cases/wetting.toml --quiet --out out/session_speed/run
    sed -n 's/.*"steps": \([0-9]*\).*/\1/p; s/.*"wall_time": \([0-9.]*\).*/\1/p' \
      out/session_speed/run/summary.json | paste - - | awk '{ print $1, $2, $2 }' >> out/session_speed/run.txt
    for s in bench/wetting.session cases/sessions/teaching.session; do
      build/app/droplab session "$s" --out out/session_speed 2>&1 |
        sed -n 's/^session: [0-9]* frames, \([0-9]*\) steps in \([0-9.]*\) s: [0-9.]* steps\/s; engine stepping \([0-9.]*\) s$/\1 \2 \3/p' \
        >> "out/session_speed/$(basename "$s").txt"
    done
  done
  {
    echo "Measured on $machine, $(date -u +%Y-%m-%d), by \`scripts/update-tables.sh\`: the wetting case"
    echo "(0.6 ms) run bare, then as a session with the panels drawn into every 1280x720 frame"
    echo "(\`bench/wetting.session\`), then the teaching demo, which also drags the contact angle and"
    echo "records an MP4; the three interleaved, $repeats times, and the fastest of each shown. Sessions"
    echo "run in lock-step: the engine waits while a frame is drawn."
    echo
    echo "| run | steps | wall (s) | steps/s | engine stepping (s) |"
    echo "| --- | --- | --- | --- | --- |"
    session_speed_row "droplab run" < out/session_speed/run.txt
    session_speed_row "droplab session bench/wetting.session" < out/session_speed/wetting.session.txt
    session_speed_row "droplab session cases/sessions/teaching.session" < out/session_speed/teaching.session.txt
  } | replace README.md session_speed
fi
# The paper's sweeps (cases/studies/): the figures to assets/images/studies/, and how long each
# sweep took with --jobs 2, with its largest error against the analytic answers.
if want studies; then
  rm -rf out/studies && mkdir -p out/studies assets/images/studies
  study_row() {  # study_row NAME QUANTITY SECONDS: runs, wall time, the worst error in %
    awk -F, -v q="$2" -v name="$1" -v secs="$3" '
      NR == 1 { for (k = 1; k <= NF; ++k) { if ($k == q) m = k; if ($k == q "_reference") r = k;
                                              if ($k == "status") st = k } next }
      { ++runs; done += $st == "done"
        if ($r != 0) { e = 100 * ($m - $r) / ($r < 0 ? -$r : $r); if (e < 0) e = -e
                       if (e > worst) { worst = e; at = $1 } } }
      END { printf "| `cases/studies/%s.sh` | %d (%d done) | %s | %.1f %% (at %s deg) |\n",
                   name, runs, done, secs, worst, at }' "out/studies/$1/sweep.csv"
  }
  t0=$(date +%s); JOBS=2 cases/studies/tank_angles.sh out/studies/tank_angles > /dev/null
  tank_s=$(( $(date +%s) - t0 ))
  t0=$(date +%s); JOBS=2 cases/studies/drop_angles.sh out/studies/drop_angles > /dev/null
  drop_s=$(( $(date +%s) - t0 ))
  cp out/studies/tank_angles/plots/rise_left_vs_surface.contact_angle.png assets/images/studies/tank_rise.png
  cp out/studies/tank_angles/plots/rise_left_vs_time.png assets/images/studies/tank_rise_time.png
  cp out/studies/drop_angles/plots/contact_length_vs_time.png assets/images/studies/drop_contact_length_time.png
  cp out/studies/drop_angles/plots/contact_length_vs_surface.contact_angle.png assets/images/studies/drop_contact_length.png
  cp out/studies/drop_angles/plots/angle_left_vs_surface.contact_angle.png assets/images/studies/drop_angle.png
  {
    echo "Measured on $machine, $(date -u +%Y-%m-%d), by \`scripts/update-tables.sh\`, each"
    echo "sweep with \`--jobs 2\` (two runs at a time, one thread each)."
    echo
    echo "| study | runs | wall time (s) | largest error against the analytic answer |"
    echo "| --- | --- | --- | --- |"
    study_row tank_angles rise_left "$tank_s"
    study_row drop_angles contact_length "$drop_s"
  } | replace README.md studies
fi
echo "tables updated" >&2
