#pragma once
// Cooperative stop for grounding (internal to the grounder): the grounding loops call poll() once
// per unit of work (a join step, an enumerated binding, an instantiated candidate); every
// kPollStride calls it reads the clock and the cancellation token and, when the deadline has
// passed or the token is set, throws GroundingStopped, which ground() turns into a status.
// Unwinding is the only way out of the deeply recursive joins without threading a flag through
// every return path; the exception never leaves the grounder.

#include <chrono>

#include "planner/symbolic/search_common.h"

namespace attache::symbolic {

/// Why grounding stopped early.
enum class GroundingStatus {
  Complete,
  TimedOut,
  Cancelled,
};

const char* to_string(GroundingStatus s);

/// Limits of one grounding run. Neither is owned.
struct GroundingLimits {
  /// Deadline; time_point::max() = none.
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  const CancellationToken* cancel = nullptr;  ///< may be null

  /// A deadline `seconds` from now (<= 0: none).
  static GroundingLimits from_now(double seconds, const CancellationToken* cancel);
};

/// Thrown by GroundingInterrupt::check(); caught by ground().
struct GroundingStopped {
  GroundingStatus status;
};

class GroundingInterrupt {
 public:
  /// Polls between clock reads. A unit of work costs at least ~50 ns, so the clock (~25 ns) is
  /// read at most every ~50 µs of grounding while the overhead stays well below 1 %.
  static constexpr int kPollStride = 1024;

  GroundingInterrupt() = default;
  explicit GroundingInterrupt(const GroundingLimits& limits) : limits_(limits) {}

  /// Cheap: a decrement, and every kPollStride calls check().
  void poll() {
    if (--countdown_ > 0) return;
    countdown_ = kPollStride;
    check();
  }

  /// Throws GroundingStopped when the token is set or the deadline has passed.
  void check() const {
    if (limits_.cancel != nullptr && limits_.cancel->cancelled()) {
      throw GroundingStopped{GroundingStatus::Cancelled};
    }
    if (limits_.deadline != std::chrono::steady_clock::time_point::max() &&
        std::chrono::steady_clock::now() >= limits_.deadline) {
      throw GroundingStopped{GroundingStatus::TimedOut};
    }
  }

 private:
  GroundingLimits limits_;
  int countdown_ = kPollStride;
};

}  // namespace attache::symbolic
