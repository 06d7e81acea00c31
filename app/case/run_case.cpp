#include "app/case/run_case.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <numbers>
#include <vector>

#include "app/case/case_file.h"
#include "app/case/outputs.h"
#include "app/case/run_driver.h"
#include "app/case/state_file.h"
#include "app/case/vtk_file.h"
#include "engine/diagnostics.h"
#include "engine/oscillation.h"
#include "engine/reference.h"
#include "engine/simd.h"
#include "engine/solver.h"
#include "engine/spreading_law.h"

namespace droplab {
namespace {

struct Prepared {
  Case c;
  std::unique_ptr<Solver> solver;
  std::string out;
  std::unique_ptr<VtkSeries> vtk;
};

// Everything that can be refused is checked here, before the first file is written.
Prepared Prepare(const RunOptions& opt) {
  Prepared r;
  r.c = LoadCase(opt.case_path, opt.overrides);
  if (opt.threads < 0) throw InputError("--threads: expected a positive number");
  if (opt.threads > 0) omp_set_num_threads(opt.threads);
  r.out = opt.out_dir.empty() ? "out/" + r.c.name : opt.out_dir;
  if (!opt.restart.empty()) {
    State s = ReadStateFile(opt.restart, r.c.params);
    if (s.time >= r.c.run.t_end)
      throw InputError(opt.restart + ": the state is at t = " + std::to_string(s.time) +
                       " s, not before time.end = " + std::to_string(r.c.run.t_end) + " s");
    r.solver = std::make_unique<Solver>(r.c.params, std::move(s), /*resume=*/true);
  } else {
    r.solver = std::make_unique<Solver>(r.c.params);
  }
  CheckOutputInterval("time.output_interval", r.c.run.output_interval, r.solver->limits());
  std::error_code ec;
  std::filesystem::create_directories(r.out, ec);
  if (ec) throw InputError(r.out + ": cannot create the output folder: " + ec.message());
  if (opt.vtk || r.c.vtk) r.vtk = std::make_unique<VtkSeries>(r.out);
  return r;
}

// The parts of summary.json known before the first step: the case, counts and references.
RunSummary StartSummary(const Case& c, const Solver& solver) {
  const Params& p = solver.params();
  const State& s = solver.state();
  RunSummary summary;
  summary.case_name = c.name;
  summary.case_path = c.path;
  summary.dx = p.dx;
  summary.sound_speed = p.sound_speed;
  summary.threads = omp_get_max_threads();
  summary.simd = SimdPathName(ActiveSimdPath());
  for (size_t ph = 0; ph < p.phases.size(); ++ph)
    summary.particles.emplace_back(p.phases[ph].name, s.ParticlesOfPhase(static_cast<int>(ph)));
  summary.particles.emplace_back("wall", s.n_wall());
  summary.reference = ReferenceAnswers(p, s.ParticlesOfPhase(p.main_phase));
  return summary;
}

// The rest of it: how the run ended, its cost, and the final and equilibrium values.
void FinishSummary(const RunDriver& driver, const Series& series, double t_start,
                   long long step_start, double wall_time, double equilibrium_fraction,
                   RunSummary& summary) {
  const State& s = driver.solver().state();
  summary.status = driver.status();
  summary.message = driver.message();
  summary.steps = s.step - step_start;
  summary.simulated_time = s.time;
  summary.wall_time = wall_time;
  summary.particle_steps_per_second =
      wall_time > 0 ? summary.steps * static_cast<double>(s.size()) / wall_time : 0;
  summary.final_values = series.rows.back();
  summary.equilibrium_to = series.t.back();
  summary.equilibrium_from = series.t.back() - equilibrium_fraction * (series.t.back() - t_start);
  summary.equilibrium = series.MeanFrom(summary.equilibrium_from);
  const double period = summary.reference.Get("period");
  if (std::isfinite(period)) {
    // The first extremum after the start is half a period in; a quarter skips the start's
    // acoustic ringing without losing it.
    std::vector<double> deformation;
    for (const Diagnostics& row : series.rows) deformation.push_back(row.Get("deformation"));
    const Oscillation o = MeasureOscillation(series.t, deformation, t_start + 0.25 * period);
    summary.over_run.names = {"period", "decay_rate"};
    summary.over_run.values = {o.period, o.decay_rate};
  }
  if (driver.solver().params().diagnostics == DiagnosticsKind::kDrop) {
    const Diagnostics& first = series.rows.front();
    double drift = 0;
    for (size_t r = 0; r < series.rows.size(); ++r) {
      for (const char* end : {"contact_left", "contact_right"}) {
        const double d = std::abs(series.rows[r].Get(end) - first.Get(end));
        if (std::isfinite(d)) drift = std::max(drift, d);
      }
      if (!std::isfinite(summary.detached_at) && series.rows[r].Get("wall_fraction") == 0)
        summary.detached_at = series.t[r];
    }
    summary.over_run.names.push_back("contact_drift");
    summary.over_run.values.push_back(drift);
    const Params& p = driver.solver().params();
    if (FollowsSpreadingLaw(p)) {
      std::vector<double> length, left, right;
      for (const Diagnostics& row : series.rows) {
        length.push_back(row.Get("contact_length"));
        left.push_back(row.Get("angle_left"));
        right.push_back(row.Get("angle_right"));
      }
      int n_main = 0;
      for (const auto& [name, n] : summary.particles)
        if (name == p.phases[p.main_phase].name) n_main = n;
      const double theta_s = p.walls[p.diagnostics_wall].contact_angle_deg * std::numbers::pi / 180;
      summary.over_run.names.push_back("law_deviation");
      summary.over_run.values.push_back(DeviationFromSpreadingLaw(
          n_main * p.dx * p.dx, p.sigma, theta_s, p.line_friction, series.t, length, left, right));
    }
  }
}

// The stages' seconds over this run (the solver's Profile counts from its construction).
std::vector<std::pair<std::string, double>> StageSeconds(const Profile& before,
                                                         const Profile& after, double wall_time) {
  std::vector<std::pair<std::string, double>> out;
  double solver = 0;
  for (int k = 0; k < kStageCount; ++k) {
    const double t = after.seconds[k] - before.seconds[k];
    out.emplace_back(kStageNames[k], t);
    solver += t;
  }
  out.emplace_back("outside the solver", std::max(0.0, wall_time - solver));
  return out;
}

void PrintProfile(const RunSummary& summary) {
  std::fprintf(stderr, "%-20s %10s %7s %12s\n", "stage", "seconds", "share", "us per step");
  for (const auto& [stage, t] : summary.profile)
    std::fprintf(stderr, "%-20s %10.3f %6.1f%% %12.1f\n", stage.c_str(), t,
                 summary.wall_time > 0 ? 100 * t / summary.wall_time : 0.0,
                 summary.steps > 0 ? 1e6 * t / summary.steps : 0.0);
}

void WarnUndefined(const RunSummary& summary) {
  const Series::Window& window = summary.equilibrium;
  for (size_t k = 0; k < window.undefined.names.size(); ++k)
    std::fprintf(stderr,
                 "droplab: warning: %s is undefined in %.0f of the %d rows from t = %g s; "
                 "its equilibrium is the mean of the others\n",
                 window.undefined.names[k].c_str(), window.undefined.values[k], window.rows,
                 summary.equilibrium_from);
}

}  // namespace

int RunCase(const RunOptions& opt, RunSummary* summary_out, Series* series_out,
            std::string* error_out) {
  Prepared run;
  std::unique_ptr<SeriesWriter> writer;
  try {
    run = Prepare(opt);
    writer = std::make_unique<SeriesWriter>(run.out + "/series.csv",
                                            DiagnosticNames(run.solver->params()));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "droplab: %s\n", e.what());
    if (error_out) *error_out = e.what();
    return kExitError;
  }
  const Solver& solver = *run.solver;
  const Params& p = solver.params();
  const State& s = solver.state();
  const std::string& out = run.out;
  RunSummary summary = StartSummary(run.c, solver);

  Series series;
  const auto record = [&] {
    Diagnostics d = Measure(solver);
    writer->Write(s.time, d);
    if (run.vtk) {
      try {
        run.vtk->Add(s);
      } catch (const std::exception& e) {  // a full disk: the run goes on, without VTK
        std::fprintf(stderr, "droplab: warning: VTK output stopped at t = %g s: %s\n", s.time,
                     e.what());
        run.vtk.reset();
      }
    }
    series.t.push_back(s.time);
    series.rows.push_back(std::move(d));
  };
  const double t_start = s.time;
  const long long step_start = s.step;
  const auto t0 = std::chrono::steady_clock::now();
  const Profile profile_before = solver.profile();
  RunDriver driver(*run.solver, run.c.run.output_interval, run.c.run.t_end);
  {
    InterruptGuard guard;
    ProgressLine progress(run.c.name, solver, run.c.run.t_end);
    driver.Run(record, opt.progress ? &progress : nullptr);
  }
  FinishSummary(driver, series, t_start, step_start,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
                run.c.run.equilibrium_fraction, summary);
  if (opt.profile)
    summary.profile = StageSeconds(profile_before, solver.profile(), summary.wall_time);
  WarnUndefined(summary);
  const RunStatus status = driver.status();
  try {
    // A blown-up state is not worth restarting from; the rows before it stay in series.csv.
    if (status != RunStatus::kBlewUp) WriteStateFile(out + "/state.csv", p, s);
    WriteSummary(out + "/summary.json", summary);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "droplab: %s\n", e.what());
    if (error_out) *error_out = e.what();
    return kExitError;
  }
  if (summary_out) *summary_out = summary;
  if (series_out) *series_out = std::move(series);
  if (status == RunStatus::kBlewUp) {
    std::fprintf(stderr, "droplab: %s: the run blew up: %s\n", run.c.name.c_str(),
                 summary.message.c_str());
    if (error_out) *error_out = summary.message;
    return ExitCode(status);
  }
  if (opt.profile) PrintProfile(summary);
  if (!opt.progress) return ExitCode(status);
  std::fprintf(stderr, "%s: %lld steps in %.1f s (%.3g particle-steps/s on %d threads, %s)%s\n",
               run.c.name.c_str(), summary.steps, summary.wall_time,
               summary.particle_steps_per_second, summary.threads, summary.simd.c_str(),
               status == RunStatus::kInterrupted ? ", interrupted" : "");
  std::printf("%s/series.csv\n%s/summary.json\n%s/state.csv\n", out.c_str(), out.c_str(),
              out.c_str());
  if (run.vtk) std::printf("%s\n", run.vtk->collection_path().c_str());
  return ExitCode(status);
}

}  // namespace droplab
