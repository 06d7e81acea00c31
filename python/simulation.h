#pragma once
// A case stepped from Python: the solver and the command line's RunDriver, so that a simulation
// run to time.end lands on the same output times, and writes the same bytes, as `droplab run`;
// frames and films of it drawn as `droplab record` draws them (filming.cpp).
#include <pybind11/numpy.h>

#include <array>
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "app/case/run_driver.h"
#include "app/interactive/record_view.h"
#include "bindings.h"
#include "engine/solver.h"

namespace droplab {
class FrameRenderer;
}

namespace droplab::python {

// A run that blew up; its message gives the time and the step.
struct SimulationError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Where a film goes: an MP4 file (a path ending in .mp4) or a folder of PNG frames.
struct Film {
  std::string path;
  std::optional<double> until, frame_dt;
  Look look;
  std::optional<WorldRect> zoom;
  int fps = 30;
};

class Simulation {
 public:
  Simulation(const LoadedCase& c, int threads, const std::string& restart);
  ~Simulation();

  void Step();
  // Steps until `until` (time.end if not given), landing on it; Ctrl-C is checked between
  // steps, about every 50 ms of wall time, and raises KeyboardInterrupt with the simulation
  // usable.
  void Run(std::optional<double> until);
  void Set(const std::string& path, double value);
  py::object Get(const std::string& path) const;
  py::dict Particles() const;
  py::tuple Measure() const;  // (values, units) of the case's diagnostics now
  py::dict Reference() const;
  void SaveState(const std::string& path) const;

  // filming.cpp: the state drawn as droplab record draws it, H x W x 3; and a film from here to
  // film.until at every k * frame_dt, as droplab record makes it. Returns the frames written.
  py::array_t<std::uint8_t> Frame(const Look& look, std::optional<WorldRect> zoom);
  long long Record(const Film& film);

  // Readable from another Python thread while Run goes on (it holds no GIL then).
  double time() const { return time_; }
  long long steps() const { return steps_; }
  double last_dt() const { return solver_->last_dt(); }
  int size() const { return solver_->state().size(); }
  const Case& loaded() const { return case_; }
  // The case as it runs now: as loaded, with the parameters the live keys have changed.
  Case Current() const;

 private:
  // Only time and steps may be read while another Python thread runs the simulation; the rest
  // is refused until it returns, and so is a second run. Set and checked with the GIL held, so
  // no two Python threads race on it.
  struct Busy {
    explicit Busy(Simulation& s);
    ~Busy() { sim.running_ = false; }
    Simulation& sim;
  };
  void CheckIdle() const;
  void CheckUsable() const;  // throws SimulationError once the run has blown up
  void UseThreads() const;
  void Published();
  // Steps with `driver` until `stop`, calling at_stop(true) where a step lands on one of its
  // stop times; false when Ctrl-C stopped it (the Python error is set then). GIL released.
  bool StepUntil(RunDriver& driver, double stop, const std::function<void()>& at_stop);
  FrameRenderer& RendererOf(int width, int height);
  View ViewOf(const Look& look, std::optional<WorldRect> zoom) const;

  Case case_;
  int threads_;
  std::unique_ptr<Solver> solver_;
  std::unique_ptr<RunDriver> driver_;
  std::unique_ptr<FrameRenderer> renderer_;
  std::array<int, 2> renderer_size_{0, 0};
  std::atomic<double> time_ = 0;
  std::atomic<long long> steps_ = 0;
  bool running_ = false;
  std::string blew_up_;  // what happened, once a step blew up (under any driver)
};

}  // namespace droplab::python
