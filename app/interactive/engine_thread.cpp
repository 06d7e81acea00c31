#include "app/interactive/engine_thread.h"

#include <omp.h>

#include <chrono>
#include <limits>
#include <stdexcept>

#include "app/case/parameter_table.h"

namespace droplab {
namespace {
using Clock = std::chrono::steady_clock;
}

EngineThread::EngineThread(Case c, bool start_paused, bool publish_while_running,
                           std::chrono::milliseconds publish_every,
                           std::chrono::milliseconds measure_every, int threads)
    : solver_(std::make_unique<Solver>(c.params)),
      driver_(*solver_, 0, c.run.t_end),
      case_(std::move(c)),
      paused_(start_paused),
      publish_while_running_(publish_while_running),
      publish_every_(publish_every),
      measure_every_(measure_every),
      threads_(threads) {
  latest_ = TakeSnapshot(*solver_);
  status_.paused = paused_;
  thread_ = std::thread([this] { Loop(); });
}

EngineThread::~EngineThread() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void EngineThread::Send(EngineCommand c) {
  if (c.kind == EngineCommand::kSet) {
    const Key* key = FindKey(c.key);
    if (key == nullptr || !key->live)
      throw std::invalid_argument(c.key + " is not a key that can change while the case runs");
  }
  {
    std::lock_guard lock(mutex_);
    commands_.push_back(std::move(c));
  }
  wake_.notify_all();
}

EngineStatus EngineThread::Status() const {
  std::lock_guard lock(mutex_);
  return status_;
}

Snapshot EngineThread::LatestSnapshot() const {
  std::lock_guard lock(mutex_);
  return latest_;
}

Params EngineThread::CurrentParams() const {
  std::lock_guard lock(mutex_);
  return case_.params;
}

Case EngineThread::CurrentCase() const {
  std::lock_guard lock(mutex_);
  return case_;
}

void EngineThread::WaitIdle() {
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [&] {
    return commands_.empty() && paused_ && pending_steps_ == 0 && !republish_ && !run_until_;
  });
}

void EngineThread::Apply(const EngineCommand& c) {
  switch (c.kind) {
    case EngineCommand::kPause:
      if (!paused_) republish_ = true;  // what the engine shows must be where it stopped
      paused_ = true;
      break;
    case EngineCommand::kResume:
      paused_ = false;
      break;
    case EngineCommand::kStep:
      ++pending_steps_;
      break;
    case EngineCommand::kRunUntil:
      run_until_ = c.value;
      paused_ = false;
      break;
    case EngineCommand::kReset:
      case_ = *c.reset_to;
      solver_ = std::make_unique<Solver>(case_.params);
      driver_ = RunDriver(*solver_, 0, case_.run.t_end);
      republish_ = true;
      status_.error.clear();
      run_until_.reset();
      pending_steps_ = 0;
      paused_ = true;
      break;
    case EngineCommand::kSet:
      ApplyLive(*solver_, *FindKey(c.key), c.value);  // checked by Send
      republish_ = true;
      break;
  }
}

void EngineThread::Publish(bool force) {
  const auto now = Clock::now();
  if (!force && now - last_publish_ < publish_every_) return;
  last_publish_ = now;
  const bool measure = force || now - last_measure_ >= measure_every_;
  Snapshot snap = TakeSnapshot(*solver_);  // copied outside the lock, swapped in under it
  Diagnostics d;
  if (measure) {
    d = Measure(*solver_);
    last_measure_ = now;
  }
  std::lock_guard lock(mutex_);
  latest_ = std::move(snap);
  if (measure) status_.diagnostics = std::move(d);
  case_.params = solver_->params();
}

void EngineThread::Loop() {
  if (threads_ > 0) omp_set_num_threads(threads_);
  auto window_start = Clock::now();
  std::int64_t window_steps = 0;
  for (;;) {
    bool step_once = false, publish = false;
    {
      std::unique_lock lock(mutex_);
      // Commands are applied here, between steps, in the order they were sent.
      while (!commands_.empty()) {
        Apply(commands_.front());
        commands_.pop_front();
      }
      if (quit_) return;
      const double t = solver_->state().time, t_end = case_.run.t_end;
      if (run_until_ && t >= *run_until_) {
        run_until_.reset();
        paused_ = true;
        republish_ = true;
      }
      if (!paused_ && t >= t_end) {
        run_until_.reset();  // a run until past the end ends at the end
        paused_ = true;
        republish_ = true;
      }
      status_.time = t;
      status_.step = solver_->state().step;
      status_.paused = paused_;
      publish = republish_;
      if (!publish) {
        if (pending_steps_ > 0) {
          // Not idle until the step is taken and published: WaitIdle must not return between.
          --pending_steps_;
          republish_ = true;
          step_once = true;
        } else if (paused_) {
          idle_.notify_all();
          wake_.wait(lock, [&] { return quit_ || !commands_.empty(); });
          continue;
        }
      }
    }
    if (publish) {
      Publish(true);
      std::lock_guard lock(mutex_);
      republish_ = false;
      continue;
    }
    driver_.Step(step_once || !run_until_ ? std::numeric_limits<double>::infinity() : *run_until_);
    if (driver_.status() == RunStatus::kBlewUp) {
      // The driver steps a blown-up state no further; what was asked of it is over.
      std::lock_guard lock(mutex_);
      status_.error = driver_.message();
      paused_ = true;
      run_until_.reset();
      pending_steps_ = 0;
      republish_ = true;
    }
    ++window_steps;
    const double elapsed = std::chrono::duration<double>(Clock::now() - window_start).count();
    if (elapsed >= 0.5) {
      std::lock_guard lock(mutex_);
      status_.steps_per_second = window_steps / elapsed;
      window_start = Clock::now();
      window_steps = 0;
    }
    if (!step_once && publish_while_running_) Publish(false);
  }
}

}  // namespace droplab
