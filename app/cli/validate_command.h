#pragma once
// `droplab validate`: runs the validation runs (app/case/validation_runs.h) and prints the
// accuracy and timing tables in Markdown.
#include <string>
#include <vector>

namespace droplab {

struct ValidateOptions {
  std::string cases = "cases", out = "out/validate";
  int threads = 0;
  std::vector<std::string> names;  // empty: every run
  // Applied after each run's own overrides: what a key does to the accuracy table.
  std::vector<std::string> overrides;
  bool list = false;  // print what each run is instead of running them
};

// 0 when every run ran (whatever its accuracy), else the exit code of the last that failed.
int Validate(const ValidateOptions& options);

}  // namespace droplab
