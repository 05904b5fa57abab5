#pragma once
// Certified shortcutting of piecewise-straight joint-space paths: two random points on the path
// (on segment interiors as well as vertices) are joined by a straight segment if that segment
// certifies in every geometry group; the stretch between them is dropped. The kept pieces are
// sub-segments of already certified segments, so the result stays certified end to end.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "planner/motion/path_checker.h"
#include "planner/motion/plan_control.h"

namespace attache::motion {

struct ShortcutOptions {
  /// Random shortcut trials. Each costs two clearance evaluations and a segment certification,
  /// as much as a short query: 30 keep paths short (bench_motion) at half the former cost.
  int max_attempts = 30;
  int max_failures_in_row = 10;  ///< stop early when the path stopped improving
  std::uint64_t seed = 1;
};

struct ShortcutStats {
  int attempts = 0;
  int accepted = 0;
  double length_before = 0, length_after = 0;
};

/// Shortens `path` (>= 2 configurations, already certified) in place. Deterministic for a seed.
ShortcutStats shortcut_path(std::vector<Eigen::VectorXd>& path, PathChecker& checker,
                            const ShortcutOptions& options, const PlanControl& control);

/// Joint-space length of a piecewise-straight path.
double path_length(const std::vector<Eigen::VectorXd>& path);

}  // namespace attache::motion
