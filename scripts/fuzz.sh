#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/) with clang in build-fuzz/ and runs each for SECONDS
# (default 30) from its seed corpus in fuzz/corpus/<target>/. New inputs go to
# build-fuzz/corpus/<target>/, never into the repository; a crash, leak, timeout or memory
# blow-up stops the script with the input that caused it (build-fuzz/crash-*, libFuzzer's
# names). Runs as many targets at a time as there are cores. Prints how many inputs each ran. Usage: scripts/fuzz.sh [SECONDS] [TARGET...]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-30}"
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(case_file session_script state_file png shell_words)
case "$seconds" in ''|*[!0-9]*) echo "fuzz.sh: SECONDS must be a whole number, got '$seconds'" >&2; exit 2 ;; esac
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DCMAKE_CXX_COMPILER=clang++ \
  -DDROPLAB_FUZZ=ON -DDROPLAB_TESTS=OFF -DDROPLAB_BENCH=OFF -DDROPLAB_PYTHON=OFF >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target "${targets[@]/#/fuzz_}"
export ASAN_OPTIONS="detect_leaks=1" UBSAN_OPTIONS="print_stacktrace=1"
# One target per core at a time: each has a core of its own for its SECONDS.
run_target() {
  local t=$1 log="build-fuzz/fuzz_$1.log"
  mkdir -p "build-fuzz/corpus/$t"
  # -timeout: an input of at most 4 KB that takes 10 s is a hang (they take microseconds to
  # milliseconds; the margin is for a machine busy with other work); -rss_limit_mb: one taking
  # 2 GB is a blow-up. 4 KB inputs cover every structure these files have.
  (cd build-fuzz && "./fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -max_len=4096 -print_final_stats=1 "corpus/$t" "../fuzz/corpus/$t") >"$log" 2>&1
}
report() {
  local t=$1 log="build-fuzz/fuzz_$1.log" runs
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  echo "fuzz: $t ran $runs inputs in $seconds s without a crash" >&2
}
failed=0
cores=$(nproc)
for ((first = 0; first < ${#targets[@]}; first += cores)); do
  batch=("${targets[@]:first:cores}")
  pids=()
  for t in "${batch[@]}"; do
    run_target "$t" &
    pids+=($!)
  done
  for k in "${!batch[@]}"; do
    t=${batch[$k]}
    if wait "${pids[$k]}"; then
      report "$t"
    else
      tail -n 60 "build-fuzz/fuzz_$t.log" >&2
      echo "fuzz.sh: $t failed; its log is build-fuzz/fuzz_$t.log" >&2
      failed=1
    fi
  done
  [ "$failed" -eq 0 ] || exit 1
done
