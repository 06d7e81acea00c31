#pragma once
// `droplab sweep` (README, "Studies"): a case run for every combination of the values given to
// some keys, each run in its own folder, N at a time on this machine or as a Slurm job array,
// and DIR/sweep.csv with one row a run.
#include <string>
#include <vector>

namespace droplab {

struct SweepOptions {
  std::string case_path;
  std::vector<std::string> sets;  // KEY=LIST
  int jobs = 1;
  std::string out;     // default: out/sweep-<case name>
  int threads = 0;     // per run; 0: the cores over --jobs here, 1 on Slurm
  bool slurm = false;  // submit a job array with sbatch instead of running here
  std::string partition, time_limit;
  std::string collect;  // --collect DIR: only build DIR/sweep.csv from what the runs wrote
};

// 0 when every run is done; 1 bad input (nothing run); 3 when a run blew up or failed;
// 130 when stopped by Ctrl-C (the runs done so far are kept, and skipped when started again).
int Sweep(const SweepOptions& options);

}  // namespace droplab
