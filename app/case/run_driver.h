#pragma once
// How a case is taken through time. `droplab run` (and `validate`, which runs through RunCase),
// `droplab record` and the interactive application's engine thread all step the solver through
// a RunDriver, so the stop times, the progress line, Ctrl-C, what a blow-up does and the exit
// codes are decided here, once.
#include <chrono>
#include <functional>
#include <limits>
#include <string>

#include "engine/output_times.h"
#include "engine/solver.h"

namespace droplab {

// How a run ended; summary.json writes it as "done", "interrupted" or "blew_up".
enum class RunStatus { kDone, kInterrupted, kBlewUp };
const char* RunStatusName(RunStatus s);

// Exit codes of every command: 0 done; 1 bad input (refused before any work, nothing written) or
// an output that could not be written; 3 the run blew up; 130 stopped by Ctrl-C (as a shell
// reports SIGINT).
inline constexpr int kExitError = 1;
int ExitCode(RunStatus s);

// While one is alive, Ctrl-C (SIGINT) does not kill the process but asks every RunDriver to stop
// after its current step, so the files and movies being written are closed and valid. A second
// Ctrl-C kills as usual, for a program that does not come back.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  static bool Interrupted();  // since this guard was made; false when none is alive

 private:
  void (*previous_)(int) = nullptr;  // the handler it replaced, put back when it goes
};

// A one-line progress report on stderr, rewritten at most once a second: simulated time, share
// done, steps per second and the wall time left at the pace so far.
class ProgressLine {
 public:
  ProgressLine(std::string name, const Solver& solver, double t_end);
  void Update();
  void Finish();  // ends the line, if one was written

 private:
  std::string name_;
  const Solver& solver_;
  double t_end_;
  double t_start_;
  long long step_start_;
  std::chrono::steady_clock::time_point start_;
  double last_ = 0;
  bool written_ = false;
};

class RunDriver {
 public:
  // Lands exactly on every k * `interval` (the outputs of run, the frames of record) and on
  // `t_end` (time.end); `interval` 0 lands only on t_end. Past t_end (the interactive
  // application may single-step on) only `until` limits a step.
  RunDriver(Solver& solver, double interval, double t_end);

  // One step, never past the next stop time nor `until`. Returns true when the step landed on a
  // stop time. A step that blows up sets status() to kBlewUp and message() to what happened and
  // when; from then on the state is that of the failed step, and Step refuses to go on.
  bool Step(double until = std::numeric_limits<double>::infinity());

  // Steps to time.end, calling `at_stop` at the start and at every stop time; stops early at
  // Ctrl-C (with an InterruptGuard alive) or a blow-up. `progress` may be null.
  RunStatus Run(const std::function<void()>& at_stop, ProgressLine* progress);

  bool AtEnd() const;
  RunStatus status() const { return status_; }
  const std::string& message() const { return message_; }
  const Solver& solver() const { return *solver_; }

 private:
  Solver* solver_;
  double t_end_;
  OutputTimes stops_;
  RunStatus status_ = RunStatus::kDone;
  std::string message_;
};

}  // namespace droplab
