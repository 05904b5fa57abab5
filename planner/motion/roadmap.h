#pragma once
// A probabilistic roadmap (Kavraki et al. 1996) of the arm's joint space against the scene's
// static geometry (robot vs. statics, robot self-pairs). Built once per scene and reused by every
// query; movables and held objects are checked lazily by the planner on top of it.
//
// Nodes are certified valid (every static pair farther than the safety distance) and keep their
// clearance bounds η, so certifying an edge later costs only the midpoints its pairs need.
// Edges are straight joint-space segments to the k nearest neighbours; their static status is
// Unknown until certified — either eagerly on all cores (certify_all) or lazily when a search
// wants them (certify_edge) — and then cached for the roadmap's lifetime.
//
// Determinism: samples come from one seeded OMPL sampler in sequence and are validated in
// parallel into per-index slots; nodes and edges are added in sample order. The same seed and
// the same call sequence give the same roadmap on any number of threads.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/scene.h"
#include "planner/motion/clearance_model.h"
#include "planner/motion/edge_certifier.h"
#include "planner/motion/motion_bounds.h"
#include "planner/motion/pair_hint.h"
#include "planner/motion/plan_control.h"

namespace attache::motion {

struct RoadmapOptions {
  int neighbours = 10;     ///< k of the k-nearest connection strategy
  unsigned threads = 0;    ///< 0 = all hardware threads
  std::uint64_t seed = 1;  ///< sampler seed
  /// Clearance above the safety distance worth resolving at nodes [m]: bounds beyond
  /// s + margin may stay loose (edges needing more bisect a little more). Also the margin of
  /// the planner's dynamic factors. 0.05 (was 0.25): resolving every pair within 0.25 m of a
  /// node or a query's end to its tight bound cost far more than the few extra midpoints the
  /// looser bounds need (bench_motion, callgrind, the same paths in every query: tables
  /// 1.163 G -> 0.916 G instructions, dexterity transfers and homes 410 M -> 309 M; 0.1:
  /// 0.923 G / 324 M, 0: 0.910 G / 309 M).
  double clearance_margin = 0.05;
  /// Candidate samples drawn per batch per requested node (valid fraction is unknown a priori).
  int oversampling = 2;
  /// Samples are only checked valid (every pair > s, bounded queries that stop early) and get
  /// their bounds resolved to the margin the first time an edge of theirs is certified: lazy
  /// searches use few of a roadmap's nodes, so most are never resolved.
  bool lazy_node_bounds = true;
  /// Before an edge with an end whose bounds are not resolved yet is certified, its midpoint and
  /// quarter points are probed (failing pairs first): a point where some pair is proven within
  /// the safety distance (EdgeCertifier::proves_invalid — a proof certify() would accept, not
  /// merely "not proven farther than s") proves the edge blocked without resolving its ends
  /// (3.4 ms each near the dexterity scene's rear cubes) or bisecting it; the verdict is the one
  /// certify() gives. Free edges pay three validity checks.
  bool probe_before_resolving = true;
};

enum class EdgeState : std::uint8_t { Unknown, Free, Blocked };

struct RoadmapNode {
  Eigen::VectorXd q;
  std::vector<double> eta;  ///< static clearance lower bounds, one per static pair
  /// eta resolved up to s + clearance_margin. Sampled nodes (with lazy node bounds, the default)
  /// are only checked valid, and nodes taken over from a query's certified path
  /// (add_certified_path) start with eta = s (proven valid, nothing more); both are resolved the
  /// first time an edge of theirs is certified.
  bool resolved = true;
  /// (neighbour node, edge index)
  std::vector<std::pair<int, int>> adjacent;
};

struct RoadmapEdge {
  int a = -1, b = -1;
  double length = 0;  ///< joint-space Euclidean length
  EdgeState state = EdgeState::Unknown;
};

struct RoadmapStats {
  CertifierStats certifier;
  std::uint64_t samples = 0;        ///< candidates drawn
  std::uint64_t valid_samples = 0;  ///< candidates kept as nodes
  std::uint64_t edges_certified = 0;
  std::uint64_t edges_blocked = 0;
  /// Of edges_blocked: proven blocked by a validity probe (RoadmapOptions::probe_before_resolving)
  std::uint64_t edges_probed_blocked = 0;
  double build_seconds = 0;
};

/// Not thread-safe for mutation (grow/add/certify); concurrent const reads are fine. Internally
/// parallel. The scene and world must outlive the roadmap.
class Roadmap {
 public:
  Roadmap(const Scene& scene, const ClearanceWorld& world, RoadmapOptions options);
  ~Roadmap();
  Roadmap(const Roadmap&) = delete;
  Roadmap& operator=(const Roadmap&) = delete;

  /// Adds up to `count` valid samples and links each to its k nearest. Returns the number added
  /// (fewer if control stops it).
  int grow(int count, const PlanControl& control);
  /// Certifies every Unknown edge on all cores. Returns false if stopped by control.
  bool certify_all(const PlanControl& control);

  /// Adds a configuration (not necessarily sampled) as a node linked to its k nearest, if it is
  /// statically valid; returns its index or -1. An existing node at exactly q is reused.
  int add_configuration(const Eigen::VectorXd& q);
  /// The same with q's static bounds already computed by static_clearance(q, eta) (valid q).
  int add_configuration(const Eigen::VectorXd& q, const std::vector<double>& eta);
  /// The same linked to its `k` nearest (queries link their start and goals more widely: their
  /// edges are checked lazily, and an end in a cluttered spot needs more candidates).
  int add_configuration(const Eigen::VectorXd& q, const std::vector<double>& eta, int k);
  /// Takes over a query's path whose every vertex is proven valid and every segment certified
  /// free against the static geometry: vertices become nodes (an existing node at exactly the
  /// same q is reused; new ones are linked to their k nearest like samples and resolved lazily),
  /// consecutive vertices get a Free edge. Later queries then find the route already certified
  /// (statically; dynamic groups are cached per factor). Returns the edge of every segment (-1
  /// for a segment of zero length).
  std::vector<int> add_certified_path(const std::vector<Eigen::VectorXd>& path);
  /// Index of the node at exactly q, or -1.
  int find_node(const Eigen::VectorXd& q) const;
  /// Node n's bounds resolved to the roadmap's margin (a no-op once resolved).
  const std::vector<double>& resolved_eta(int n);
  /// Certifies edge e against the static geometry if still Unknown; returns its state. Uses the
  /// calling thread's query slot 0 (call from one thread at a time).
  EdgeState certify_edge(int e);

  /// Static clearance of q (valid iff the return is true); eta receives the bounds, resolved up
  /// to s + margin (default: RoadmapOptions::clearance_margin, what roadmap nodes keep).
  bool static_clearance(const Eigen::VectorXd& q, std::vector<double>& eta);
  bool static_clearance(const Eigen::VectorXd& q, std::vector<double>& eta, double margin);
  /// Static clearance resolved per pair only as far as motions of at most abs_dq need
  /// (EdgeCertifier::clearance_for_motion); for ends of segments that are not roadmap edges.
  bool static_clearance_for_motion(const Eigen::VectorXd& q, std::vector<double>& eta,
                                   const Eigen::VectorXd& abs_dq);
  /// Certifies a segment between arbitrary configurations against the static geometry.
  EdgeStatus certify_segment(const Eigen::VectorXd& q_a, const std::vector<double>& eta_a,
                             const Eigen::VectorXd& q_b, const std::vector<double>& eta_b,
                             int max_evaluations = EdgeCertifier::kMaxEvaluationsPerEdge);

  /// k nearest nodes to q, nearest first.
  std::vector<int> nearest(const Eigen::VectorXd& q, int k) const;

  int num_nodes() const { return static_cast<int>(nodes_.size()); }
  int num_edges() const { return static_cast<int>(edges_.size()); }
  const RoadmapNode& node(int i) const { return nodes_[i]; }
  const RoadmapEdge& edge(int i) const { return edges_[i]; }
  const RoadmapStats& stats() const { return stats_; }
  const RoadmapOptions& options() const { return options_; }
  const EdgeCertifier& certifier() const { return *certifier_; }
  const MotionBounds& bounds() const { return bounds_; }
  const ClearanceModel& model() const { return *model_; }
  const Scene& scene() const { return scene_; }
  int dof() const { return dof_; }
  /// Static pairs left out because no motion changes them (see moving_pairs()).
  int constant_pairs() const { return constant_pairs_; }

 private:
  struct Impl;  // OMPL state space, sampler and nearest-neighbour structure
  ClearanceQuery& query(unsigned worker);
  int insert_node(Eigen::VectorXd q, std::vector<double> eta);
  void connect(int node, int k);
  /// A validity probe of e's midpoint or quarter points proves it blocked
  /// (RoadmapOptions::probe_before_resolving).
  bool probe_blocked(const RoadmapEdge& e);
  /// Some static pair is proven within the safety distance at q (the hint's pairs first, then
  /// EdgeCertifier::proves_invalid); counted in stats_.certifier.
  bool proven_invalid(const Eigen::VectorXd& q);
  /// Validates `candidates` on all cores and inserts the valid ones in order, up to `count`;
  /// only the prefix finished before a stop counts. Returns the number added.
  int add_samples(std::vector<Eigen::VectorXd>& candidates, int count, const PlanControl& control);

  const Scene& scene_;
  RoadmapOptions options_;
  int dof_;
  int constant_pairs_ = 0;
  MotionBounds bounds_;
  std::unique_ptr<ClearanceModel> model_;
  std::unique_ptr<EdgeCertifier> certifier_;
  std::vector<std::unique_ptr<ClearanceQuery>> queries_;
  std::vector<RoadmapNode> nodes_;
  std::vector<RoadmapEdge> edges_;
  RoadmapStats stats_;
  /// Static pairs that failed last in the sequential checks (static_clearance*), asked first.
  PairHint hint_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace attache::motion
