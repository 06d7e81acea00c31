#pragma once
// The validation runs: the paper's cases set up to reach the analytic equilibria of METHOD.md
// section 6, declared as data in the case folder's validation/ (cases/validation/README.md has
// the layout). The physics tests, `droplab validate` (which makes the README's accuracy table)
// and scripts/update-tables.sh all run exactly these.
#include <string>
#include <vector>

#include "app/case/outputs.h"

namespace droplab {

// A quantity's error against its reference when a test was written: a relative error for
// lengths, a difference in degrees for angles (tests/support/pinned.h holds it to a budget).
struct Pin {
  std::string quantity;
  double error = 0;
};

struct ValidationRun {
  std::string name;       // also the output folder under the validate folder
  std::string case_name;  // <cases>/<case_name>.toml
  std::vector<std::string> overrides;
  std::vector<std::string> compared;  // diagnostics set against the reference
  std::string why;                    // the set-up, in a sentence
  // Another validation run whose final state this one starts from (droplab run --restart);
  // it is run first, into this run's folder's "start" subfolder.
  std::string restart_from = {};
  std::vector<Pin> pins = {};
};

// The runs of `<cases_dir>/validation/`, in the order of its index.toml, read once per folder.
// Throws InputError naming the file, line and key of what is wrong.
const std::vector<ValidationRun>& ValidationRuns(const std::string& cases_dir);
// Throws InputError when there is no run of that name.
const ValidationRun& FindValidationRun(const std::string& cases_dir, const std::string& name);

// Runs one validation run from the case folder `cases_dir`, writing to `out_dir`.
// Returns the exit code of RunCase.
int RunValidation(const ValidationRun& run, const std::string& cases_dir,
                  const std::string& out_dir, int threads, RunSummary& summary,
                  Series* series = nullptr);

}  // namespace droplab
