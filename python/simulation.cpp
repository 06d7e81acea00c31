#include "simulation.h"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <limits>

#include "app/case/input_error.h"
#include "app/case/state_file.h"
#include "engine/diagnostics.h"
#include "engine/reference.h"
#include "render/frame_renderer.h"

namespace droplab::python {
namespace {

// The unit of a diagnostic's value as measured (SI), from the unit the tables show it in.
std::string StoredUnit(const std::string& name) {
  const DiagnosticUnit u = UnitOf(name);
  const std::string shown = u.unit;
  if (u.scale == 1) return shown;
  if (shown == "mm") return "m";
  if (shown == "ms") return "s";
  return "";  // "%": a ratio
}

}  // namespace

Simulation::Simulation(const LoadedCase& c, int threads, const std::string& restart)
    : case_(c.c), threads_(threads) {
  if (threads < 0) throw InputError("threads: expected a positive number, or 0 for all cores");
  UseThreads();
  if (restart.empty()) {
    solver_ = std::make_unique<Solver>(case_.params);
  } else {
    solver_ = std::make_unique<Solver>(case_.params, ReadStateFile(restart, case_.params),
                                       /*resume=*/true);
  }
  driver_ = std::make_unique<RunDriver>(*solver_, case_.run.output_interval, case_.run.t_end);
  Published();
}

Simulation::~Simulation() = default;

Simulation::Busy::Busy(Simulation& s) : sim(s) {
  s.CheckIdle();
  s.running_ = true;
}

void Simulation::CheckIdle() const {
  if (running_)
    throw std::runtime_error(case_.name +
                             ": the simulation is running in another thread; only time and "
                             "steps can be read until it returns");
}

void Simulation::CheckUsable() const {
  if (!blew_up_.empty())
    throw SimulationError(case_.name + ": the run blew up: " + blew_up_ +
                          "; load the case again to start over");
}

void Simulation::UseThreads() const {
  if (threads_ > 0) omp_set_num_threads(threads_);
}

void Simulation::Published() {
  time_ = solver_->state().time;
  steps_ = solver_->state().step;
}

void Simulation::Step() {
  Busy busy(*this);
  CheckUsable();
  UseThreads();
  {
    py::gil_scoped_release free;
    driver_->Step();
    Published();
  }
  if (driver_->status() == RunStatus::kBlewUp) blew_up_ = driver_->message();
  CheckUsable();
}

bool Simulation::StepUntil(RunDriver& driver, double stop, const std::function<void()>& at_stop) {
  bool interrupted = false;
  {
    py::gil_scoped_release free;
    auto checked = std::chrono::steady_clock::now();
    while (solver_->state().time < stop && driver.status() != RunStatus::kBlewUp) {
      const bool landed = driver.Step(stop);
      Published();
      if (landed && at_stop) at_stop();
      const auto now = std::chrono::steady_clock::now();
      if (now - checked < std::chrono::milliseconds(50)) continue;
      checked = now;
      py::gil_scoped_acquire hold;
      if (PyErr_CheckSignals() != 0) {
        interrupted = true;
        break;
      }
    }
  }
  if (driver.status() == RunStatus::kBlewUp) blew_up_ = driver.message();
  return !interrupted;
}

void Simulation::Run(std::optional<double> until) {
  Busy busy(*this);
  CheckUsable();
  const double stop = until.value_or(case_.run.t_end);
  if (!std::isfinite(stop)) throw InputError("until: expected a finite time, s");
  UseThreads();
  if (!StepUntil(*driver_, stop, nullptr)) throw py::error_already_set();
  CheckUsable();
}

void Simulation::Set(const std::string& path, double value) {
  CheckIdle();
  const Key* key = FindKey(path);
  if (key == nullptr) throw InputError(path + ": no such key (droplab.keys() lists them)");
  if (!key->live)
    throw InputError(path +
                     ": cannot change while the case runs; load the case again with it in set=");
  if (!key->range.Contains(value))
    throw InputError(path + ": expected " + key->range.Text() + ", got " + ShowNumber(value));
  ApplyLive(*solver_, *key, value);
}

Case Simulation::Current() const {
  Case now = case_;
  now.params = solver_->params();
  return now;
}

py::object Simulation::Get(const std::string& path) const {
  CheckIdle();
  const std::optional<KeyValue> v = ValueAt(Current(), path);
  if (!v) throw InputError(path + ": no such key in this case (droplab.keys() lists them)");
  return ToPython(*v);
}

py::dict Simulation::Particles() const {
  CheckIdle();
  const State& s = solver_->state();
  const int n = s.size();
  py::array_t<double> x(n), y(n), vx(n), vy(n), rho(n), p(n), cbar(n), curvature(n);
  py::array_t<int> phase(n);
  py::array_t<bool> wall(n);
  py::array_t<double> normal({n, 2});
  auto nm = normal.mutable_unchecked<2>();
  for (int i = 0; i < n; ++i) {
    x.mutable_at(i) = s.pos[i].x();
    y.mutable_at(i) = s.pos[i].y();
    vx.mutable_at(i) = s.vel[i].x();
    vy.mutable_at(i) = s.vel[i].y();
    // A wall particle's rho is a factor of the phase in front of it, not a density.
    rho.mutable_at(i) = s.is_wall(i) ? std::numeric_limits<double>::quiet_NaN() : s.rho[i];
    p.mutable_at(i) = s.pressure[i];
    cbar.mutable_at(i) = s.cbar[i];
    curvature.mutable_at(i) = s.curvature[i];
    phase.mutable_at(i) = s.phase[i];
    wall.mutable_at(i) = s.is_wall(i);
    nm(i, 0) = s.normal[i].x();
    nm(i, 1) = s.normal[i].y();
  }
  py::dict d;
  d["x"] = x, d["y"] = y, d["vx"] = vx, d["vy"] = vy, d["rho"] = rho, d["p"] = p;
  d["phase"] = phase, d["cbar"] = cbar, d["normal"] = normal, d["curvature"] = curvature;
  d["wall"] = wall;
  py::list names;
  for (const Phase& ph : solver_->params().phases) names.append(ph.name);
  d["phase_names"] = names;
  return d;
}

py::tuple Simulation::Measure() const {
  CheckIdle();
  const Diagnostics d = droplab::Measure(*solver_);
  py::dict values, units;
  for (size_t k = 0; k < d.names.size(); ++k) {
    values[py::str(d.names[k])] = d.values[k];
    units[py::str(d.names[k])] = StoredUnit(d.names[k]);
  }
  return py::make_tuple(values, units);
}

py::dict Simulation::Reference() const {
  CheckIdle();
  const Params& p = solver_->params();
  const Diagnostics d = ReferenceAnswers(p, solver_->state().ParticlesOfPhase(p.main_phase));
  py::dict out;
  for (size_t k = 0; k < d.names.size(); ++k) out[py::str(d.names[k])] = d.values[k];
  return out;
}

void Simulation::SaveState(const std::string& path) const {
  CheckIdle();
  WriteStateFile(path, solver_->params(), solver_->state());
}

}  // namespace droplab::python
