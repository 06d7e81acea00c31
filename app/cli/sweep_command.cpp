#include "app/cli/sweep_command.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "app/case/case_file.h"
#include "app/case/input_error.h"
#include "app/case/run_driver.h"
#include "app/case/sweep_plan.h"
#include "app/cli/sweep_collect.h"
#include "app/cli/sweep_local.h"
#include "app/cli/sweep_slurm.h"

namespace droplab {
namespace {

namespace fs = std::filesystem;

std::string Absolute(const std::string& p) { return fs::absolute(p).lexically_normal().string(); }

}  // namespace

int Sweep(const SweepOptions& o) {
  try {
    if (!o.collect.empty()) {
      if (!o.case_path.empty() || !o.sets.empty())
        throw InputError("--collect DIR takes no CASE or --set: the sweep's plan is in DIR");
      const std::string dir = Absolute(o.collect);
      const SweepTally t = WriteSweepCsv(dir);
      std::fprintf(stderr, "sweep: %d done, %d other, %d missing\n", t.done, t.other, t.missing);
      std::printf("%s/sweep.csv\n", dir.c_str());
      return t.missing + t.other == 0 ? 0 : ExitCode(RunStatus::kBlewUp);
    }
    if (o.case_path.empty()) throw InputError("expected a CASE (or --collect DIR)");
    if (o.sets.empty()) throw InputError("expected at least one --set KEY=LIST to sweep");
    std::string sbatch;
    if (o.slurm) {
      sbatch = FindOnPath("sbatch");
      if (sbatch.empty())
        throw InputError(
            "--slurm: no sbatch on PATH (is Slurm installed here? without it, "
            "drop --slurm to run the sweep on this machine)");
    }
    std::vector<SweepAxis> axes;
    for (const std::string& s : o.sets) axes.push_back(ParseSweepSet(s));
    for (size_t a = 0; a < axes.size(); ++a)
      for (size_t b = 0; b < a; ++b)
        if (axes[a].key == axes[b].key)
          throw InputError("--set " + axes[a].key + ": given twice; put its values in one list");
    const std::vector<SweepRun> runs = ExpandSweep(axes);
    // Every run's case is loaded before the first starts: a bad key or value stops it here.
    std::string name;
    for (const SweepRun& r : runs) {
      try {
        name = LoadCase(o.case_path, r.overrides).name;
      } catch (const InputError& e) {
        throw InputError(std::string(e.what()) + " (in the run " + r.name + ")");
      }
    }
    const std::string dir = Absolute(o.out.empty() ? "out/sweep-" + name : o.out);
    if (o.slurm) CheckSlurmDirectives(o, dir);
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw InputError(dir + ": cannot create the sweep's folder: " + ec.message());
    if (access(dir.c_str(), W_OK) != 0)
      throw InputError(dir + ": cannot write in the sweep's folder: " + std::strerror(errno));
    WriteSweepPlan(dir, axes, runs);
    const std::string case_path = Absolute(o.case_path);
    return o.slurm ? SubmitSweepToSlurm(o, sbatch, case_path, dir, runs)
                   : RunSweepHere(o, case_path, dir, runs);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "droplab: %s\n", e.what());
    return kExitError;
  }
}

}  // namespace droplab
