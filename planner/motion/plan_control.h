#pragma once
// Cancellation, deadline and progress reporting for long motion-planning calls.

#include <time.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <limits>
#include <string_view>

namespace attache::motion {

/// What a long call checks between units of work. Copyable; the token it points to must outlive
/// the call. Progress callbacks run on the calling thread (never from worker threads), at most a
/// few times per second of work.
struct PlanControl {
  using Clock = std::chrono::steady_clock;

  /// Set to true from any thread to cancel; the call returns Cancelled soon after.
  const std::atomic<bool>* cancel = nullptr;
  /// Wall-clock limit; the call returns TimedOut when it passes. Load-dependent: meant for a
  /// run's own time limit (--time-limit), not for a per-call safety limit.
  Clock::time_point deadline = Clock::time_point::max();
  /// Process CPU-time limit [s of CLOCK_PROCESS_CPUTIME_ID, i.e. the CPU time of all of the
  /// process's threads since it started]; the call returns TimedOut when the process has used
  /// that much. Unlike the wall clock it does not advance while the process waits for a core,
  /// so machine load does not bring it closer (worker threads of the same process do: it counts
  /// their CPU too). Infinity (default): none. Set it with with_cpu_budget().
  double cpu_deadline = std::numeric_limits<double>::infinity();
  /// phase: short name ("roadmap", "search", ...); fraction in [0, 1] of that phase, or < 0 when
  /// the amount of work is not known in advance.
  std::function<void(std::string_view phase, double fraction)> progress;
  /// Deterministic limit: true once the call has used up its work budget (set by the planner
  /// from QueryOptions::work_budget). It is evaluated only between units of work whose count
  /// does not depend on timing, so a call cut by it ends at the same point on every run.
  std::function<bool()> out_of_work;

  bool cancelled() const { return cancel != nullptr && cancel->load(std::memory_order_relaxed); }
  /// True once the wall deadline or the CPU deadline has passed. Reads each clock that is set
  /// once per call (the CPU clock is a clock_gettime system call, ~0.1-1 us), so callers poll it
  /// between units of work as before, not in inner loops.
  bool expired() const {
    if (deadline != Clock::time_point::max() && Clock::now() >= deadline) return true;
    return cpu_deadline != std::numeric_limits<double>::infinity() &&
           process_cpu_seconds() >= cpu_deadline;
  }
  bool work_exhausted() const { return out_of_work && out_of_work(); }
  bool should_stop() const { return cancelled() || work_exhausted() || expired(); }
  void report(std::string_view phase, double fraction) const {
    if (progress) progress(phase, fraction);
  }
  /// A copy whose deadline is the earlier of this one's and now + seconds.
  PlanControl with_budget(double seconds) const {
    PlanControl c = *this;
    if (seconds > 0) {
      const auto d = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double>(seconds));
      if (d < c.deadline) c.deadline = d;
    }
    return c;
  }
  /// A copy whose CPU deadline is the earlier of this one's and the process's CPU time now +
  /// seconds (seconds <= 0: unchanged). The limit a per-call safety bound should use: a call cut
  /// by it used that much CPU, whatever the load.
  PlanControl with_cpu_budget(double seconds) const {
    PlanControl c = *this;
    if (seconds > 0) {
      const double d = process_cpu_seconds() + seconds;
      if (d < c.cpu_deadline) c.cpu_deadline = d;
    }
    return c;
  }
  /// CPU time used by this process so far [s] (CLOCK_PROCESS_CPUTIME_ID; 0 if unavailable).
  static double process_cpu_seconds() {
    timespec ts{};
    if (clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts) != 0) return 0.0;
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  }
};

}  // namespace attache::motion
