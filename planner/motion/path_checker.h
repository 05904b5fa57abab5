#pragma once
// Certification of configurations and segments that are not roadmap elements (start/goal
// connections, approach and lift motions, shortcuts) against every geometry group of a query:
// the roadmap's static model plus the query's dynamic factors.

#include <Eigen/Core>
#include <vector>

#include "planner/motion/dynamic_factor.h"
#include "planner/motion/roadmap.h"

namespace attache::motion {

/// Clearance bounds of one configuration, per group (static first, then factors in order).
struct GroupClearance {
  std::vector<std::vector<double>> eta;
};

/// Not thread-safe; borrows the roadmap and factors for one query.
class PathChecker {
 public:
  PathChecker(Roadmap& roadmap, std::vector<DynamicFactor*> factors, bool include_static = true)
      : roadmap_(roadmap), factors_(std::move(factors)), include_static_(include_static) {}

  /// Certified valid in every group; fills `out` for later segment checks (bounds resolved to
  /// each group's default margin, enough for roadmap-length edges).
  bool clearance(const Eigen::VectorXd& q, GroupClearance& out);
  /// The same, resolving bounds only as far as straight motions from q of at most |Δq| = abs_dq
  /// (per joint) need: pair P up to s + λ_P(abs_dq) / 2 (EdgeCertifier::clearance_for_motion).
  /// A zero abs_dq checks validity only (every pair > s), which is far cheaper near obstacles
  /// than resolving a margin.
  bool clearance(const Eigen::VectorXd& q, GroupClearance& out, const Eigen::VectorXd& abs_dq);
  /// clearance(q, out) for the roadmap node at q: its static bounds and each factor's cached
  /// node bounds, computed only where not known yet (a start or goal that earlier queries made
  /// a node, e.g. the scene's initial configuration).
  bool node_clearance(int node, GroupClearance& out);
  /// Certifies the straight segment in every group (clearances from clearance()).
  bool certify(const Eigen::VectorXd& q_a, const GroupClearance& c_a, const Eigen::VectorXd& q_b,
               const GroupClearance& c_b);
  /// Every vertex valid and every segment certified.
  bool certify_path(const std::vector<Eigen::VectorXd>& path);
  /// Validity probes (clearance with |Δq| = 0) of the open segment (a, b) in bisection order —
  /// midpoint, quarters, eighths, ... — down to pieces of at most `resolution` [rad, joint-space
  /// Euclidean], at most 2^max_depth - 1 probes; false at the first point that is not valid.
  /// A filter, never a verdict: a segment that passes is not certified, and one that fails is
  /// only given up (a point not proven farther than s, where certify() would bisect a long
  /// segment level by level, each level asking every open pair for more than s, before it
  /// reaches the blocked stretch).
  bool probe(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double resolution, int max_depth);

  std::uint64_t segments_checked() const { return segments_; }
  /// Midpoint limit per group for certify() (EdgeCertifier::certify); optional segments such
  /// as shortcuts give up early on a grazing segment instead of resolving it.
  void set_evaluation_limit(int max_evaluations) { max_evaluations_ = max_evaluations; }
  int evaluation_limit() const { return max_evaluations_; }

 private:
  Roadmap& roadmap_;
  std::vector<DynamicFactor*> factors_;
  bool include_static_;
  std::uint64_t segments_ = 0;
  int max_evaluations_ = EdgeCertifier::kMaxEvaluationsPerEdge;
};

}  // namespace attache::motion
