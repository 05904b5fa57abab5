#pragma once
// Cancellation, deadline and progress reporting for long motion-planning calls.

#include <atomic>
#include <chrono>
#include <functional>
#include <string_view>

namespace attache::motion {

/// What a long call checks between units of work. Copyable; the token it points to must outlive
/// the call. Progress callbacks run on the calling thread (never from worker threads), at most a
/// few times per second of work.
struct PlanControl {
  using Clock = std::chrono::steady_clock;

  /// Set to true from any thread to cancel; the call returns Cancelled soon after.
  const std::atomic<bool>* cancel = nullptr;
  /// Wall-clock limit; the call returns TimedOut when it passes.
  Clock::time_point deadline = Clock::time_point::max();
  /// phase: short name ("roadmap", "search", ...); fraction in [0, 1] of that phase, or < 0 when
  /// the amount of work is not known in advance.
  std::function<void(std::string_view phase, double fraction)> progress;
  /// Deterministic limit: true once the call has used up its work budget (set by the planner
  /// from QueryOptions::work_budget). It is evaluated only between units of work whose count
  /// does not depend on timing, so a call cut by it ends at the same point on every run.
  std::function<bool()> out_of_work;

  bool cancelled() const { return cancel != nullptr && cancel->load(std::memory_order_relaxed); }
  bool expired() const { return deadline != Clock::time_point::max() && Clock::now() >= deadline; }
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
};

}  // namespace attache::motion
