#pragma once
// Snapshots handed from the engine thread to the render thread by value, a few at most in
// flight: the engine waits when the renderer falls behind, so memory stays bounded and no
// frame is dropped. Close() ends the stream; Pop() then drains what is left.
#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>

#include "engine/snapshot.h"

namespace droplab {

class SnapshotQueue {
 public:
  explicit SnapshotQueue(size_t capacity) : capacity_(capacity) {}
  void Push(Snapshot s) {
    std::unique_lock lock(mutex_);
    space_.wait(lock, [&] { return items_.size() < capacity_ || closed_; });
    if (closed_) return;
    items_.push_back(std::move(s));
    ready_.notify_one();
  }
  std::optional<Snapshot> Pop() {
    std::unique_lock lock(mutex_);
    ready_.wait(lock, [&] { return !items_.empty() || closed_; });
    if (items_.empty()) return std::nullopt;
    Snapshot s = std::move(items_.front());
    items_.pop_front();
    space_.notify_one();
    return s;
  }
  void Close() {
    std::lock_guard lock(mutex_);
    closed_ = true;
    ready_.notify_all();
    space_.notify_all();
  }

 private:
  std::mutex mutex_;
  std::condition_variable ready_, space_;
  std::deque<Snapshot> items_;
  size_t capacity_;
  bool closed_ = false;
};

}  // namespace droplab
