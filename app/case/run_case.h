#pragma once
// A case run to its end with its output files (series.csv, summary.json, state.csv): what
// `droplab run` and `droplab validate` do, and what the physics tests call.
#include <string>
#include <vector>

#include "app/case/outputs.h"

namespace droplab {

struct RunOptions {
  std::string case_path;
  std::vector<std::string> overrides;
  std::string out_dir;  // default: out/<case name>
  int threads = 0;      // 0: OpenMP's default
  std::string restart;
  bool progress = true;  // progress, the closing line and the paths written; off: silent
  bool profile = false;  // the seconds of each solver stage, to summary.json and stderr
  bool vtk = false;      // VTK files at every output row (vtk_file.h), as output.vtk = true
};

// Exit codes: 0 done, 1 bad input (nothing written), 3 the run blew up, 130 interrupted.
// What summary.json and series.csv hold is also handed back where the pointers are given, and
// the message of a refusal, a failed write or a blow-up (printed as well) in `error_out`.
int RunCase(const RunOptions& options, RunSummary* summary_out = nullptr,
            Series* series_out = nullptr, std::string* error_out = nullptr);

}  // namespace droplab
