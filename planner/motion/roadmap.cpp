#include "planner/motion/roadmap.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsGNAT.h>

#include <algorithm>
#include <cassert>
#include <chrono>

#include "planner/motion/parallel_for.h"
#include "planner/motion/scene_bodies.h"
#include "planner/motion/seed_mix.h"

namespace attache::motion {

namespace ob = ompl::base;

namespace {

/// Smallest candidate batch: keeps the threads busy even when few nodes are requested.
constexpr int kMinBatch = 16;

/// OMPL's uniform real-vector sampler with its own seeded generator, so the roadmap does not
/// depend on (or disturb) OMPL's process-wide seed.
class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint32_t seed) : RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

/// Node lookups need the query configuration, which is not a node: the distance function reads
/// it through this per-thread pointer when it sees the sentinel index.
thread_local const Eigen::VectorXd* tl_query_q = nullptr;
constexpr int kQuerySentinel = -1;

}  // namespace

struct Roadmap::Impl {
  std::shared_ptr<ob::RealVectorStateSpace> space;
  std::unique_ptr<SeededSampler> sampler;
  ompl::NearestNeighborsGNAT<int> nn;
};

Roadmap::Roadmap(const Scene& scene, const ClearanceWorld& world, RoadmapOptions options)
    : scene_(scene),
      options_(options),
      dof_(scene.robot->dof()),
      bounds_(*scene.robot),
      impl_(std::make_unique<Impl>()) {
  const std::vector<BodyPair> all = static_pairs(scene);
  std::vector<BodyPair> moving = moving_pairs(all, bounds_);
  constant_pairs_ = static_cast<int>(all.size() - moving.size());
  model_ = world.make_model(std::move(moving), initial_geometry(scene));
  certifier_ = std::make_unique<EdgeCertifier>(*model_, bounds_, scene.options.safety_distance);
  const unsigned workers = worker_count(options_.threads);
  for (unsigned w = 0; w < workers; ++w) queries_.push_back(model_->new_query());

  impl_->space = std::make_shared<ob::RealVectorStateSpace>(dof_);
  ob::RealVectorBounds limits(dof_);
  for (int j = 0; j < dof_; ++j) {
    limits.setLow(j, scene.robot->lower_limits()[j]);
    limits.setHigh(j, scene.robot->upper_limits()[j]);
  }
  impl_->space->setBounds(limits);
  impl_->sampler = std::make_unique<SeededSampler>(impl_->space.get(), mix_seed(options_.seed));
  impl_->nn.setDistanceFunction([this](const int& a, const int& b) {
    const Eigen::VectorXd& qa = a == kQuerySentinel ? *tl_query_q : nodes_[a].q;
    const Eigen::VectorXd& qb = b == kQuerySentinel ? *tl_query_q : nodes_[b].q;
    return (qa - qb).norm();
  });
}

Roadmap::~Roadmap() = default;

ClearanceQuery& Roadmap::query(unsigned worker) {
  return *queries_[worker];
}

int Roadmap::grow(int count, const PlanControl& control) {
  const auto t0 = std::chrono::steady_clock::now();
  ob::State* state = impl_->space->allocState();
  int added = 0;
  while (added < count && !control.should_stop()) {
    const int batch = std::max(kMinBatch, (count - added) * std::max(1, options_.oversampling));
    std::vector<Eigen::VectorXd> candidates(batch, Eigen::VectorXd(dof_));
    for (auto& q : candidates) {
      impl_->sampler->sampleUniform(state);
      const double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
      q = Eigen::Map<const Eigen::VectorXd>(v, dof_);
    }
    added += add_samples(candidates, count - added, control);
    control.report("roadmap", static_cast<double>(added) / count);
  }
  impl_->space->freeState(state);
  stats_.build_seconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return added;
}

int Roadmap::add_samples(std::vector<Eigen::VectorXd>& candidates, int count,
                         const PlanControl& control) {
  const unsigned workers = static_cast<unsigned>(queries_.size());
  const int batch = static_cast<int>(candidates.size());
  std::vector<char> valid(batch, 0), done(batch, 0);
  std::vector<std::vector<double>> eta(batch);
  std::vector<CertifierStats> worker_stats(workers);
  const Eigen::VectorXd validity_only = Eigen::VectorXd::Zero(dof_);
  parallel_for(
      batch, workers,
      [&](std::size_t i, unsigned w) {
        query(w).reset_warm_start();
        valid[i] = options_.lazy_node_bounds
                       ? certifier_->clearance_for_motion(query(w), candidates[i], validity_only,
                                                          eta[i], worker_stats[w])
                       : certifier_->clearance(query(w), candidates[i], options_.clearance_margin,
                                               eta[i], worker_stats[w]);
        done[i] = 1;
      },
      [&control] { return control.should_stop(); });
  for (const auto& s : worker_stats) stats_.certifier.add(s);
  // Slot 0 serves the sequential checks next: start them from the same state on every run.
  query(0).reset_warm_start();
  // Only the uninterrupted prefix counts, so a stopped batch never depends on scheduling.
  int added = 0;
  for (int i = 0; i < batch && added < count && done[i]; ++i) {
    ++stats_.samples;
    if (!valid[i]) continue;
    ++stats_.valid_samples;
    const int n = insert_node(std::move(candidates[i]), std::move(eta[i]));
    nodes_[n].resolved = !options_.lazy_node_bounds;
    connect(n, options_.neighbours);
    ++added;
  }
  return added;
}

int Roadmap::insert_node(Eigen::VectorXd q, std::vector<double> eta) {
  RoadmapNode node;
  node.q = std::move(q);
  node.eta = std::move(eta);
  nodes_.push_back(std::move(node));
  return static_cast<int>(nodes_.size()) - 1;
}

void Roadmap::connect(int n, int k) {
  std::vector<int> near;
  if (impl_->nn.size() > 0) impl_->nn.nearestK(n, k, near);
  for (int m : near) {
    const bool linked = std::any_of(nodes_[n].adjacent.begin(), nodes_[n].adjacent.end(),
                                    [m](const auto& a) { return a.first == m; });
    if (linked || m == n) continue;
    RoadmapEdge e;
    e.a = m;
    e.b = n;
    e.length = (nodes_[n].q - nodes_[m].q).norm();
    const int id = static_cast<int>(edges_.size());
    edges_.push_back(e);
    nodes_[m].adjacent.emplace_back(n, id);
    nodes_[n].adjacent.emplace_back(m, id);
  }
  impl_->nn.add(n);
}

bool Roadmap::certify_all(const PlanControl& control) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<int> unknown_edges;
  for (int e = 0; e < num_edges(); ++e) {
    if (edges_[e].state == EdgeState::Unknown) unknown_edges.push_back(e);
  }
  for (int e : unknown_edges) {
    resolved_eta(edges_[e].a);
    resolved_eta(edges_[e].b);
  }
  const unsigned workers = static_cast<unsigned>(queries_.size());
  std::vector<EdgeStatus> result(unknown_edges.size(), EdgeStatus::Unproven);
  std::vector<char> done(unknown_edges.size(), 0);
  std::vector<CertifierStats> worker_stats(workers);
  std::atomic<std::size_t> finished{0};
  parallel_for(
      unknown_edges.size(), workers,
      [&](std::size_t i, unsigned w) {
        query(w).reset_warm_start();
        const RoadmapEdge& e = edges_[unknown_edges[i]];
        result[i] = certifier_->certify(query(w), nodes_[e.a].q, nodes_[e.b].q, nodes_[e.a].eta,
                                        nodes_[e.b].eta, worker_stats[w]);
        done[i] = 1;
        const std::size_t f = finished.fetch_add(1) + 1;
        // Progress only from the calling thread (the contract of PlanControl::progress).
        if (w == 0 && f % 256 == 0)
          control.report("edges", static_cast<double>(f) / unknown_edges.size());
      },
      [&control] { return control.should_stop(); });
  for (const auto& s : worker_stats) stats_.certifier.add(s);
  query(0).reset_warm_start();
  bool complete = true;
  for (std::size_t i = 0; i < unknown_edges.size(); ++i) {
    if (!done[i]) {
      complete = false;
      continue;
    }
    ++stats_.edges_certified;
    const bool free = result[i] == EdgeStatus::Free;
    if (!free) ++stats_.edges_blocked;
    edges_[unknown_edges[i]].state = free ? EdgeState::Free : EdgeState::Blocked;
  }
  stats_.build_seconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return complete;
}

int Roadmap::add_configuration(const Eigen::VectorXd& q) {
  if (impl_->nn.size() > 0) {
    const int nearest_node = nearest(q, 1).front();
    if ((nodes_[nearest_node].q - q).norm() == 0.0) return nearest_node;
  }
  std::vector<double> eta;
  if (!static_clearance(q, eta)) return -1;
  const int n = insert_node(q, std::move(eta));
  connect(n, options_.neighbours);
  return n;
}

int Roadmap::add_configuration(const Eigen::VectorXd& q, const std::vector<double>& eta) {
  return add_configuration(q, eta, options_.neighbours);
}

int Roadmap::add_configuration(const Eigen::VectorXd& q, const std::vector<double>& eta, int k) {
  assert(eta.size() == model_->num_pairs());
  if (impl_->nn.size() > 0) {
    const int nearest_node = nearest(q, 1).front();
    if ((nodes_[nearest_node].q - q).norm() == 0.0) return nearest_node;
  }
  const int n = insert_node(q, eta);
  connect(n, k);
  return n;
}

int Roadmap::find_node(const Eigen::VectorXd& q) const {
  if (impl_->nn.size() == 0) return -1;
  const int n = nearest(q, 1).front();
  return (nodes_[n].q - q).norm() == 0.0 ? n : -1;
}

const std::vector<double>& Roadmap::resolved_eta(int n) {
  RoadmapNode& node = nodes_[n];
  if (node.resolved) return node.eta;
  std::vector<double> eta;
  certifier_->clearance(query(0), node.q, options_.clearance_margin, eta, stats_.certifier);
  // Both are lower bounds of the same distances (the node is proven valid), so their maximum is
  // one too, even where a bounded answer came out lower than the proof's.
  for (std::size_t p = 0; p < eta.size(); ++p) node.eta[p] = std::max(node.eta[p], eta[p]);
  node.resolved = true;
  return node.eta;
}

std::vector<int> Roadmap::add_certified_path(const std::vector<Eigen::VectorXd>& path) {
  std::vector<int> ids;
  ids.reserve(path.size());
  for (const Eigen::VectorXd& q : path) {
    int n = find_node(q);
    if (n < 0) {
      // Proven valid: every pair is farther apart than s, so s is a lower bound of each.
      n = insert_node(q, std::vector<double>(model_->num_pairs(), scene_.options.safety_distance));
      nodes_[n].resolved = false;
      connect(n, options_.neighbours);
    }
    ids.push_back(n);
  }
  std::vector<int> edges;
  for (std::size_t i = 1; i < ids.size(); ++i) {
    const int a = ids[i - 1], b = ids[i];
    if (a == b) {
      edges.push_back(-1);
      continue;
    }
    int id = -1;
    for (const auto& [m, e] : nodes_[a].adjacent) {
      if (m == b) id = e;
    }
    if (id < 0) {
      RoadmapEdge e;
      e.a = a;
      e.b = b;
      e.length = (nodes_[b].q - nodes_[a].q).norm();
      id = static_cast<int>(edges_.size());
      edges_.push_back(e);
      nodes_[a].adjacent.emplace_back(b, id);
      nodes_[b].adjacent.emplace_back(a, id);
    }
    // The same segment as the one certified (edge ends are exactly the path's vertices).
    if (edges_[id].state == EdgeState::Unknown) edges_[id].state = EdgeState::Free;
    edges.push_back(id);
  }
  return edges;
}

EdgeState Roadmap::certify_edge(int id) {
  RoadmapEdge& e = edges_[id];
  if (e.state != EdgeState::Unknown) return e.state;
  const bool probed = options_.probe_before_resolving &&
                      (!nodes_[e.a].resolved || !nodes_[e.b].resolved) && probe_blocked(e);
  if (probed) {
    ++stats_.edges_probed_blocked;
    e.state = EdgeState::Blocked;
  } else {
    resolved_eta(e.a);
    resolved_eta(e.b);
    const EdgeStatus s = certifier_->certify(query(0), nodes_[e.a].q, nodes_[e.b].q,
                                             nodes_[e.a].eta, nodes_[e.b].eta, stats_.certifier);
    e.state = s == EdgeStatus::Free ? EdgeState::Free : EdgeState::Blocked;
  }
  ++stats_.edges_certified;
  if (e.state == EdgeState::Blocked) ++stats_.edges_blocked;
  return e.state;
}

bool Roadmap::probe_blocked(const RoadmapEdge& e) {
  // Without pairs (a robot with no moving static pairs) nothing can be proven invalid, and
  // certify() proves every edge Free: skip the probes (and the min over empty bounds below).
  if (model_->num_pairs() == 0) return false;
  // Where the certifier's breadth-first bisection would look first: the midpoint, then the
  // quarter toward the end with the smaller bounds (blocked lazy-search edges, dexterity rear
  // top grasps, 2026-12-17: 36 % blocked at the midpoint, 31 % at the quarter toward the end
  // with the smaller bounds, 21 % at the other one).
  const auto min_eta = [this](int n) {
    return *std::min_element(nodes_[n].eta.begin(), nodes_[n].eta.end());
  };
  const double toward = min_eta(e.b) < min_eta(e.a) ? 0.75 : 0.25;
  const Eigen::VectorXd& q_a = nodes_[e.a].q;
  const Eigen::VectorXd dq = nodes_[e.b].q - q_a;
  for (const double t : {0.5, toward, 1.0 - toward}) {
    if (proven_invalid(q_a + t * dq)) return true;
  }
  return false;
}

bool Roadmap::proven_invalid(const Eigen::VectorXd& q) {
  // Both steps are proofs of a distance <= s at q (the hinted pairs first, as in the validity
  // checks), so certify() could not have proven an edge through q Free: the verdict stays.
  const int unclear = first_unclear(*certifier_, query(0), q, hint_, stats_.certifier);
  if (unclear >= 0) {
    hint_.note(static_cast<std::uint32_t>(unclear));
    return true;
  }
  std::uint32_t witness = 0;
  if (!certifier_->proves_invalid(query(0), q, stats_.certifier, &witness)) return false;
  hint_.note(witness);
  return true;
}

bool Roadmap::static_clearance(const Eigen::VectorXd& q, std::vector<double>& eta) {
  return static_clearance(q, eta, options_.clearance_margin);
}

bool Roadmap::static_clearance(const Eigen::VectorXd& q, std::vector<double>& eta, double margin) {
  return check_with_hint(*certifier_, query(0), q, hint_, eta, stats_.certifier,
                         [&](std::vector<double>& out) {
                           return certifier_->clearance(query(0), q, margin, out, stats_.certifier);
                         });
}

bool Roadmap::static_clearance_for_motion(const Eigen::VectorXd& q, std::vector<double>& eta,
                                          const Eigen::VectorXd& abs_dq) {
  return check_with_hint(
      *certifier_, query(0), q, hint_, eta, stats_.certifier, [&](std::vector<double>& out) {
        return certifier_->clearance_for_motion(query(0), q, abs_dq, out, stats_.certifier);
      });
}

EdgeStatus Roadmap::certify_segment(const Eigen::VectorXd& q_a, const std::vector<double>& eta_a,
                                    const Eigen::VectorXd& q_b, const std::vector<double>& eta_b,
                                    int max_evaluations) {
  return certifier_->certify(query(0), q_a, q_b, eta_a, eta_b, stats_.certifier, max_evaluations);
}

std::vector<int> Roadmap::nearest(const Eigen::VectorXd& q, int k) const {
  std::vector<int> result;
  if (impl_->nn.size() == 0) return result;
  tl_query_q = &q;
  impl_->nn.nearestK(kQuerySentinel, k, result);
  tl_query_q = nullptr;
  return result;
}

}  // namespace attache::motion
