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
  /// Random shortcut trials. Each accepted one costs two clearance evaluations and a long
  /// segment certification, as much as a short query. On reused tables roadmaps (bench_motion,
  /// 2026-12-16) 12 / 4 gave paths ~7 % longer than 30 / 10 at a quarter of the query time
  /// (shortcutting was ~70 % of a reused-roadmap query).
  int max_attempts = 12;
  int max_failures_in_row = 4;  ///< stop early when the path stopped improving
  /// A shortcut must save at least this fraction of the stretch of the path it replaces (not of
  /// the whole path) to be certified; a trial below counts as a failure toward
  /// max_failures_in_row. In [0, 1) (asserted by shortcut_path). Certifying a long shortcut costs
  /// about as much however little it saves: on the tables queries of bench_motion (2026-12-17) half
  /// of the accepted shortcuts saved under 1 % of the path and took 40 % of the shortcutting CPU.
  /// At 0.02 (instead of 0.001) the configuration evaluations of the tables / dexterity home
  /// queries drop 21 / 38 %, paths grow 0.1-1.8 %.
  double min_relative_gain = 0.02;
  /// Midpoints per geometry group one shortcut may need; a shortcut grazing the safety distance
  /// is dropped instead (one took 22 000 evaluations in the dexterity scene).
  int max_evaluations = 400;
  std::uint64_t seed = 1;
};

struct ShortcutStats {
  int attempts = 0;
  int accepted = 0;
  int rejected_early = 0;  ///< by the validity probe, before certification
  double length_before = 0, length_after = 0;
};

/// Shortens `path` (>= 2 configurations, already certified) in place. Deterministic for a seed.
ShortcutStats shortcut_path(std::vector<Eigen::VectorXd>& path, PathChecker& checker,
                            const ShortcutOptions& options, const PlanControl& control);

/// Joint-space length of a piecewise-straight path.
double path_length(const std::vector<Eigen::VectorXd>& path);

}  // namespace attache::motion
