#pragma once
// The engine in its own thread, for the interactive application: it steps the solver, applies
// commands between steps (never inside one), and publishes snapshots and a status that other
// threads copy under a short lock. Nothing crosses threads but values.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "app/case/parameter_table.h"
#include "app/case/run_driver.h"
#include "engine/diagnostics.h"
#include "engine/snapshot.h"
#include "engine/solver.h"

namespace droplab {

struct EngineCommand {
  enum Kind { kPause, kResume, kStep, kRunUntil, kReset, kSet };
  EngineCommand(Kind k, double v = 0, std::shared_ptr<const Case> c = nullptr)
      : kind(k), value(v), reset_to(std::move(c)) {}
  // kSet: a live key of the parameter table (app/case/parameter_table.h) to `value`, in its unit.
  EngineCommand(std::string k, double v) : kind(kSet), value(v), key(std::move(k)) {}
  Kind kind;
  double value;  // kRunUntil: the time; kSet: the key's new value
  std::string key;
  std::shared_ptr<const Case> reset_to;  // kReset: the case to start again from
};

struct EngineStatus {
  double time = 0;
  std::int64_t step = 0;
  bool paused = false;
  double steps_per_second = 0;
  std::string error;        // set once the run blew up; the engine then pauses
  Diagnostics diagnostics;  // measured when a snapshot was published (the latest, or one before)
};

class EngineThread {
 public:
  // Starts paused or running; it pauses by itself at time.end. With `publish_while_running`
  // off, snapshots are published only when the engine pauses or single-steps (a lock-step
  // caller needs no more, and the measuring costs a few ms); on, at most every
  // `publish_every` of wall time, with the diagnostics measured anew at most every
  // `measure_every` while running (a snapshot is a copy; measuring fits the interface on a
  // grid, which at 30 a second took a quarter of the engine's time). A pause or a single step
  // publishes both. `threads`: the solver's OpenMP threads, set in the engine's own thread
  // (OpenMP keeps the count per thread); 0 leaves OpenMP's default.
  EngineThread(Case c, bool start_paused, bool publish_while_running = true,
               std::chrono::milliseconds publish_every = std::chrono::milliseconds(10),
               std::chrono::milliseconds measure_every = std::chrono::milliseconds(0),
               int threads = 0);
  ~EngineThread();  // stops and joins

  // Throws std::invalid_argument for a kSet of a key without a live setter.
  void Send(EngineCommand c);
  EngineStatus Status() const;
  // The newest snapshot (a copy); published after every step while paused or single-stepping,
  // and at most every `publish_every` of wall time while running.
  Snapshot LatestSnapshot() const;
  // Waits until the engine has applied every command sent so far and is paused.
  void WaitIdle();
  // The solver's parameters as the engine has them now (a copy).
  Params CurrentParams() const;
  // The case the engine runs: as loaded, with its parameters as the engine has them now.
  Case CurrentCase() const;

 private:
  void Loop();
  void Apply(const EngineCommand& c);
  void Publish(bool force);

  std::unique_ptr<Solver> solver_;  // touched only by the engine thread after start
  RunDriver driver_;                // steps solver_, landing on time.end and run-until times
  mutable std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::deque<EngineCommand> commands_;
  Snapshot latest_;
  Case case_;  // its run's time.end ends the running; its params follow the solver's at Publish
  EngineStatus status_;
  bool paused_;
  bool quit_ = false;
  int pending_steps_ = 0;
  bool republish_ = true;
  bool publish_while_running_;  // the snapshot and status lag the solver: publish before idling
  std::chrono::milliseconds publish_every_, measure_every_;
  int threads_;
  std::optional<double> run_until_;
  std::chrono::steady_clock::time_point last_publish_{}, last_measure_{};
  std::thread thread_;
};

}  // namespace droplab
