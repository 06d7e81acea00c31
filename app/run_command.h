#pragma once
// `droplab run CASE [--set KEY=VALUE]... [--out DIR] [--threads N] [--restart STATE]`
#include <string>
#include <vector>

namespace droplab {

struct RunOptions {
  std::string case_path;
  std::vector<std::string> overrides;
  std::string out_dir;  // default: out/<case name>
  int threads = 0;      // 0: OpenMP's default
  std::string restart;
  bool progress = true;
};

// Exit codes: 0 done, 1 bad input (nothing written), 3 the run blew up, 130 interrupted.
int RunCase(const RunOptions& options);

}  // namespace droplab
