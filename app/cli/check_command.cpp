#include "app/cli/check_command.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "app/case/case_estimate.h"
#include "app/case/case_file.h"
#include "engine/solver.h"

namespace droplab {
namespace {

// The timed sample: at least this many steps, and more until this much wall time has passed.
constexpr int kSampleSteps = 10;
constexpr double kSampleSeconds = 1.0;

// The hydrostatic pressure the body force leaves in the pressure, rho g across the box at most:
// where it exceeds what keeps the fluid in compression (the background pressure, or the case's
// own capillary pressures) one end of the box goes into tension (momentum.h).
void PrintBodyForce(const Params& p) {
  const Vec2 end = p.GravityAt(std::numeric_limits<double>::infinity());
  if (p.gravity == Vec2::Zero() && end == Vec2::Zero()) return;
  const Vec2 box = p.domain_max - p.domain_min;
  const Vec2 g = p.gravity.cwiseAbs().cwiseMax(end.cwiseAbs());
  const double across = g.x() * box.x() + g.y() * box.y();
  const double rho_ref = p.HydrostaticReferenceDensity();
  double left = 0, full = 0;
  for (const Phase& ph : p.phases) {
    left = std::max(left, std::abs(ph.rest_density - rho_ref) * across);
    full = std::max(full, ph.rest_density * across);
  }
  std::printf("body force: g = (%.6g, %.6g) m/s^2, ", p.gravity.x(), p.gravity.y());
  if (p.GravityRamps())
    std::printf("ramped to (%.6g, %.6g) m/s^2 from %.6g to %.6g s, ", end.x(), end.y(),
                p.gravity_ramp_start, p.gravity_ramp_end);
  if (p.BuoyancyForm()) {
    std::printf("buoyancy form (the %s's hydrostatic pressure taken out, gravity.form)\n",
                p.phases[p.SurroundingPhase()].name.c_str());
    std::printf(
        "hydrostatic pressure left across the box: at most %.4g Pa (the full form: %.4g Pa)\n",
        left, full);
  } else {
    std::printf(
        "full form (gravity.form)\nhydrostatic pressure across the box: %.4g Pa against a "
        "background pressure of %.4g Pa%s\n",
        full, p.background_pressure,
        full > p.background_pressure && p.ClosedBox()
            ? ": one end goes into tension; gravity.form = \"buoyancy\" avoids it"
            : "");
  }
}

void PrintCase(const Case& c, const Solver& solver) {
  const Params& p = solver.params();
  const State& s = solver.state();
  const CaseEstimate e = EstimateCase(c);
  std::printf("case: %s (%s)\n", c.name.c_str(), c.path.c_str());
  std::printf("particles:");
  for (size_t ph = 0; ph < p.phases.size(); ++ph) {
    int n = 0;
    for (int i = 0; i < s.n_fluid; ++i) n += s.phase[i] == static_cast<int>(ph);
    std::printf(" %s %d,", p.phases[ph].name.c_str(), n);
  }
  std::printf(" wall %d (%d in all)\n", s.n_wall(), s.size());
  std::printf("memory: about %.3g MB (limit %.3g GB, limits.memory_gb)\n", e.bytes / 1e6,
              c.memory_limit_bytes / 1e9);
  std::printf("dx: %.6g m, h: %.6g m (%.6g dx)\n", p.dx, p.h(), p.h_over_dx);
  std::printf("sound speed c0: %.6g m/s\n", p.sound_speed);
  const StepLimits l = solver.limits();
  std::printf(
      "first time step: %.4g s, set by the %s limit (force %.4g, capillary %.4g, "
      "viscous %.4g, acoustic %.4g",
      l.Min(), l.Limiting(), l.force, l.capillary, l.viscous, l.acoustic);
  if (std::isfinite(l.drag)) std::printf(", drag %.4g", l.drag);
  std::printf(" s)\n");
  std::printf("steps to time.end = %.6g s: about %.0f at the first step\n", c.run.t_end,
              std::ceil(c.run.t_end / l.Min()));
  std::printf("output rows: %.0f (every %.6g s)\n", e.rows, c.run.output_interval);
  PrintBodyForce(p);
}

// Times a few steps and scales them to the whole run.
void PrintTimeEstimate(Solver& solver, double t_end) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const double sim0 = solver.state().time;
  int steps = 0;
  double seconds = 0;
  while (steps < kSampleSteps || seconds < kSampleSeconds) {
    if (solver.state().time >= t_end) break;
    if (auto err = solver.Step(t_end)) {
      std::printf("run time: not estimated, the sample blew up: %s\n", err->c_str());
      return;
    }
    ++steps;
    seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  }
  const double per_sim_second = seconds / (solver.state().time - sim0);
  std::printf("run time: about %.3g s on %d threads (from %d timed steps, %.3g s)\n",
              per_sim_second * t_end, omp_get_max_threads(), steps, seconds);
}

}  // namespace

int Check(const CheckOptions& o) {
  if (o.threads > 0) omp_set_num_threads(o.threads);
  Case c;
  std::unique_ptr<Solver> solver;
  try {
    c = LoadCase(o.case_path, o.overrides);
    solver = std::make_unique<Solver>(c.params);
    CheckOutputInterval("time.output_interval", c.run.output_interval, solver->limits());
  } catch (const InputError& e) {
    std::fprintf(stderr, "droplab: %s\n", e.what());
    return 1;
  }
  PrintCase(c, *solver);
  if (o.time) PrintTimeEstimate(*solver, c.run.t_end);
  return 0;
}

}  // namespace droplab
