#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

namespace attache::integrated {

/// The stop flag handed to the manipulation library while the search runs. The symbolic search
/// checks its time limit only between expansions, so a geometric call in progress (the initial
/// roadmap build, a motion query) would otherwise run to its end and overrun the limit; this
/// flag is raised when the caller's cancel flag is set or the deadline passes, and every motion
/// query polls it.
///
/// Thread-safety: construct and destroy on the planning thread; flag() may be read from any
/// thread while the object lives. The destructor stops and joins the watcher thread.
class ModuleStopper {
 public:
  using Clock = std::chrono::steady_clock;

  /// @param cancel  caller's flag (may be null); it must outlive this object.
  /// @param time_limit_seconds  <= 0: no deadline.
  /// @param start  the moment the time limit counts from.
  /// @param on_cancel  called once, from the watcher thread, when the caller's flag is seen
  ///   (e.g. to cancel the symbolic search, which otherwise looks at the caller's flag only at
  ///   its progress reports, every 0.25 s); must be thread-safe.
  ModuleStopper(const std::atomic<bool>* cancel, double time_limit_seconds, Clock::time_point start,
                std::function<void()> on_cancel = {});
  ~ModuleStopper();
  ModuleStopper(const ModuleStopper&) = delete;
  ModuleStopper& operator=(const ModuleStopper&) = delete;

  const std::atomic<bool>* flag() const { return &stop_; }
  /// Whether the deadline (not the caller) raised the flag.
  bool deadline_passed() const { return deadline_passed_.load(); }

 private:
  void watch();

  const std::atomic<bool>* cancel_;
  const bool has_deadline_;
  const Clock::time_point deadline_;
  const std::function<void()> on_cancel_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> deadline_passed_{false};
  std::mutex mutex_;
  std::condition_variable wake_;
  bool finished_ = false;
  std::thread watcher_;
};

}  // namespace attache::integrated
