#pragma once
// The validation runs: the paper's cases set up to reach the analytic equilibria of METHOD.md
// section 6. Declared once, here; the physics tests and `droplab validate` (which makes the
// README's accuracy table) both run exactly these.
#include <string>
#include <vector>

#include "app/case/outputs.h"

namespace droplab {

struct ValidationRun {
  std::string name;       // also the output folder under the validate folder
  std::string case_name;  // cases/<case_name>.toml
  std::vector<std::string> overrides;
  std::vector<std::string> compared;  // diagnostics set against the reference
  std::string why;                    // the set-up, in a sentence
  // Another validation run whose final state this one starts from (droplab run --restart);
  // it is run first, into this run's folder's "start" subfolder.
  std::string restart_from = {};
};

const std::vector<ValidationRun>& ValidationRuns();
const ValidationRun& FindValidationRun(const std::string& name);

// Runs one validation run from the case folder `cases_dir`, writing to `out_dir`.
// Returns the exit code of RunCase.
int RunValidation(const ValidationRun& run, const std::string& cases_dir,
                  const std::string& out_dir, int threads, RunSummary& summary,
                  Series* series = nullptr);

}  // namespace droplab
