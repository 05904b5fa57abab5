#include "planner/motion/path_checker.h"

#include <algorithm>
#include <cassert>

namespace attache::motion {

bool PathChecker::clearance(const Eigen::VectorXd& q, GroupClearance& out) {
  out.eta.resize(factors_.size() + 1);
  if (include_static_ && !roadmap_.static_clearance(q, out.eta[0])) return false;
  for (std::size_t f = 0; f < factors_.size(); ++f) {
    if (!factors_[f]->clearance(q, out.eta[f + 1])) return false;
  }
  return true;
}

bool PathChecker::node_clearance(int node, GroupClearance& out) {
  out.eta.resize(factors_.size() + 1);
  if (include_static_) out.eta[0] = roadmap_.resolved_eta(node);
  for (std::size_t f = 0; f < factors_.size(); ++f) {
    const std::vector<double>* eta = factors_[f]->node_eta(roadmap_, node);
    if (eta == nullptr) return false;
    out.eta[f + 1] = *eta;
  }
  return true;
}

namespace {

/// [m] Segment ends (shortcuts, direct segments, tree edges) are resolved at most this far above
/// the safety distance: |Δq| is scaled down so that max_P λ_P / 2 <= this. For a long segment
/// s + λ_P / 2 lies past most pairs' distance, so every pair would get its exact distance at
/// both ends (two full evaluations), while the bisection of a segment that fails — most long
/// ones do — stops at its first blocked midpoint, and one that is free bisects only where the
/// bounds are short. Bounds stay lower bounds, so certification is unchanged; only the split of
/// work between ends and midpoints moves. Measured (bench_motion, tables, 2 seeds, load ~6):
/// no cap 0.022-0.033 s median CPU per query, 0.25 m 0.014-0.022 s, 0.1 m 0.015-0.020 s, the
/// same paths. 0.05 since 2026-12-17 late evening (with the node margin at 0.05 m): callgrind,
/// bench_motion tables (3 seeds x 3 queries per kind) 0.916 G -> 0.897 G instructions (0.02:
/// 0.903 G, 0.2: 0.965 G), dexterity transfers and homes 309 M -> 291 M, every query's path
/// unchanged.
constexpr double kMaxEndResolution = 0.05;

}  // namespace

bool PathChecker::clearance(const Eigen::VectorXd& q, GroupClearance& out,
                            const Eigen::VectorXd& abs_dq_in) {
  Eigen::VectorXd abs_dq = abs_dq_in;
  // A validity check (no motion: probes, tree nodes) needs no scaling, and max_motion_bound
  // goes over every static pair (1.4 % of the board transit queries' instructions).
  if (!abs_dq.isZero(0.0)) {
    const double lambda = roadmap_.certifier().max_motion_bound(abs_dq);
    if (lambda > 2 * kMaxEndResolution) abs_dq *= 2 * kMaxEndResolution / lambda;
  }
  out.eta.resize(factors_.size() + 1);
  // Dynamic groups first: few pairs, and near the handled objects they fail most often.
  for (std::size_t f = 0; f < factors_.size(); ++f) {
    if (!factors_[f]->clearance_for_motion(q, out.eta[f + 1], abs_dq)) return false;
  }
  return !include_static_ || roadmap_.static_clearance_for_motion(q, out.eta[0], abs_dq);
}

bool PathChecker::certify(const Eigen::VectorXd& q_a, const GroupClearance& c_a,
                          const Eigen::VectorXd& q_b, const GroupClearance& c_b) {
  ++segments_;
  // Dynamic groups have few pairs and block more often near the objects being handled: check
  // them before the (larger) static group.
  for (std::size_t f = 0; f < factors_.size(); ++f) {
    if (factors_[f]->certify(q_a, c_a.eta[f + 1], q_b, c_b.eta[f + 1], max_evaluations_) !=
        EdgeStatus::Free) {
      return false;
    }
  }
  if (include_static_ && roadmap_.certify_segment(q_a, c_a.eta[0], q_b, c_b.eta[0],
                                                  max_evaluations_) != EdgeStatus::Free) {
    return false;
  }
  return true;
}

bool PathChecker::certify_path(const std::vector<Eigen::VectorXd>& path) {
  if (path.empty()) return true;
  // Each vertex's bounds are resolved as far as its two adjacent segments need.
  const auto reach = [&path](std::size_t i) {
    Eigen::VectorXd abs_dq = Eigen::VectorXd::Zero(path[i].size());
    if (i > 0) abs_dq = abs_dq.cwiseMax((path[i] - path[i - 1]).cwiseAbs());
    if (i + 1 < path.size()) abs_dq = abs_dq.cwiseMax((path[i + 1] - path[i]).cwiseAbs());
    return abs_dq;
  };
  GroupClearance prev, next;
  if (!clearance(path[0], prev, reach(0))) return false;
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (!clearance(path[i], next, reach(i))) return false;
    if (!certify(path[i - 1], prev, path[i], next)) return false;
    std::swap(prev, next);
  }
  return true;
}

bool PathChecker::probe(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double resolution,
                        int max_depth) {
  const Eigen::VectorXd dq = b - a;
  const double length = dq.norm();
  const Eigen::VectorXd at_rest = Eigen::VectorXd::Zero(a.size());
  GroupClearance scratch;
  // 2^depth parts: past 30 levels the count overflows (and 2^30 probes is no probe anyway).
  constexpr int kMaxDepth = 30;
  assert(max_depth <= kMaxDepth);
  max_depth = std::min(max_depth, kMaxDepth);
  for (int depth = 1, parts = 2; depth <= max_depth && length / (parts / 2) > resolution;
       ++depth, parts *= 2) {
    for (int k = 1; k < parts; k += 2) {
      if (!clearance(a + (static_cast<double>(k) / parts) * dq, scratch, at_rest)) return false;
    }
  }
  return true;
}

}  // namespace attache::motion
