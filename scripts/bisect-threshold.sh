#!/usr/bin/env bash
# Brackets the force at which a pinned drop starts to move, by bisection on one key:
#   scripts/bisect-threshold.sh OUT CASE KEY LOW HIGH RATIO START_STATE SECONDS [--set K=V]...
# Each trial restarts CASE from START_STATE (a droplab state.csv) with KEY set, runs SECONDS of
# simulated time past the state's time, and counts as "moving" (sliding) when both contact
# points moved more than half a spacing over the trial's last 40 % (one alone is the drop
# spreading or leaning into a new shape); a trial that stops early (a blow-up) is judged on
# what it wrote, and its line says so. LOW must stay and HIGH must move (both
# are run first); halving in the logarithm stops when HIGH / LOW <= RATIO. Trials go to
# OUT/KEY=VALUE; prints one line per trial, then "bracket LOW HIGH".
set -euo pipefail
[[ $# -ge 8 ]] || { sed -n 2,10p "$0" >&2; exit 1; }
out=$1 case=$2 key=$3 lo=$4 hi=$5 ratio=$6 start=$7 seconds=$8
shift 8
bin=${DROPLAB:-build/app/droplab}
[[ -f $start ]] || { echo "bisect-threshold.sh: no start state $start" >&2; exit 1; }
t0=$(sed -n 's/^# time //p' "$start")
dx=$(grep -E '^dx *=' "$case" | sed 's/.*= *//')
end=$(awk -v a="$t0" -v b="$seconds" 'BEGIN { printf "%.9g", a + b }')

moves() {  # moves VALUE [--set K=V]...: runs the trial, prints its line, succeeds when it moved
  local v=$1 dir="$out/$key=$1"
  shift
  local stopped=""
  if ! "$bin" run "$case" --restart "$start" --set "$key=$v" --set "time.end=$end" "$@" \
    --out "$dir" --quiet > /dev/null; then
    [[ -s $dir/series.csv ]] || { echo "bisect-threshold.sh: the trial $dir wrote no series" >&2; exit 1; }
    stopped=" (the run stopped early: $dir/summary.json)"
  fi
  awk -F, -v from="$t0" -v span="$seconds" -v dx="$dx" -v key="$key" -v value="$v" \
      -v stopped="$stopped" '
    NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
    { t[NR] = $1; l[NR] = $col["contact_left"]; r[NR] = $col["contact_right"]; n = NR }
    END {
      for (k = 2; k <= n; ++k) if (t[k] >= from + 0.6 * span) { a = k; break }
      if (!a) {
        printf "%s = %s: the trial ended before its last 40 %%%s\n", key, value, stopped
        exit 2
      }
      dl = l[n] - l[a]; dr = r[n] - r[a]; if (dl < 0) dl = -dl; if (dr < 0) dr = -dr
      moved = (dl > 0.5 * dx && dr > 0.5 * dx)
      printf "%s = %s: contact points moved %.2f and %.2f spacings over the last 40 %%: %s%s\n",
             key, value, dl / dx, dr / dx, moved ? "moving" : "pinned", stopped
      exit moved ? 0 : 1
    }' "$dir/series.csv"
}

extra=("$@")
run() {  # succeeds when the trial moved; stops the bisection on a trial that cannot be judged
  local status=0
  moves "$1" ${extra[@]+"${extra[@]}"} || status=$?
  [[ $status -le 1 ]] || exit 1
  return $status
}
if run "$lo"; then echo "bisect-threshold.sh: $key = $lo already moves" >&2; exit 1; fi
if ! run "$hi"; then echo "bisect-threshold.sh: $key = $hi does not move" >&2; exit 1; fi
while awk -v a="$lo" -v b="$hi" -v r="$ratio" 'BEGIN { exit !(b / a > r) }'; do
  mid=$(awk -v a="$lo" -v b="$hi" 'BEGIN { printf "%.6g", sqrt(a * b) }')
  if run "$mid"; then hi=$mid; else lo=$mid; fi
done
echo "bracket $lo $hi"
