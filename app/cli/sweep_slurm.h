#pragma once
// `droplab sweep --slurm`: DIR/sweep.sbatch, one job-array task a run not done yet, submitted
// with sbatch; `droplab sweep --collect DIR` builds DIR/sweep.csv once the tasks are done.
#include <string>
#include <vector>

#include "app/case/sweep_plan.h"
#include "app/cli/sweep_command.h"

namespace droplab {

// The first executable `program` on PATH; empty when there is none.
std::string FindOnPath(const std::string& program);

// Refuses (InputError) a sweep folder, --partition or --time that an #SBATCH line cannot carry
// (shell_words.h): called before anything of the sweep is written.
void CheckSlurmDirectives(const SweepOptions& o, const std::string& dir);

// Writes the script, its words quoted for bash (ShellQuote), and submits it with `sbatch` (its
// path), started without a shell; prints the job's id. The exit code as Sweep's (1 when sbatch
// refuses the script).
int SubmitSweepToSlurm(const SweepOptions& o, const std::string& sbatch,
                       const std::string& case_path, const std::string& dir,
                       const std::vector<SweepRun>& runs);

}  // namespace droplab
