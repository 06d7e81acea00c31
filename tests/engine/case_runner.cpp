#include "case_runner.h"

#include <gtest/gtest.h>

#include <cstdlib>

#include "app/case_file.h"
#include "app/outputs.h"
#include "engine/reference.h"

namespace droplab::test {

std::string CasePath(const std::string& name) {
  const char* dir = std::getenv("DROPLAB_SOURCE_DIR");
  return std::string(dir ? dir : ".") + "/cases/" + name + ".toml";
}

CaseRun RunCaseFile(const std::string& name, const std::vector<std::string>& overrides) {
  CaseRun run;
  run.params = LoadCase(CasePath(name), overrides).params;
  const Params& p = run.params;
  Solver solver(p);
  for (int i = 0; i < solver.state().n_fluid; ++i)
    run.main_particles += solver.state().phase[i] == p.main_phase;
  run.reference = ReferenceAnswers(p, run.main_particles);
  Series series;
  double next = p.output_interval;
  while (solver.state().time < p.t_end) {
    const auto err = solver.Step(std::min(next, p.t_end));
    if (err) {
      ADD_FAILURE() << name << ": " << *err;
      return run;
    }
    if (solver.state().time >= std::min(next, p.t_end)) {
      series.t.push_back(solver.state().time);
      series.rows.push_back(Measure(solver));
      next += p.output_interval;
    }
  }
  run.equilibrium = series.MeanFrom(p.t_end * (1 - p.equilibrium_fraction));
  run.t = series.t;
  run.series = series.rows;
  return run;
}

}  // namespace droplab::test
