#pragma once
// `droplab check`: loads and validates a case without running it and prints what the run would
// be: particles by phase and wall, the memory estimate and its limit, h, c0, the first time step
// and the limit that sets it, the steps to time.end, the rows of series.csv, and with --time an
// estimated run time from a few timed steps. Exit 0 for a valid case, 1 for an invalid one (the
// same messages as `run`).
#include <string>
#include <vector>

namespace droplab {

struct CheckOptions {
  std::string case_path;
  std::vector<std::string> overrides;
  bool time = false;
  int threads = 0;
};

int Check(const CheckOptions& options);

}  // namespace droplab
