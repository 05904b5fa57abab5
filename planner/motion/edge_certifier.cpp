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
  std::uint32_t r0, r1;      ///< bounds at the ends (index into certify()'s EndBounds)
};

}  // namespace

EdgeCertifier::EdgeCertifier(const ClearanceModel& model, const MotionBounds& bounds,
                             double safety_distance)
    : model_(model), bounds_(bounds), safety_(safety_distance) {
  weights_.reserve(model.num_pairs());
  slots_.reserve(model.num_pairs());
  for (std::size_t i = 0; i < model.num_pairs(); ++i) {
    const BodyPair& pair = model.pair(i);
    weights_.push_back(bounds.pair_weights(pair));
    PairSlots slots;
    slots.a = bounds.slot(pair.a);
    slots.b = bounds.slot(pair.b);
    // Joints with a zero whole-range pair weight move both bodies rigidly together (or neither).
    for (int j = 0; j < weights_.back().size(); ++j) {
      if (weights_.back()[j] > 0) slots.joints.push_back(j);
    }
    for (int b : {slots.a, slots.b}) {
      if (b >= 0 && std::find(used_slots_.begin(), used_slots_.end(), b) == used_slots_.end())
        used_slots_.push_back(b);
    }
    slots_.push_back(std::move(slots));
  }
}

double EdgeCertifier::motion_bound(std::size_t pair, const RadiusTable& W,
                                   const Eigen::VectorXd& abs_dq) const {
  const PairSlots& p = slots_[pair];
  double lambda = 0;
  for (int j : p.joints) {
    const double w = (p.a >= 0 ? W(p.a, j) : 0.0) + (p.b >= 0 ? W(p.b, j) : 0.0);
    lambda += w * abs_dq[j];
  }
  return lambda;
}

double EdgeCertifier::motion_bound(std::size_t pair, const RadiusTable& W,
                                   const Eigen::VectorXd& rates,
                                   const Eigen::VectorXd& abs_dq) const {
  const PairSlots& p = slots_[pair];
  // Both bodies' speed bounds hold in the world frame, so their sum bounds how fast the pair's
  // distance changes; the weight sum leaves out the joints that move both rigidly.
  const double speeds = (p.a >= 0 ? rates[p.a] : 0.0) + (p.b >= 0 ? rates[p.b] : 0.0);
  return std::min(motion_bound(pair, W, abs_dq), speeds);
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
  // λ of any segment from q with this |Δq|: the one-end weights bound the two-end ones that
  // certify() uses (the recursion is monotone and R_a + S >= its maximum over the segment).
  // |Δq| = 0 (a validity check: roadmap samples, probes) has λ = 0 for every pair: no
  // kinematics or radii needed.
  const bool at_rest = abs_dq.isZero(0.0);
  RadiusTable W;
  bool have_weights = false;
  // eta >= min(d, want) - tol: asking for tol + slack more than s + λ/2 makes an answer at the
  // cap pass certify()'s strict test, λ < (η_a - s) + (η_b - s).
  const double base = safety_ + query.tolerance() + kWantSlack;
  for (std::size_t p = 0; p < weights_.size(); ++p) {
    double want = base;
    if (!at_rest) {
      // The radii are capped by the whole-range weights, so λ_P from the range table bounds
      // λ_P(W) (the same sums of no smaller terms; rounding is monotone). A pair whose cheap
      // bound clears that want gets the very answer lower_bound(p, want(W)) would give
      // (ClearanceQuery::cheap_lower_bound), so the kinematics and radii are computed only
      // once a pair needs them: most pairs of the far movables' factors never do.
      const double want_range = base + 0.5 * motion_bound(p, bounds_.range_weights(), abs_dq);
      const double cheap = query.cheap_lower_bound(p);
      if (cheap >= want_range) {
        // What lower_bound(p, want_range) would answer, without computing the spheres again.
        // Counted as the pair query it stands for.
        eta[p] = cheap;
        ++stats.pair_queries;
        if (!(eta[p] > safety_)) return false;
        continue;
      }
      if (!have_weights) {
        KinematicsData kin(*bounds_.robot_model());
        RadiusTable R;
        bounds_.radii_at(q, kin, R, &used_slots_);
        bounds_.segment_weights(R, nullptr, abs_dq, W, &used_slots_);
        have_weights = true;
      }
      want = base + 0.5 * motion_bound(p, W, abs_dq);
    }
    eta[p] = query.lower_bound(p, want);
    ++stats.pair_queries;
    if (!(eta[p] > safety_)) return false;
  }
  return true;
}

bool EdgeCertifier::proves_invalid(ClearanceQuery& query, const Eigen::VectorXd& q,
                                   CertifierStats& stats, std::uint32_t* witness) const {
  query.set_configuration(q);
  ++stats.configurations;
  const double s = safety_;
  const double tol = query.tolerance();
  // The question a validity check asks (clearance_for_motion with no motion): pairs proven
  // farther than s stop there, as cheaply as in that check.
  const double want = s + tol + kWantSlack;
  for (std::size_t p = 0; p < weights_.size(); ++p) {
    const double eta = query.lower_bound(p, want);
    ++stats.pair_queries;
    if (eta > s) continue;
    // eta >= min(d, want) - tol with want > s, so eta <= s - tol proves d <= s (as in
    // certify()); above that d may lie in (s, s + tol], which only a bounded question settles.
    bool proven = eta <= s - tol;
    if (!proven) {
      proven = query.closer_than(p, s);
      ++stats.pair_queries;
    }
    if (proven) {
      if (witness) *witness = static_cast<std::uint32_t>(p);
      return true;
    }
  }
  return false;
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

  // The whole-range bound first: most pairs of most edges pass with it, and it needs no
  // kinematics.
  std::vector<Pending> pool;
  for (std::size_t p = 0; p < weights_.size(); ++p) {
    const double lambda = weights_[p].dot(abs_dq);
    if (lambda < eta_a[p] + eta_b[p] - 2 * s) continue;
    pool.push_back({static_cast<std::uint32_t>(p), eta_a[p], eta_b[p], lambda});
  }
  if (pool.empty()) return EdgeStatus::Free;

  // Radii about the joint axes and point speeds (for the whole segment's dq) at every evaluated
  // configuration (ends, then midpoints): each sub-segment's bounds come from its own two ends
  // (motion_bounds.h).
  // Only the bodies of pairs still open: every row of the radius, weight and rate tables is
  // computed from that body alone, so the rows used are the same numbers as with all bodies.
  std::vector<int> slots;
  const auto open_slots = [this, &pool, &slots](std::size_t begin, std::size_t end) {
    slots.clear();
    for (std::size_t e = begin; e < end; ++e) {
      for (int b : {slots_[pool[e].pair].a, slots_[pool[e].pair].b}) {
        if (b >= 0 && std::find(slots.begin(), slots.end(), b) == slots.end()) slots.push_back(b);
      }
    }
  };
  KinematicsData kin(*bounds_.robot_model());
  open_slots(0, pool.size());
  std::vector<EdgePointBounds> ends(2);
  bounds_.edge_point(q_a, dq, kin, ends[0], &slots);
  bounds_.edge_point(q_b, dq, kin, ends[1], &slots);
  SubSegmentBounds whole, left_bounds, right_bounds;
  bounds_.sub_segment(ends[0], ends[1], abs_dq, 1.0, whole, &slots);
  std::size_t open = 0;
  for (const Pending& pending : pool) {
    const double lambda =
        std::min(pending.lambda, motion_bound(pending.pair, whole.W, whole.rates, abs_dq));
    if (lambda < pending.eta0 + pending.eta1 - 2 * s) continue;
    pool[open++] = {pending.pair, pending.eta0, pending.eta1, lambda};
  }
  pool.resize(open);
  if (pool.empty()) return EdgeStatus::Free;

  // Breadth-first over sub-segments: coarse midpoints first finds blocked edges early, and every
  // midpoint is evaluated once for all pairs still open on that sub-segment.
  std::vector<Segment> segments{{0.0, 1.0, 0, static_cast<std::uint32_t>(pool.size()), 0, 1}};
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
    const auto r_m = static_cast<std::uint32_t>(ends.size());
    ends.emplace_back();
    // Halves only ever hold pairs of their parent, so the midpoint and the halves need this
    // sub-segment's bodies only (its ends have theirs: they were computed for a superset).
    open_slots(seg.begin, seg.end);
    bounds_.edge_point(q_m, dq, kin, ends.back(), &slots);
    bounds_.bisect(ends[seg.r0], ends[r_m], ends[seg.r1], abs_dq, seg.t0, seg.t1, left_bounds,
                   right_bounds, &slots);
    const Eigen::VectorXd& abs_dq_half = left_bounds.abs_dq;
    left.clear();
    right.clear();
    for (std::uint32_t e = seg.begin; e < seg.end; ++e) {
      const Pending pending = pool[e];
      // Each half moves at most half the parent's λ (uniform rate), and at most what its own
      // ends' radii allow.
      const double half = 0.5 * pending.lambda;
      const double lambda_l =
          std::min(half, motion_bound(pending.pair, left_bounds.W, left_bounds.rates, abs_dq_half));
      const double lambda_r = std::min(
          half, motion_bound(pending.pair, right_bounds.W, right_bounds.rates, abs_dq_half));
      // Enough clearance at the midpoint proves both halves at once.
      const double need =
          std::max(lambda_l + 2 * s - pending.eta0, lambda_r + 2 * s - pending.eta1);
      const double want = std::max(s, need) + tol + kWantSlack;
      const double eta_m = query.lower_bound(pending.pair, want);
      ++stats.pair_queries;
      // eta >= min(d, want) - tol with want > s, so eta <= s - tol proves d <= s.
      if (eta_m <= s - tol) return EdgeStatus::Blocked;
      const bool left_ok = lambda_l < pending.eta0 + eta_m - 2 * s;
      const bool right_ok = lambda_r < eta_m + pending.eta1 - 2 * s;
      if ((!left_ok || !right_ok) && half < kMinResolvableMotion) return EdgeStatus::Unproven;
      if (!left_ok) left.push_back({pending.pair, pending.eta0, eta_m, lambda_l});
      if (!right_ok) right.push_back({pending.pair, eta_m, pending.eta1, lambda_r});
    }
    if (!left.empty()) {
      const auto begin = static_cast<std::uint32_t>(pool.size());
      pool.insert(pool.end(), left.begin(), left.end());
      segments.push_back(
          {seg.t0, t_m, begin, static_cast<std::uint32_t>(pool.size()), seg.r0, r_m});
    }
    if (!right.empty()) {
      const auto begin = static_cast<std::uint32_t>(pool.size());
      pool.insert(pool.end(), right.begin(), right.end());
      segments.push_back(
          {t_m, seg.t1, begin, static_cast<std::uint32_t>(pool.size()), r_m, seg.r1});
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
