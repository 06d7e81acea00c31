# Sourced by the sanitizer scripts: where reports go and what is suppressed.
# Reports are written to files (log_path) instead of stderr, so that a test that captures stderr
# cannot swallow one; sanitizer_reports prints them all, and the script fails if there is any.
# llvmpipe renders on the calling thread (LP_NUM_THREADS=0; the pixels do not change), and
# OpenMP runs one thread: neither library is
# instrumented, so their worker threads are kept out instead of suppressed.
reports_dir="$1"
rm -rf "$reports_dir"
mkdir -p "$reports_dir"
export LP_NUM_THREADS=0 OMP_NUM_THREADS=1
export DROPLAB_SOURCE_DIR="$PWD"
supp="$PWD/tests/sanitizers"
export TSAN_OPTIONS="halt_on_error=1 report_signal_unsafe=0 second_deadlock_stack=1 log_path=$reports_dir/tsan suppressions=$supp/tsan.supp"
export ASAN_OPTIONS="halt_on_error=1 detect_leaks=1 log_path=$reports_dir/asan"
export UBSAN_OPTIONS="halt_on_error=1 print_stacktrace=1 log_path=$reports_dir/ubsan"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp print_suppressions=0"

# Prints every report and returns non-zero if there was one.
sanitizer_reports() {
  local found=0 f
  for f in "$reports_dir"/*; do
    [ -e "$f" ] || continue
    found=1
    echo "==== sanitizer report: $f" >&2
    cat "$f" >&2
  done
  [ "$found" -eq 0 ] || { echo "sanitizers: reports above (from $reports_dir)" >&2; return 1; }
  echo "sanitizers: no reports" >&2
}
