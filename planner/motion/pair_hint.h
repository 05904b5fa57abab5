#pragma once
// Quick rejection of configurations by the pairs that failed last ("collision cache"): where a
// search keeps stepping into the same obstacle — RRT steps out of a tight goal pocket, ~97 % of
// which end in collision, almost always of one pair (the rear cubes' top grasps in the dexterity
// scene: one static pair in 1 175 of 1 201 rejected tree steps, 2026-12-17) — the full validity
// check in pair order goes through dozens of pairs before it reaches the failing one (rejected
// configurations of PairHint.SameVerdicts…: first failing pair at position 15–115, median 33).
// Asking that pair first rejects such a configuration with one query.
//
// A hint never changes a verdict or a configuration count: a configuration is rejected early
// only when a hinted pair is proven closer than the safety distance (then the full check rejects
// it too), and one that passes the hint still gets the full check, whose bounds are what
// segments are certified with. The probe does not touch the warm start the full check uses, so
// with the same warm start the full check returns the same η. It is not the same warm-start
// history, though: a configuration the hint rejects skips the full check, whose warm start would
// have moved. Later η can then differ slightly (still certified lower bounds), and so can the
// searches, trees and paths built on them.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "planner/motion/clearance_model.h"
#include "planner/motion/edge_certifier.h"

namespace attache::motion {

/// The most recently failing pairs of one ClearanceModel, most recent first. Not thread-safe:
/// one per model and sequential user (parallel loops must not share one).
class PairHint {
 public:
  /// Pairs asked before a full check. Each costs one bounded query when the configuration is
  /// valid (the hinted pairs are close ones, so rarely culled by their bounding spheres), so
  /// keep it small; the first pair alone was the failing one in 98 % of the tree steps above.
  static constexpr int kCapacity = 2;

  bool empty() const { return size_ == 0; }
  int size() const { return size_; }
  std::uint32_t operator[](int i) const { return pairs_[i]; }

  /// Moves `pair` to the front (inserting it, dropping the oldest when full).
  void note(std::uint32_t pair);
  /// Notes the pair a failed full check stopped at: the first whose bound is not above s
  /// (EdgeCertifier::clearance and clearance_for_motion stop there). No-op if there is none.
  void note_failure(const std::vector<double>& eta, double safety_distance);

 private:
  std::array<std::uint32_t, kCapacity> pairs_{};
  int size_ = 0;
};

/// First pair of `hint` proven closer than the certifier's safety distance at q
/// (ClearanceQuery::closer_than: one bounded query per pair, no refinement), or -1. Such a q is
/// one the full check rejects as well (its bounds are at most the true distance), so hints
/// never change a verdict (η may change through the warm-start history, see above). Counts one
/// configuration evaluation only when it rejects q: a caller that goes on to a full check of the
/// same q counts it there, so each check counts the same one configuration with or without a
/// hint.
int first_unclear(const EdgeCertifier& certifier, ClearanceQuery& query, const Eigen::VectorXd& q,
                  const PairHint& hint, CertifierStats& stats);

/// `full(eta)` — a clearance check of q by `certifier` on `query` that fills eta and returns
/// validity — preceded by the hint's quick rejection (eta is then all zero) and followed by
/// noting the failing pair in the hint.
template <class FullCheck>
bool check_with_hint(const EdgeCertifier& certifier, ClearanceQuery& query,
                     const Eigen::VectorXd& q, PairHint& hint, std::vector<double>& eta,
                     CertifierStats& stats, FullCheck&& full) {
  const int unclear = first_unclear(certifier, query, q, hint, stats);
  if (unclear >= 0) {
    hint.note(static_cast<std::uint32_t>(unclear));
    eta.assign(certifier.num_pairs(), 0.0);
    return false;
  }
  if (full(eta)) return true;
  hint.note_failure(eta, certifier.safety_distance());
  return false;
}

}  // namespace attache::motion
