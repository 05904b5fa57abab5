#pragma once
// Geometry that changes between queries — a movable at one pose, the held object under one grasp,
// the held object vs. another movable — checked lazily on top of the static roadmap. Each factor
// is one ClearanceModel; its verdicts on roadmap nodes and edges are cached for as long as the
// factor lives, and the planner keys factors by exactly the geometry they froze (object, pose,
// grasp), so a cached verdict is reused only when that geometry is bit-for-bit the same.

#include <Eigen/Core>
#include <memory>
#include <unordered_map>
#include <vector>

#include "planner/motion/clearance_model.h"
#include "planner/motion/edge_certifier.h"
#include "planner/motion/motion_bounds.h"
#include "planner/motion/pair_hint.h"
#include "planner/motion/roadmap.h"

namespace attache::motion {

/// Not thread-safe (one query at a time uses it); owns its model, bounds and evaluator.
class DynamicFactor {
 public:
  DynamicFactor(std::unique_ptr<ClearanceModel> model, std::shared_ptr<const MotionBounds> bounds,
                double safety_distance, double clearance_margin);

  bool trivial() const { return model_->num_pairs() == 0; }

  /// Cached node validity; computes on first use.
  bool node_valid(const Roadmap& roadmap, int node);
  /// Cached edge verdict; certifies (needs both nodes valid) on first use.
  EdgeState edge_state(const Roadmap& roadmap, int edge);
  /// Cheap look-ups for graph search: true only if already known bad.
  bool node_known_invalid(int node) const {
    return node < static_cast<int>(node_state_.size()) && node_state_[node] == kInvalid;
  }
  bool edge_known_blocked(int edge) const {
    return edge < static_cast<int>(edge_state_.size()) && edge_state_[edge] == EdgeState::Blocked;
  }

  bool edge_known_free(int edge) const {
    return edge < static_cast<int>(edge_state_.size()) && edge_state_[edge] == EdgeState::Free;
  }
  /// Records that roadmap edge `edge` was certified free in this factor's geometry outside the
  /// cache (a query's tree or shortcut segment that became a roadmap edge).
  void mark_edge_free(const Roadmap& roadmap, int edge);
  /// Bounds of node n resolved to the factor's margin (cached), or nullptr if it is not valid.
  const std::vector<double>* node_eta(const Roadmap& roadmap, int node);
  /// Takes over bounds of node n that clearance(node's q, eta) — the factor's margin — already
  /// computed and found valid (a query's start and goals, checked before they became nodes), so
  /// node_valid() does not evaluate the same configuration again. A node already known keeps
  /// what it has.
  void adopt_node_eta(const Roadmap& roadmap, int node, std::vector<double> eta);

  /// Uncached checks for configurations and segments that are not in the roadmap. Bounds are
  /// resolved up to s + margin (default: the factor's clearance margin).
  bool clearance(const Eigen::VectorXd& q, std::vector<double>& eta);
  bool clearance(const Eigen::VectorXd& q, std::vector<double>& eta, double margin);
  /// Per pair only as far as motions of at most abs_dq need (EdgeCertifier::clearance_for_motion).
  bool clearance_for_motion(const Eigen::VectorXd& q, std::vector<double>& eta,
                            const Eigen::VectorXd& abs_dq);
  EdgeStatus certify(const Eigen::VectorXd& q_a, const std::vector<double>& eta_a,
                     const Eigen::VectorXd& q_b, const std::vector<double>& eta_b,
                     int max_evaluations = EdgeCertifier::kMaxEvaluationsPerEdge);

  /// Lower bounds of every pair at q (no early exit), for diagnostics and contact detection.
  std::vector<double> all_bounds(const Eigen::VectorXd& q);
  const ClearanceModel& model() const { return *model_; }
  const EdgeCertifier& certifier() const { return certifier_; }

  const CertifierStats& stats() const { return stats_; }
  std::uint64_t cache_hits() const { return cache_hits_; }

  /// Query generation in which the factor was last used (for eviction by the planner).
  std::uint64_t last_used = 0;

 private:
  static constexpr std::int8_t kUnknown = 0, kValid = 1, kInvalid = -1;

  std::unique_ptr<ClearanceModel> model_;
  std::shared_ptr<const MotionBounds> bounds_;
  EdgeCertifier certifier_;
  std::unique_ptr<ClearanceQuery> query_;
  double margin_;
  std::vector<std::int8_t> node_state_;
  std::unordered_map<int, std::vector<double>> node_eta_;
  std::vector<EdgeState> edge_state_;
  CertifierStats stats_;
  PairHint hint_;  ///< pairs that failed last, asked first (pair_hint.h)
  std::uint64_t cache_hits_ = 0;
};

}  // namespace attache::motion
