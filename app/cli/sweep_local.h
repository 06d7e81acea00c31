#pragma once
// `droplab sweep` on this machine: the runs not done yet, N at a time, each a `droplab run` in
// its own process and folder (a log.txt beside its files); Ctrl-C stops them at their next step
// with their files written.
#include <string>
#include <vector>

#include "app/case/sweep_plan.h"
#include "app/cli/sweep_command.h"

namespace droplab {

// This program's path, for the runs it starts.
std::string DroplabProgram();
// The command line of one run, as `droplab run` takes it.
std::vector<std::string> SweepRunArgs(const std::string& self, const std::string& case_path,
                                      const SweepRun& r, const std::string& run_dir,
                                      const std::string& threads);

// Runs them, then writes DIR/sweep.csv; the exit code as Sweep's.
int RunSweepHere(const SweepOptions& o, const std::string& case_path, const std::string& dir,
                 const std::vector<SweepRun>& runs);

}  // namespace droplab
