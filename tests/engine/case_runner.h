#pragma once
// Runs a case file from cases/ with overrides and returns the mean of its diagnostics over the
// last part of the run, as `droplab run` would write to summary.json.
#include <string>
#include <vector>

#include "engine/diagnostics.h"
#include "engine/solver.h"

namespace droplab::test {

struct CaseRun {
  Params params;
  int main_particles = 0;
  Diagnostics equilibrium, reference;
  std::vector<double> t;
  std::vector<Diagnostics> series;
};

std::string CasePath(const std::string& name);  // cases/<name>.toml in the source tree
CaseRun RunCaseFile(const std::string& name, const std::vector<std::string>& overrides);

}  // namespace droplab::test
