#include "solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "contact_hysteresis.h"
#include "contact_line_force.h"
#include "momentum.h"
#include "setup.h"
#include "surface_tension.h"
#include "transport_velocity.h"
#include "wall_adhesion.h"
#include "wall_boundary.h"
#include "wall_frame.h"

namespace droplab {
namespace {

using Clock = std::chrono::steady_clock;

class StageTimer {
 public:
  explicit StageTimer(Profile& p) : profile_(p), t0_(Clock::now()) {}
  void Lap(Stage s) {
    const auto t = Clock::now();
    profile_.seconds[s] += std::chrono::duration<double>(t - t0_).count();
    t0_ = t;
  }

 private:
  Profile& profile_;
  Clock::time_point t0_;
};

int FirstLayerMain(const Params& p, const State& s) {
  const WallFrame f = FrameOf(p, p.diagnostics_wall);
  int n = 0;
  for (int i = 0; i < s.n_fluid; ++i)
    if (s.phase[i] == p.main_phase && f.Within(s.pos[i], p.dx)) ++n;
  return n;
}

std::string Where(const State& s) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "at t = %.6g s, step %lld", s.time,
                static_cast<long long>(s.step));
  return buf;
}

}  // namespace

double Profile::Total() const {
  double t = 0;
  for (double x : seconds) t += x;
  return t;
}

Solver::Solver(Params params) : Solver(params, BuildInitialState(params)) {}

Solver::Solver(Params params, State initial, bool resume)
    : params_(std::move(params)),
      kernel_(params_.h(), params_.kernel),
      stress_offset_(params_.artificial_stress_gradient_free
                         ? ArtificialStressGradientShare(kernel_, params_.dx)
                         : 0.0),
      neighbours_(params_, kernel_.support()),
      state_(std::move(initial)),
      event_done_(params_.events.size(), false) {
  for (size_t e = 0; e < params_.events.size(); ++e)
    event_done_[e] = params_.events[e].time < state_.time;
  if (resume) {
    // The stored accelerations and smoothed colour are those the next step starts from; only
    // the neighbours (for diagnostics) and the volumes are rebuilt.
    neighbours_.Update(state_, kernel_, pairs_);
    EquationOfState(params_, state_);
  } else {
    // Twice: the wall colour reads the smoothed colour of the evaluation before it.
    Evaluate(0.0);
    Evaluate(0.0);
  }
  // An event due at the start (time 0, or a restart at its time) happens now: a step could
  // not land on it.
  ApplyDueEvents(0.0);
  limits_ = ComputeStepLimits(params_, state_);
  first_layer_main_at_start_ = FirstLayerMain(params_, state_);
}

void Solver::SetParams(const Params& next) {
  const auto same = [](double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); };
  bool walls_moved = false;
  for (int side = 0; side < 4; ++side) {
    const WallSpec &a = params_.walls[side], &b = next.walls[side];
    walls_moved = walls_moved || !same(a.contact_angle_deg, b.contact_angle_deg) ||
                  !same(a.advancing_angle_deg, b.advancing_angle_deg) ||
                  !same(a.receding_angle_deg, b.receding_angle_deg);
  }
  std::vector<bool> flow_changed(params_.events.size());
  for (size_t e = 0; e < params_.events.size(); ++e)
    flow_changed[e] = event_done_[e] && params_.events[e].peak_speed != next.events[e].peak_speed;
  params_ = next;
  if (walls_moved) {
    AssignWallAngles(params_, state_);
    // The reading points move with the angle, and under a window their lists reach as far as
    // it moves them.
    wall_readings_ = WallReadings{};
    if (!params_.AnyWindow() && params_.contact_model == ContactModel::kAngle) {
      contact_lines_.clear();
      held_.clear();
    }
  }
  for (size_t e = 0; e < params_.events.size(); ++e)
    if (flow_changed[e]) ApplyShearEvent(params_, params_.events[e], state_);
}

// The evaluation's stages, in the order they run; each reads what the ones before it wrote
// this evaluation, except where it says it reads the one before (lagged).
const std::array<Solver::StageStep, 7> Solver::kEvaluation = {{
    {kStageNeighbours, &Solver::NeighboursStage},
    {kStageWalls, &Solver::WallsStage},
    {kStageColour, &Solver::ColourStage},
    {kStageNormals, &Solver::NormalsStage},
    {kStageAdhesion, &Solver::AdhesionStage},
    {kStageCurvature, &Solver::CurvatureStage},
    {kStageForces, &Solver::ForcesStage},
}};

void Solver::Evaluate(double dt) {
  StageTimer timer(profile_);
  for (const StageStep& stage : kEvaluation) {
    (this->*stage.run)(dt);
    timer.Lap(stage.stage);
  }
}

// The pairs at the drifted positions, with their kernel values and gradients.
void Solver::NeighboursStage(double) { neighbours_.Update(state_, kernel_, pairs_); }

// rho by dt from the half-step velocities (the drift's, under a transport velocity), the
// pressure, then the walls: their colour continues
// the interface read off the previous evaluation's cbar (lagged: this evaluation's needs the
// walls' colour), their pressure and velocity are extrapolated from the fluid.
void Solver::WallsStage(double dt) {
  State& s = state_;
  Continuity(pairs_, drift_.empty() ? s.vel : drift_, s);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < s.n_fluid; ++i) s.rho[i] += dt * s.drho[i];
  EquationOfState(params_, s);
  AssignWallColour(params_, kernel_, neighbours_, /*lagged=*/s, s.colour, wall_readings_);
  ExtrapolateWalls(params_, pairs_, s.time, s);
}

void Solver::ColourStage(double) { SmoothColour(kernel_, pairs_, state_, state_); }

void Solver::NormalsStage(double) { ColourNormals(params_, pairs_, state_, state_); }

// The contact lines and what the contact model does to the normals near them.
void Solver::AdhesionStage(double) {
  State& s = state_;
  FindContactParticles(pairs_, params_.turned_depth_dx * params_.dx, params_.dx, s,
                       contact_scratch_, turned_scratch_, contact_r2_scratch_);
  if (params_.contact_model == ContactModel::kForce) {
    contact_lines_ = FindForcedContactLines(params_, turned_scratch_, s);
  } else {
    if (params_.AnyWindow()) contact_lines_ = ApplyHysteresis(params_, turned_scratch_, s, held_);
    ApplyContactAngle(pairs_, params_.curvature_from_walls, contact_scratch_, turned_scratch_, s);
  }
}

void Solver::CurvatureStage(double) {
  Curvature(pairs_, params_.curvature_from_walls, state_, state_);
}

// The surface force, momentum (pressure, viscosity, body force, drag), a shear drive, and the
// contact lines' own forces or holds.
void Solver::ForcesStage(double dt) {
  State& s = state_;
  if (params_.surface_force == SurfaceForceKind::kStress)
    SurfaceStressForce(params_, pairs_, s, s, s, stress_scratch_);
  else
    SurfaceForce(params_, s, s, s);
  const double damping = s.time < params_.damping_until ? params_.damping_rate : 0.0;
  Momentum(params_, kernel_, pairs_, damping, stress_offset_, s.time, s, s, momentum_scratch_);
  for (size_t e = 0; e < params_.events.size(); ++e)
    if (params_.events[e].kind == ShearKind::kDrive && event_done_[e])
      ApplyShearDrive(params_, params_.events[e], s);
  if (params_.contact_model == ContactModel::kForce)
    ApplyContactLineForce(params_, kernel_, dt, contact_lines_, s);
  else
    HoldAlongWalls(held_, s);
}

std::optional<std::string> Solver::Step(double stop) {
  State& s = state_;
  limits_ = ComputeStepLimits(params_, s);
  double dt = limits_.Min();
  const double tolerance = kStopTolerance * dt;
  for (size_t e = 0; e < params_.events.size(); ++e)
    if (!event_done_[e] && params_.events[e].time < stop - tolerance) stop = params_.events[e].time;
  if (s.time + dt > stop) dt = stop - s.time;
  if (!(dt > 0)) return "time step is not positive " + Where(s);

  StageTimer timer(profile_);
  const int nf = s.n_fluid;
  const Vec2 period = params_.domain_max - params_.domain_min;
  // The pairs and volumes of the last evaluation are those of these positions (on a restart,
  // rebuilt from them), so the push is the same whether or not the run was stopped here.
  const bool transport = params_.transport_pressure > 0;
  if (transport) {
    TransportAcceleration(pairs_, params_.transport_pressure, s, transport_accel_);
    drift_.resize(s.n_fluid);
  }
#pragma omp parallel for schedule(static)
  for (int i = 0; i < nf; ++i) {
    s.vel[i] += 0.5 * dt * s.accel[i];
    if (transport) {
      drift_[i] = s.vel[i] + 0.5 * dt * transport_accel_[i];
      s.pos[i] += dt * drift_[i];
    } else {
      s.pos[i] += dt * s.vel[i];
    }
    if (params_.impermeable_walls) KeepOutOfWalls(params_, s.pos[i], s.vel[i]);
    for (int a = 0; a < 2; ++a) {
      if (!params_.periodic[a]) continue;
      const double lo = params_.domain_min[a];
      s.pos[i][a] -= period[a] * std::floor((s.pos[i][a] - lo) / period[a]);
    }
  }
  // Land exactly on the stop time so outputs and events happen at the times asked for.
  s.time = (s.time + dt >= stop) ? stop : s.time + dt;
  ++s.step;
  timer.Lap(kStageIntegrate);

  Evaluate(dt);

  StageTimer timer2(profile_);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < nf; ++i) s.vel[i] += 0.5 * dt * s.accel[i];
  last_dt_ = dt;
  ApplyDueEvents(tolerance);
  timer2.Lap(kStageIntegrate);
  return Check();
}

void Solver::ApplyDueEvents(double tolerance) {
  for (size_t e = 0; e < params_.events.size(); ++e) {
    if (event_done_[e] || state_.time < params_.events[e].time - tolerance) continue;
    ApplyShearEvent(params_, params_.events[e], state_);
    event_done_[e] = true;
  }
}

std::optional<std::string> Solver::Check() const {
  const State& s = state_;
  const double half = 0.5 * params_.dx;
  const auto& w = params_.walls;
  // The first bad particle by index, found in parallel (a min is the same on any thread count).
  const auto bad = [&](int i) {
    const Vec2& x = s.pos[i];
    if (!x.allFinite() || !s.vel[i].allFinite() || !std::isfinite(s.rho[i])) return true;
    if ((w[kLeft].present && x.x() < params_.domain_min.x() - half) ||
        (w[kRight].present && x.x() > params_.domain_max.x() + half) ||
        (w[kBottom].present && x.y() < params_.domain_min.y() - half) ||
        (w[kTop].present && x.y() > params_.domain_max.y() + half))
      return true;
    return std::abs(s.rho[i] / params_.phases[s.phase[i]].rest_density - 1.0) > kMaxDensityError;
  };
  int first = s.n_fluid;
#pragma omp parallel for schedule(static) reduction(min : first)
  for (int i = 0; i < s.n_fluid; ++i)
    if (bad(i)) first = std::min(first, i);
  if (first == s.n_fluid) return std::nullopt;
  const int i = first;
  const Vec2& x = s.pos[i];
  char buf[160];
  if (!x.allFinite() || !s.vel[i].allFinite() || !std::isfinite(s.rho[i])) {
    std::snprintf(buf, sizeof buf, "NaN in the state of particle %d", i);
  } else if (const double err = std::abs(s.rho[i] / params_.phases[s.phase[i]].rest_density - 1.0);
             err > kMaxDensityError) {
    std::snprintf(buf, sizeof buf, "density error %.1f %% at particle %d", 100 * err, i);
  } else {
    std::snprintf(buf, sizeof buf, "particle %d entered a wall at (%.6g, %.6g) m", i, x.x(), x.y());
  }
  return std::string(buf) + " " + Where(s);
}

}  // namespace droplab
