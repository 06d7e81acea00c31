#include "app/case/run_driver.h"

#include <atomic>
#include <csignal>
#include <cstdio>

namespace droplab {
namespace {

// Set by the handler and read by whichever thread steps the solver (record steps it in its
// own thread): an atomic, and one that needs no lock, so it is safe in a signal handler.
std::atomic<int> g_interrupts{0};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void OnInterrupt(int) {
  if (g_interrupts.fetch_add(1) > 0) {
    std::signal(SIGINT, SIG_DFL);
    std::raise(SIGINT);
  }
}

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

const char* RunStatusName(RunStatus s) {
  switch (s) {
    case RunStatus::kDone:
      return "done";
    case RunStatus::kInterrupted:
      return "interrupted";
    case RunStatus::kBlewUp:
      return "blew_up";
  }
  return "";
}

int ExitCode(RunStatus s) {
  switch (s) {
    case RunStatus::kDone:
      return 0;
    case RunStatus::kInterrupted:
      return 130;
    case RunStatus::kBlewUp:
      return 3;
  }
  return kExitError;
}

InterruptGuard::InterruptGuard() {
  g_interrupts = 0;
  previous_ = std::signal(SIGINT, OnInterrupt);
}

InterruptGuard::~InterruptGuard() {
  // The handler before: the default in a program, Python's in the module (which turns Ctrl-C
  // into KeyboardInterrupt).
  std::signal(SIGINT, previous_ == SIG_ERR ? SIG_DFL : previous_);
  g_interrupts = 0;  // a Ctrl-C is an answer to the run it stopped, not to the next one
}

bool InterruptGuard::Interrupted() { return g_interrupts > 0; }

ProgressLine::ProgressLine(std::string name, const Solver& solver, double t_end)
    : name_(std::move(name)),
      solver_(solver),
      t_end_(t_end),
      t_start_(solver.state().time),
      step_start_(solver.state().step),
      start_(Clock::now()) {}

void ProgressLine::Update() {
  const double wall = Since(start_);
  if (wall - last_ < 1.0) return;
  last_ = wall;
  written_ = true;
  const State& s = solver_.state();
  const double done = (s.time - t_start_) / (t_end_ - t_start_);
  std::fprintf(stderr, "\r%s: t = %.4g s of %.4g (%3.0f %%), %.0f steps/s, %.0f s left   ",
               name_.c_str(), s.time, t_end_, 100 * done, (s.step - step_start_) / wall,
               done > 0 ? wall * (1 - done) / done : 0.0);
}

void ProgressLine::Finish() {
  if (written_) std::fprintf(stderr, "\n");
  written_ = false;
}

RunDriver::RunDriver(Solver& solver, double interval, double t_end)
    : solver_(&solver),
      t_end_(t_end),
      stops_(interval > 0 ? interval : t_end, t_end, kStopTolerance * solver.limits().Min()) {}

bool RunDriver::AtEnd() const { return solver_->state().time >= t_end_; }

bool RunDriver::Step(double until) {
  if (status_ == RunStatus::kBlewUp) return false;
  double stop =
      AtEnd() ? std::numeric_limits<double>::infinity() : stops_.NextAfter(solver_->state().time);
  const bool limited = until < stop;
  if (limited) stop = until;
  if (auto err = solver_->Step(stop)) {
    status_ = RunStatus::kBlewUp;
    message_ = *err;
    return false;
  }
  return !limited && solver_->state().time >= stop;
}

RunStatus RunDriver::Run(const std::function<void()>& at_stop, ProgressLine* progress) {
  at_stop();
  while (!AtEnd() && status_ != RunStatus::kBlewUp) {
    if (InterruptGuard::Interrupted()) {
      status_ = RunStatus::kInterrupted;
      message_ = "stopped by SIGINT at t = " + std::to_string(solver_->state().time) + " s";
      break;
    }
    if (Step()) at_stop();
    if (progress) progress->Update();
  }
  if (progress) progress->Finish();
  return status_;
}

}  // namespace droplab
