#pragma once
// `--memory-limit MB` for plan (both modes) and batch's runs: a watchdog thread that reads the
// process's resident set size every kMemoryPollSeconds and, once it exceeds the limit, calls
// `on_exceeded` (which cancels the planner). The command then reports the limit and exits with
// ExitCode::ResourceLimit (3) instead of running into std::bad_alloc or the OOM killer.
//
// Why not setrlimit(RLIMIT_AS): a failed allocation then throws std::bad_alloc wherever it
// happens, including in roadmap worker threads (std::terminate), and address-space limits break
// sanitizer builds, which reserve terabytes of shadow memory. Cancellation is cooperative and
// already honoured by every planner; the cost is an overshoot of at most what the planner
// allocates between two polls plus its cancellation latency.
//
// Phases that do not poll cancellation (the symbolic planner's grounding, for one) would run on
// regardless, so if planning has not returned kMemoryGraceSeconds after the limit tripped, the
// watchdog writes the message to stderr itself and ends the process with exit code 3 (no output
// file exists yet at that point: outputs are written only after planning).

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

namespace attache::cli {

constexpr double kMemoryPollSeconds = 0.01;
/// Longer than the planners' cancellation latency (tens of ms; 1-3 s on a machine at load 20).
constexpr double kMemoryGraceSeconds = 3.0;

/// Resident set size of this process in bytes (/proc/self/statm); 0 if unavailable.
/// Allocation-free and async-signal-safe.
std::size_t resident_set_bytes();

class MemoryLimit {
 public:
  /// `megabytes` <= 0: no limit (no thread). `on_exceeded` runs once, on the watchdog thread.
  MemoryLimit(double megabytes, std::function<void()> on_exceeded);
  ~MemoryLimit();  ///< stops and joins the watchdog
  MemoryLimit(const MemoryLimit&) = delete;
  MemoryLimit& operator=(const MemoryLimit&) = delete;

  bool exceeded() const { return exceeded_.load(); }
  /// The resident set size that tripped the limit (0 if it did not).
  std::size_t exceeded_at_bytes() const { return exceeded_at_.load(); }
  /// "memory limit of 512 MB reached (resident set 530.2 MB)".
  std::string message() const;

 private:
  void watch();

  double megabytes_;
  std::size_t limit_bytes_;
  std::function<void()> on_exceeded_;
  std::atomic<bool> exceeded_{false};
  std::atomic<std::size_t> exceeded_at_{0};
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace attache::cli
