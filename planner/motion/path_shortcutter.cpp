#include "planner/motion/path_shortcutter.h"

#include <algorithm>
#include <cassert>
#include <random>

namespace attache::motion {

namespace {

/// Where on a shortcut the quick validity probe goes (fraction from its first end).
constexpr double kProbeAt = 0.5;

/// Uniform in [0, 1) from 53 random bits (portable, unlike std::uniform_real_distribution).
double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

struct PathPoint {
  std::size_t segment;  ///< index of the segment's first vertex
  double fraction;      ///< in [0, 1)
};

PathPoint locate(const std::vector<double>& cumulative, double u) {
  const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), u);
  std::size_t seg = static_cast<std::size_t>(it - cumulative.begin());
  seg = std::clamp<std::size_t>(seg == 0 ? 0 : seg - 1, 0, cumulative.size() - 2);
  const double len = cumulative[seg + 1] - cumulative[seg];
  return {seg, len > 0 ? std::clamp((u - cumulative[seg]) / len, 0.0, 1.0) : 0.0};
}

}  // namespace

double path_length(const std::vector<Eigen::VectorXd>& path) {
  double total = 0;
  for (std::size_t i = 1; i < path.size(); ++i) total += (path[i] - path[i - 1]).norm();
  return total;
}

ShortcutStats shortcut_path(std::vector<Eigen::VectorXd>& path, PathChecker& checker,
                            const ShortcutOptions& options, const PlanControl& control) {
  assert(options.min_relative_gain >= 0 && options.min_relative_gain < 1);
  ShortcutStats stats;
  stats.length_before = stats.length_after = path_length(path);
  if (path.size() < 3) return stats;
  std::mt19937_64 rng(options.seed);
  const int limit_before = checker.evaluation_limit();
  checker.set_evaluation_limit(options.max_evaluations);
  int failures = 0;
  GroupClearance c1, c2;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(path.front().size());
  Eigen::VectorXd probe(path.front().size());
  for (int attempt = 0; attempt < options.max_attempts && path.size() >= 3; ++attempt) {
    if (failures >= options.max_failures_in_row || control.should_stop()) break;
    std::vector<double> cumulative{0.0};
    for (std::size_t i = 1; i < path.size(); ++i) {
      cumulative.push_back(cumulative.back() + (path[i] - path[i - 1]).norm());
    }
    const double total = cumulative.back();
    double u1 = uniform01(rng) * total, u2 = uniform01(rng) * total;
    if (u1 > u2) std::swap(u1, u2);
    ++stats.attempts;
    const PathPoint a = locate(cumulative, u1), b = locate(cumulative, u2);
    if (a.segment == b.segment) {
      ++failures;
      continue;
    }
    const Eigen::VectorXd p1 =
        path[a.segment] + a.fraction * (path[a.segment + 1] - path[a.segment]);
    const Eigen::VectorXd p2 =
        path[b.segment] + b.fraction * (path[b.segment + 1] - path[b.segment]);
    if ((p2 - p1).norm() > (1.0 - options.min_relative_gain) * (u2 - u1)) {
      ++failures;
      continue;
    }
    // Quick reject: most failing shortcuts cut through an obstacle near their middle, and a
    // validity-only check of one configuration is far cheaper than resolving both ends'
    // bounds for the whole segment. (Acceptance still needs the full certification below.)
    probe = p1 + kProbeAt * (p2 - p1);
    if (!checker.clearance(probe, c1, zero)) {
      ++failures;
      ++stats.rejected_early;
      continue;
    }
    // Bounds only as far as this one segment needs.
    const Eigen::VectorXd abs_dq = (p2 - p1).cwiseAbs();
    if (!checker.clearance(p1, c1, abs_dq) || !checker.clearance(p2, c2, abs_dq) ||
        !checker.certify(p1, c1, p2, c2)) {
      ++failures;
      continue;
    }
    // Keep path[0..a.segment], p1 (unless it is that vertex), p2 (which is path[b.segment]
    // when b.fraction == 0), then path[b.segment+1..].
    std::vector<Eigen::VectorXd> next(path.begin(), path.begin() + a.segment + 1);
    if (a.fraction > 0) next.push_back(p1);
    next.push_back(p2);
    next.insert(next.end(), path.begin() + b.segment + 1, path.end());
    path.swap(next);
    ++stats.accepted;
    failures = 0;
  }
  checker.set_evaluation_limit(limit_before);
  stats.length_after = path_length(path);
  return stats;
}

}  // namespace attache::motion
