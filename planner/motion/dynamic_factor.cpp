#include "planner/motion/dynamic_factor.h"

namespace attache::motion {

DynamicFactor::DynamicFactor(std::unique_ptr<ClearanceModel> model,
                             std::shared_ptr<const MotionBounds> bounds, double safety_distance,
                             double clearance_margin)
    : model_(std::move(model)),
      bounds_(std::move(bounds)),
      certifier_(*model_, *bounds_, safety_distance),
      query_(model_->new_query()),
      margin_(clearance_margin) {}

bool DynamicFactor::node_valid(const Roadmap& roadmap, int node) {
  if (trivial()) return true;
  if (node >= static_cast<int>(node_state_.size()))
    node_state_.resize(roadmap.num_nodes(), kUnknown);
  if (node_state_[node] != kUnknown) {
    ++cache_hits_;
    return node_state_[node] == kValid;
  }
  std::vector<double> eta;
  const bool valid = clearance(roadmap.node(node).q, eta, margin_);
  node_state_[node] = valid ? kValid : kInvalid;
  if (valid) node_eta_.emplace(node, std::move(eta));
  return valid;
}

EdgeState DynamicFactor::edge_state(const Roadmap& roadmap, int edge) {
  if (trivial()) return EdgeState::Free;
  if (edge >= static_cast<int>(edge_state_.size())) {
    edge_state_.resize(roadmap.num_edges(), EdgeState::Unknown);
  }
  if (edge_state_[edge] != EdgeState::Unknown) {
    ++cache_hits_;
    return edge_state_[edge];
  }
  const RoadmapEdge& e = roadmap.edge(edge);
  EdgeState verdict = EdgeState::Blocked;
  if (node_valid(roadmap, e.a) && node_valid(roadmap, e.b)) {
    const EdgeStatus s = certifier_.certify(*query_, roadmap.node(e.a).q, roadmap.node(e.b).q,
                                            node_eta_.at(e.a), node_eta_.at(e.b), stats_);
    verdict = s == EdgeStatus::Free ? EdgeState::Free : EdgeState::Blocked;
  }
  edge_state_[edge] = verdict;
  return verdict;
}

void DynamicFactor::mark_edge_free(const Roadmap& roadmap, int edge) {
  if (trivial()) return;
  if (edge >= static_cast<int>(edge_state_.size())) {
    edge_state_.resize(roadmap.num_edges(), EdgeState::Unknown);
  }
  if (edge_state_[edge] == EdgeState::Unknown) edge_state_[edge] = EdgeState::Free;
}

void DynamicFactor::adopt_node_eta(const Roadmap& roadmap, int node, std::vector<double> eta) {
  if (trivial()) return;
  if (node >= static_cast<int>(node_state_.size()))
    node_state_.resize(roadmap.num_nodes(), kUnknown);
  if (node_state_[node] != kUnknown) return;
  node_state_[node] = kValid;
  node_eta_.emplace(node, std::move(eta));
}

const std::vector<double>* DynamicFactor::node_eta(const Roadmap& roadmap, int node) {
  static const std::vector<double> kNone;
  if (trivial()) return &kNone;
  if (!node_valid(roadmap, node)) return nullptr;
  return &node_eta_.at(node);
}

bool DynamicFactor::clearance(const Eigen::VectorXd& q, std::vector<double>& eta) {
  return clearance(q, eta, margin_);
}

bool DynamicFactor::clearance(const Eigen::VectorXd& q, std::vector<double>& eta, double margin) {
  if (trivial()) {
    eta.clear();
    return true;
  }
  return check_with_hint(certifier_, *query_, q, hint_, eta, stats_, [&](std::vector<double>& out) {
    return certifier_.clearance(*query_, q, margin, out, stats_);
  });
}

bool DynamicFactor::clearance_for_motion(const Eigen::VectorXd& q, std::vector<double>& eta,
                                         const Eigen::VectorXd& abs_dq) {
  if (trivial()) {
    eta.clear();
    return true;
  }
  return check_with_hint(certifier_, *query_, q, hint_, eta, stats_, [&](std::vector<double>& out) {
    return certifier_.clearance_for_motion(*query_, q, abs_dq, out, stats_);
  });
}

EdgeStatus DynamicFactor::certify(const Eigen::VectorXd& q_a, const std::vector<double>& eta_a,
                                  const Eigen::VectorXd& q_b, const std::vector<double>& eta_b,
                                  int max_evaluations) {
  if (trivial()) return EdgeStatus::Free;
  return certifier_.certify(*query_, q_a, q_b, eta_a, eta_b, stats_, max_evaluations);
}

std::vector<double> DynamicFactor::all_bounds(const Eigen::VectorXd& q) {
  std::vector<double> eta(model_->num_pairs());
  if (eta.empty()) return eta;
  query_->set_configuration(q);
  ++stats_.configurations;
  for (std::size_t p = 0; p < eta.size(); ++p) {
    eta[p] = query_->lower_bound(p, certifier_.safety_distance() + margin_);
    ++stats_.pair_queries;
  }
  return eta;
}

}  // namespace attache::motion
