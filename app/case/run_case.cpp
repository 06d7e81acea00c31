#include "app/case/run_case.h"

#include <omp.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/case/case_file.h"
#include "app/case/outputs.h"
#include "app/case/state_file.h"
#include "engine/diagnostics.h"
#include "engine/output_times.h"
#include "engine/reference.h"
#include "engine/solver.h"

namespace droplab {
namespace {

volatile std::sig_atomic_t g_interrupted = 0;
void OnInterrupt(int) { g_interrupted = 1; }

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

int RunCase(const RunOptions& opt, RunSummary* summary_out, Series* series_out) {
  // Everything that can be refused is checked before the first file is written.
  Case c;
  std::unique_ptr<Solver> solver;
  std::string out;
  try {
    c = LoadCase(opt.case_path, opt.overrides);
    if (opt.threads < 0) throw InputError("--threads: expected a positive number");
    if (opt.threads > 0) omp_set_num_threads(opt.threads);
    out = opt.out_dir.empty() ? "out/" + c.name : opt.out_dir;
    if (!opt.restart.empty()) {
      State s = ReadStateFile(opt.restart, c.params);
      if (s.time >= c.params.t_end)
        throw InputError(opt.restart + ": the state is at t = " + std::to_string(s.time) +
                         " s, not before time.end = " + std::to_string(c.params.t_end) + " s");
      solver = std::make_unique<Solver>(c.params, std::move(s), /*resume=*/true);
    } else {
      solver = std::make_unique<Solver>(c.params);
    }
    CheckOutputInterval("time.output_interval", c.params.output_interval, solver->limits());
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    if (ec) throw InputError(out + ": cannot create the output folder: " + ec.message());
  } catch (const InputError& e) {
    std::fprintf(stderr, "droplab: %s\n", e.what());
    return 1;
  }

  const Params& p = solver->params();
  const State& s = solver->state();
  RunSummary summary;
  summary.case_name = c.name;
  summary.case_path = c.path;
  summary.dx = p.dx;
  summary.sound_speed = p.sound_speed;
  summary.threads = omp_get_max_threads();
  int n_main = 0;
  for (size_t ph = 0; ph < p.phases.size(); ++ph) {
    int n = 0;
    for (int i = 0; i < s.n_fluid; ++i) n += s.phase[i] == static_cast<int>(ph);
    summary.particles.emplace_back(p.phases[ph].name, n);
    if (static_cast<int>(ph) == p.main_phase) n_main = n;
  }
  summary.particles.emplace_back("wall", s.n_wall());
  summary.reference = ReferenceAnswers(p, n_main);

  std::unique_ptr<SeriesWriter> writer;
  try {
    writer = std::make_unique<SeriesWriter>(out + "/series.csv", DiagnosticNames(p));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "droplab: %s\n", e.what());
    return 1;
  }

  std::signal(SIGINT, OnInterrupt);
  Series series;
  const auto record = [&] {
    Diagnostics d = Measure(*solver);
    writer->Write(s.time, d);
    series.t.push_back(s.time);
    series.rows.push_back(std::move(d));
  };
  const double t_start = s.time;
  const long long step_start = s.step;
  record();
  const OutputTimes outputs(p.output_interval, p.t_end, kStopTolerance * solver->limits().Min());
  const auto t0 = Clock::now();
  double last_report = 0;
  RunStatus status = RunStatus::kDone;
  std::string message;
  while (s.time < p.t_end) {
    if (g_interrupted) {
      status = RunStatus::kInterrupted;
      message = "stopped by SIGINT at t = " + std::to_string(s.time) + " s";
      break;
    }
    const double stop = outputs.NextAfter(s.time);
    if (auto err = solver->Step(stop)) {
      status = RunStatus::kBlewUp;
      message = *err;
      break;
    }
    if (s.time >= stop) record();
    const double wall = Since(t0);
    if (opt.progress && wall - last_report >= 1.0) {
      last_report = wall;
      const double done = (s.time - t_start) / (p.t_end - t_start);
      std::fprintf(stderr, "\r%s: t = %.4g s of %.4g (%3.0f %%), %.0f steps/s, %.0f s left   ",
                   c.name.c_str(), s.time, p.t_end, 100 * done, (s.step - step_start) / wall,
                   done > 0 ? wall * (1 - done) / done : 0.0);
    }
  }
  std::signal(SIGINT, SIG_DFL);
  if (opt.progress) std::fprintf(stderr, "\n");

  summary.status = status;
  summary.message = message;
  summary.steps = s.step - step_start;
  summary.simulated_time = s.time;
  summary.wall_time = Since(t0);
  summary.particle_steps_per_second =
      summary.wall_time > 0 ? summary.steps * static_cast<double>(s.size()) / summary.wall_time : 0;
  summary.final_values = series.rows.back();
  summary.equilibrium_to = series.t.back();
  summary.equilibrium_from = series.t.back() - p.equilibrium_fraction * (series.t.back() - t_start);
  summary.equilibrium = series.MeanFrom(summary.equilibrium_from);
  const Series::Window& window = summary.equilibrium;
  for (size_t k = 0; k < window.undefined.names.size(); ++k)
    std::fprintf(stderr,
                 "droplab: warning: %s is undefined in %.0f of the %d rows from t = %g s; "
                 "its equilibrium is the mean of the others\n",
                 window.undefined.names[k].c_str(), window.undefined.values[k], window.rows,
                 summary.equilibrium_from);
  try {
    // A blown-up state is not worth restarting from; the rows before it stay in series.csv.
    if (status != RunStatus::kBlewUp) WriteStateFile(out + "/state.csv", p, s);
    WriteSummary(out + "/summary.json", summary);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "droplab: %s\n", e.what());
    return 1;
  }
  if (summary_out) *summary_out = summary;
  if (series_out) *series_out = std::move(series);
  if (status == RunStatus::kBlewUp) {
    std::fprintf(stderr, "droplab: %s: the run blew up: %s\n", c.name.c_str(), message.c_str());
    return 3;
  }
  if (!opt.progress) return ExitCode(status);
  std::fprintf(stderr, "%s: %lld steps in %.1f s (%.3g particle-steps/s on %d threads)%s\n",
               c.name.c_str(), summary.steps, summary.wall_time, summary.particle_steps_per_second,
               summary.threads, status == RunStatus::kInterrupted ? ", interrupted" : "");
  std::printf("%s/series.csv\n%s/summary.json\n", out.c_str(), out.c_str());
  if (status != RunStatus::kBlewUp) std::printf("%s/state.csv\n", out.c_str());
  return ExitCode(status);
}

}  // namespace droplab
