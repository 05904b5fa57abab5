#include "planner/motion/edge_certifier.h"

#include <algorithm>
#include <cstdint>

namespace attache::motion {

namespace {

/// Asked-for bounds are raised by this much above what the test needs, so that an engine that
/// stops refining exactly at `want - tolerance` still passes the strict inequality.
constexpr double kWantSlack = 1e-9;

/// One pair still to be proven on one sub-segment: bounds at the sub-segment's ends and its
/// motion bound over the sub-segment.
struct Pending {
  std::uint32_t pair;
  double eta0, eta1, lambda;
};

struct Segment {
  double t0, t1;
  std::uint32_t begin, end;  ///< range in the Pending pool
};

}  // namespace

EdgeCertifier::EdgeCertifier(const ClearanceModel& model, const MotionBounds& bounds,
                             double safety_distance)
    : model_(model), safety_(safety_distance) {
  weights_.reserve(model.num_pairs());
  for (std::size_t i = 0; i < model.num_pairs(); ++i) {
    weights_.push_back(bounds.pair_weights(model.pair(i)));
  }
}

bool EdgeCertifier::clearance(ClearanceQuery& query, const Eigen::VectorXd& q, double margin,
                              std::vector<double>& eta, CertifierStats& stats) const {
  eta.assign(weights_.size(), 0.0);
  query.set_configuration(q);
  ++stats.configurations;
  const double want = safety_ + std::max(margin, 0.0);
  for (std::size_t p = 0; p < weights_.size(); ++p) {
    eta[p] = query.lower_bound(p, want);
    ++stats.pair_queries;
    if (!(eta[p] > safety_)) return false;
  }
  return true;
}

bool EdgeCertifier::clearance_for_motion(ClearanceQuery& query, const Eigen::VectorXd& q,
                                         const Eigen::VectorXd& abs_dq, std::vector<double>& eta,
                                         CertifierStats& stats) const {
  eta.assign(weights_.size(), 0.0);
  query.set_configuration(q);
  ++stats.configurations;
  // eta >= min(d, want) - tol: asking for tol + slack more than s + λ/2 makes an answer at the
  // cap pass certify()'s strict test, λ < (η_a - s) + (η_b - s).
  const double base = safety_ + query.tolerance() + kWantSlack;
  for (std::size_t p = 0; p < weights_.size(); ++p) {
    eta[p] = query.lower_bound(p, base + 0.5 * weights_[p].dot(abs_dq));
    ++stats.pair_queries;
    if (!(eta[p] > safety_)) return false;
  }
  return true;
}

EdgeStatus EdgeCertifier::certify(ClearanceQuery& query, const Eigen::VectorXd& q_a,
                                  const Eigen::VectorXd& q_b, const std::vector<double>& eta_a,
                                  const std::vector<double>& eta_b, CertifierStats& stats,
                                  int max_evaluations) const {
  ++stats.edges;
  const double s = safety_;
  const double tol = query.tolerance();
  const Eigen::VectorXd dq = q_b - q_a;
  const Eigen::VectorXd abs_dq = dq.cwiseAbs();

  std::vector<Pending> pool;
  for (std::size_t p = 0; p < weights_.size(); ++p) {
    const double lambda = weights_[p].dot(abs_dq);
    if (lambda < eta_a[p] + eta_b[p] - 2 * s) continue;
    pool.push_back({static_cast<std::uint32_t>(p), eta_a[p], eta_b[p], lambda});
  }
  if (pool.empty()) return EdgeStatus::Free;

  // Breadth-first over sub-segments: coarse midpoints first finds blocked edges early, and every
  // midpoint is evaluated once for all pairs still open on that sub-segment.
  std::vector<Segment> segments{{0.0, 1.0, 0, static_cast<std::uint32_t>(pool.size())}};
  std::vector<Pending> left, right;
  Eigen::VectorXd q_m(q_a.size());
  int evaluations = 0;
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const Segment seg = segments[k];
    if (++evaluations > max_evaluations) return EdgeStatus::Unproven;
    const double t_m = 0.5 * (seg.t0 + seg.t1);
    q_m = q_a + t_m * dq;
    query.set_configuration(q_m);
    ++stats.configurations;
    left.clear();
    right.clear();
    for (std::uint32_t e = seg.begin; e < seg.end; ++e) {
      const Pending pending = pool[e];
      const double half = 0.5 * pending.lambda;
      // Enough clearance at the midpoint proves both halves at once.
      const double need = half + 2 * s - std::min(pending.eta0, pending.eta1);
      const double want = std::max(s, need) + tol + kWantSlack;
      const double eta_m = query.lower_bound(pending.pair, want);
      ++stats.pair_queries;
      // eta >= min(d, want) - tol with want > s, so eta <= s - tol proves d <= s.
      if (eta_m <= s - tol) return EdgeStatus::Blocked;
      const bool left_ok = half < pending.eta0 + eta_m - 2 * s;
      const bool right_ok = half < eta_m + pending.eta1 - 2 * s;
      if ((!left_ok || !right_ok) && half < kMinResolvableMotion) return EdgeStatus::Unproven;
      if (!left_ok) left.push_back({pending.pair, pending.eta0, eta_m, half});
      if (!right_ok) right.push_back({pending.pair, eta_m, pending.eta1, half});
    }
    if (!left.empty()) {
      const auto begin = static_cast<std::uint32_t>(pool.size());
      pool.insert(pool.end(), left.begin(), left.end());
      segments.push_back({seg.t0, t_m, begin, static_cast<std::uint32_t>(pool.size())});
    }
    if (!right.empty()) {
      const auto begin = static_cast<std::uint32_t>(pool.size());
      pool.insert(pool.end(), right.begin(), right.end());
      segments.push_back({t_m, seg.t1, begin, static_cast<std::uint32_t>(pool.size())});
    }
  }
  return EdgeStatus::Free;
}

double EdgeCertifier::max_motion_bound(const Eigen::VectorXd& abs_dq) const {
  double m = 0;
  for (const auto& w : weights_) m = std::max(m, w.dot(abs_dq));
  return m;
}

EdgeStatus EdgeCertifier::certify(ClearanceQuery& query, const Eigen::VectorXd& q_a,
                                  const Eigen::VectorXd& q_b, CertifierStats& stats) const {
  std::vector<double> eta_a, eta_b;
  // Endpoint bounds are worth resolving up to the largest motion any pair makes on this edge.
  const double margin = max_motion_bound((q_b - q_a).cwiseAbs());
  if (!clearance(query, q_a, margin, eta_a, stats)) return EdgeStatus::Blocked;
  if (!clearance(query, q_b, margin, eta_b, stats)) return EdgeStatus::Blocked;
  return certify(query, q_a, q_b, eta_a, eta_b, stats);
}

}  // namespace attache::motion
