#pragma once
// Certified straight-line motion (Schwarzer, Saha & Latombe 2005, "adaptive dynamic collision
// checking"). For every pair P of a ClearanceModel and a joint-space segment [q_a, q_b]:
//
//   λ_P = w_P · |q_b - q_a|  (motion bound, MotionBounds::pair_weights)
//   P stays farther apart than s along the segment if  λ_P < (η_P(q_a) - s) + (η_P(q_b) - s),
//
// because at any point of the segment the distance is at least the mean of the two end bounds
// minus the motion, (η_a + η_b - λ) / 2 > s. Pairs that fail the test are bisected (adaptively,
// only where needed) until every sub-segment passes or a midpoint proves the pair closer than s.
// There is no sampling resolution: "Free" is a proof (given certified lower bounds η).
//
// The weights are configuration-dependent (MotionBounds::segment_weights): every (sub-)segment
// gets them from the bodies' radii about the joint axes at its own two ends, which hold along it
// (proof in motion_bounds.h), capped by the whole-range weights and, for a half, by half its
// parent's λ. Each pair's λ is the sum over the joints that move one body and not the other, or
// the sum of both bodies' speed bounds (MotionBounds::segment_rates) when that is less.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "planner/motion/clearance_model.h"
#include "planner/motion/motion_bounds.h"

namespace attache::motion {

enum class EdgeStatus : std::uint8_t {
  Free,     ///< proven clear by more than the safety distance everywhere
  Blocked,  ///< a point of the segment is proven within the safety distance
  Unproven  ///< could not be certified within the resolution/evaluation limits (treat as blocked)
};

/// Counters a certifier adds to; plain values so callers can sum per-thread copies.
struct CertifierStats {
  std::uint64_t configurations = 0;  ///< set_configuration calls (node and midpoint evaluations)
  std::uint64_t pair_queries = 0;    ///< lower_bound calls
  std::uint64_t edges = 0;           ///< certify() calls
  void add(const CertifierStats& o) {
    configurations += o.configurations;
    pair_queries += o.pair_queries;
    edges += o.edges;
  }
};

/// Certifies configurations and straight segments against one ClearanceModel. Immutable and
/// thread-safe; the ClearanceQuery passed to each call carries the per-thread state and must come
/// from the same model. The model and bounds must outlive the certifier.
class EdgeCertifier {
 public:
  /// Below this motion bound [m] a pair that still fails the test is reported Unproven (its
  /// distance sits at the safety distance within the engine's tolerance along a stretch).
  static constexpr double kMinResolvableMotion = 1e-7;
  /// Safety valve against pathological grazing: midpoint evaluations per edge.
  static constexpr int kMaxEvaluationsPerEdge = 5000;

  EdgeCertifier(const ClearanceModel& model, const MotionBounds& bounds, double safety_distance);

  const ClearanceModel& model() const { return model_; }
  std::size_t num_pairs() const { return weights_.size(); }
  double safety_distance() const { return safety_; }

  /// Lower bounds η of every pair at q into `eta` (resized). `margin`: how much clearance above
  /// the safety distance is worth resolving (bounds above s + margin may be left loose).
  /// Returns true iff q is certified valid (every η > s).
  bool clearance(ClearanceQuery& query, const Eigen::VectorXd& q, double margin,
                 std::vector<double>& eta, CertifierStats& stats) const;

  /// The same with each pair resolved only as far as straight motions from q of at most
  /// |Δq| = abs_dq (per joint) need: pair P up to s + λ_P(abs_dq) / 2 (+ tolerance). Two ends
  /// resolved like this pass certify() for every pair that is that clear at both ends, without
  /// a midpoint; pairs closer than that get their tight bound (as clearance() does). Far cheaper
  /// than one margin for all pairs: most pairs move much less than the largest λ, and a bounded
  /// "≥ want?" answer is cheaper the lower want is. A zero abs_dq checks validity only.
  bool clearance_for_motion(ClearanceQuery& query, const Eigen::VectorXd& q,
                            const Eigen::VectorXd& abs_dq, std::vector<double>& eta,
                            CertifierStats& stats) const;

  /// True only if some pair is proven within the safety distance at q (distance <= s): the
  /// proof certify() accepts at a midpoint (a bound η <= s - tolerance from a question above s),
  /// or, for a bound in (s - tolerance, s] — where the distance may still be up to
  /// s + tolerance — ClearanceQuery::closer_than(s). A q this returns true for lies within s
  /// of the obstacles, so no segment through it can be certified Free. Weaker than "not
  /// clearance_for_motion(q, 0)", which also fails q whose distance is in (s, s + tolerance].
  /// The first such pair goes to *witness (if given). Counts one configuration.
  bool proves_invalid(ClearanceQuery& query, const Eigen::VectorXd& q, CertifierStats& stats,
                      std::uint32_t* witness = nullptr) const;

  /// Certifies [q_a, q_b] given clearance() results at both ends (same model). Endpoints whose
  /// bounds are at or below s make the segment Blocked/Unproven unless the other end proves them.
  /// `max_evaluations` bounds the midpoints (a segment grazing the safety distance along a
  /// stretch needs very many); beyond it the segment is Unproven.
  EdgeStatus certify(ClearanceQuery& query, const Eigen::VectorXd& q_a, const Eigen::VectorXd& q_b,
                     const std::vector<double>& eta_a, const std::vector<double>& eta_b,
                     CertifierStats& stats, int max_evaluations = kMaxEvaluationsPerEdge) const;

  /// Convenience: clearance at both ends, then certify. Endpoint validity is required.
  EdgeStatus certify(ClearanceQuery& query, const Eigen::VectorXd& q_a, const Eigen::VectorXd& q_b,
                     CertifierStats& stats) const;

  /// λ_P for a joint-space displacement anywhere in the joint range (whole-range weights).
  double motion_bound(std::size_t pair, const Eigen::VectorXd& abs_dq) const {
    return weights_[pair].dot(abs_dq);
  }
  /// λ_P from body weights W (MotionBounds::segment_weights) for a displacement abs_dq.
  double motion_bound(std::size_t pair, const RadiusTable& W, const Eigen::VectorXd& abs_dq) const;
  /// The same, or less with per-body speed bounds `rates` (MotionBounds::segment_rates).
  double motion_bound(std::size_t pair, const RadiusTable& W, const Eigen::VectorXd& rates,
                      const Eigen::VectorXd& abs_dq) const;
  /// max_P λ_P: the clearance margin above s worth resolving at the end of a straight motion of
  /// at most |Δq| = abs_dq (per joint); beyond it every pair passes the test without bisection.
  /// Whole-range weights: an upper bound of the configuration-dependent λ anywhere.
  double max_motion_bound(const Eigen::VectorXd& abs_dq) const;

  const MotionBounds& bounds() const { return bounds_; }

 private:
  /// A pair as the configuration-dependent bound sees it: the bodies' rows in a RadiusTable
  /// (-1: does not move) and the configuration coordinates that move one body and not the other.
  struct PairSlots {
    int a = -1, b = -1;
    std::vector<int> joints;
  };

  const ClearanceModel& model_;
  const MotionBounds& bounds_;
  double safety_;
  std::vector<Eigen::VectorXd> weights_;
  std::vector<PairSlots> slots_;
  std::vector<int> used_slots_;  ///< bodies of the model's pairs that move
};

}  // namespace attache::motion
