#!/usr/bin/env bash
# droplab sweep --slurm through a one-node Slurm on this machine (scripts/slurm-local.sh): three
# short runs submitted as a job array, waited for (the array leaving the queue, with a bound),
# collected with --collect, and each run the same bytes as the same `droplab run`. Where Slurm
# cannot start, this test fails and says so.
# Usage: slurm_sweep_test.sh DROPLAB SOURCE_DIR WORK_DIR
set -euo pipefail
droplab=$1 source=$2 work=$3/slurm_sweep
rm -rf "$work"
mkdir -p "$work"
trap '"$source"/scripts/slurm-local.sh stop "$work/cluster"' EXIT
if ! conf=$("$source"/scripts/slurm-local.sh start "$work/cluster"); then
  echo "FAIL: the one-node Slurm did not start (scripts/slurm-local.sh; its message is above)"
  exit 1
fi
export "$conf"

case=$source/cases/wetting.toml
out=$work/sweep
job=$("$droplab" sweep "$case" --set surface.contact_angle=60,90,120 --set time.end=2e-5 \
  --set time.output_interval=1e-5 --slurm --partition debug --time 00:10:00 --out "$out")
echo "submitted job $job"
grep -q -- '--array=0,1,2' "$out"/sweep.sbatch || { echo "FAIL: no array of three tasks"; exit 1; }

# The array is done when none of its tasks is queued or running.
for _ in $(seq 6000); do
  [ -z "$(squeue -h -j "$job" 2>/dev/null)" ] && break
  sleep 0.1
done
if [ -n "$(squeue -h -j "$job" 2>/dev/null)" ]; then
  echo "FAIL: the job array $job was still in the queue after 10 minutes"
  squeue
  exit 1
fi

"$droplab" sweep --collect "$out"
rows=$(grep -c ',done,' "$out"/sweep.csv || true)
if [ "$rows" -ne 3 ]; then
  echo "FAIL: $rows of 3 runs done; sweep.csv:"
  cat "$out"/sweep.csv
  cat "$out"/slurm/*.out 2>/dev/null || true
  exit 1
fi

"$droplab" run "$case" --set surface.contact_angle=90 --set time.end=2e-5 \
  --set time.output_interval=1e-5 --out "$work/alone" --quiet
run="$out/surface.contact_angle=90,time.end=2e-5,time.output_interval=1e-5"
cmp "$run/series.csv" "$work/alone/series.csv" || { echo "FAIL: series.csv differs"; exit 1; }
cmp "$run/state.csv" "$work/alone/state.csv" || { echo "FAIL: state.csv differs"; exit 1; }

# Submitted again, every run is done: nothing goes to the queue.
again=$("$droplab" sweep "$case" --set surface.contact_angle=60,90,120 --set time.end=2e-5 \
  --set time.output_interval=1e-5 --slurm --out "$out" 2>&1)
echo "$again" | grep -q "nothing submitted" || { echo "FAIL: submitted again: $again"; exit 1; }
echo "PASS: three runs through Slurm job $job, collected, same bytes as droplab run"
