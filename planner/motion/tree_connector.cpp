#include "planner/motion/tree_connector.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <random>

#include "planner/motion/path_checker.h"

namespace attache::motion {

namespace {

/// Uniform in [0, 1) from 53 random bits (portable, unlike std::uniform_real_distribution).
double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

/// Lazy steps are at most this fraction of the distance from the start to the nearest goal
/// (bench_motion, ours only, 3 seeds, interleaved: 0.5 kept the short transfers fast but made
/// the board's side grasps 0.062-0.072 s median; 1.0 0.027-0.034 s there but the dexterity
/// transfers up to 0.010 s; 0.75 0.034-0.042 s and 0.006-0.008 s).
constexpr double kLazyStepPerDistance = 0.75;

/// Deepest bisection of a lazy edge's validity probes (2^k - 1 probes at depth k): bounds the
/// probes, and keeps `parts` from overflowing, for a tiny or non-positive probe_resolution. The
/// defaults (lazy_step 2.797, resolution 0.45) need depth 3.
constexpr int kMaxProbeDepth = 16;

/// Keeps the tree's random stream apart from the shortcutter's, which uses the same query seed.
constexpr std::uint64_t kSeedSalt = 0x7265657472656574ULL;

struct TreeNode {
  Eigen::VectorXd q;
  /// Certified trees: bounds resolved for the step. Lazy trees: the validity check's bounds.
  GroupClearance c;
  int parent = -1;
  int root = -1;  ///< goal index for the goal tree, 0 for the start tree
  /// The segment to the parent: Free when certified (always in the certified trees), Blocked
  /// when its certification failed (lazy trees; the node is then cut off), else Unknown.
  EdgeState to_parent = EdgeState::Free;
  /// Cut off behind an edge that failed certification: no longer part of the tree.
  bool cut = false;
  /// Lazy trees: bounds resolved for certifying edges of at most |Δq| = resolved_for at this
  /// node (empty: not yet), and whether the node passed that check.
  GroupClearance resolved;
  Eigen::VectorXd resolved_for;
  bool resolved_ok = false;
};

enum class Extend { Trapped, Advanced, Reached };

/// A tree edge: node `child` of tree `tree` and the segment to its parent.
struct TreeEdge {
  int tree;
  int child;
};

class Trees {
 public:
  /// `step`: the longest extension (TreeOptions::step, or the lazy step for lazy trees).
  Trees(Roadmap& roadmap, const std::vector<DynamicFactor*>& factors, const TreeOptions& options,
        double step)
      : checker_(roadmap, factors),
        lazy_(options.lazy),
        step_(step),
        resolution_(options.probe_resolution),
        typical_(Eigen::VectorXd::Constant(roadmap.dof(), options.step / std::sqrt(roadmap.dof()))),
        zero_(Eigen::VectorXd::Zero(roadmap.dof())) {}

  /// Adds q as a root of tree t if it is clear in every group. Certified trees resolve its
  /// bounds for a typical step (their first edges are certified with them); lazy trees only
  /// check it valid, as every lazy node, and resolve it for the edges of a connecting path.
  /// `known`: bounds of q resolved to each group's margin (PathChecker::clearance), taken
  /// instead: they are at least as far as a typical step's (its ends are resolved at most
  /// kMaxEndResolution <= the margin above s).
  bool add_root(int t, const Eigen::VectorXd& q, int root, const GroupClearance* known) {
    TreeNode n;
    n.q = q;
    n.root = root;
    if (known) {
      n.c = *known;
    } else if (!checker_.clearance(q, n.c, lazy_ ? zero_ : typical_)) {
      return false;
    }
    tree_[t].push_back(std::move(n));
    ++live_[t];
    return true;
  }

  bool empty(int t) const { return tree_[t].empty(); }
  int size(int t) const { return static_cast<int>(tree_[t].size()); }
  /// Nodes of tree t not cut off.
  int live(int t) const { return live_[t]; }
  const TreeNode& node(int t, int i) const { return tree_[t][i]; }

  /// Nearest node of tree t that is not cut off (roots never are).
  int nearest(int t, const Eigen::VectorXd& q) const {
    int best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for (int i = 0; i < size(t); ++i) {
      if (tree_[t][i].cut) continue;
      const double d = (tree_[t][i].q - q).squaredNorm();
      if (d < best_d) {
        best_d = d;
        best = i;
      }
    }
    return best;
  }

  /// One step from node `from` of tree t toward `target`: certified, or (lazy) probed.
  Extend extend(int t, int from, const Eigen::VectorXd& target) {
    const TreeNode& near = tree_[t][from];
    const Eigen::VectorXd dq = target - near.q;
    const double d = dq.norm();
    const bool reaches = d <= step_;
    TreeNode n;
    n.q = reaches ? target : Eigen::VectorXd(near.q + (step_ / d) * dq);
    if (lazy_) {
      if (!checker_.clearance(n.q, n.c, zero_) || !probe(near.q, n.q)) return Extend::Trapped;
      n.to_parent = EdgeState::Unknown;
    } else {
      // Bounds resolved per pair as far as this edge needs (EdgeCertifier::
      // clearance_for_motion); later edges from the node have about the same length. Resolving
      // for the worst edge of length step_ (step_ in every joint) made every pair exact and a
      // round ~4 ms.
      if (!checker_.clearance(n.q, n.c, (n.q - near.q).cwiseAbs())) return Extend::Trapped;
      if (!checker_.certify(near.q, near.c, n.q, n.c)) return Extend::Trapped;
    }
    n.parent = from;
    n.root = near.root;
    tree_[t].push_back(std::move(n));
    ++live_[t];
    ++added_;
    return reaches ? Extend::Reached : Extend::Advanced;
  }

  /// Certifies the tree edges of a connecting path (lazy trees), alternately from both ends:
  /// returns false at the first that fails, which is cut from its tree with its subtree.
  /// Verdicts are kept on the edges, so a later path through a certified edge does not pay for
  /// it again.
  bool certify(const std::vector<TreeEdge>& edges, const PlanControl& control) {
    for (std::size_t lo = 0, hi = edges.size(); lo < hi;) {
      if (control.should_stop()) return false;
      if (!certify(edges[lo++])) return false;
      if (lo < hi && !certify(edges[--hi])) return false;
    }
    return true;
  }

  /// The tree edges from root .. node i of tree t, in path order.
  std::vector<TreeEdge> edges_to(int t, int i) const {
    std::vector<TreeEdge> out;
    for (int k = i; tree_[t][k].parent >= 0; k = tree_[t][k].parent) out.push_back({t, k});
    std::reverse(out.begin(), out.end());
    return out;
  }

  /// Root .. node i of tree t.
  std::vector<Eigen::VectorXd> chain(int t, int i) const {
    std::vector<Eigen::VectorXd> out;
    for (int k = i; k >= 0; k = tree_[t][k].parent) out.push_back(tree_[t][k].q);
    std::reverse(out.begin(), out.end());
    return out;
  }

  int added() const { return added_; }
  int certified() const { return certified_; }
  int rejected() const { return rejected_; }

 private:
  /// Validity probes of the open segment (a, b) (PathChecker::probe): a filter only.
  bool probe(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    return checker_.probe(a, b, resolution_, kMaxProbeDepth);
  }

  /// Node bounds resolved for edges of at most abs_dq at it (cached; widened when an edge needs
  /// more). False if the node does not pass that check (then no edge at it is certified).
  bool resolve(TreeNode& n, const Eigen::VectorXd& abs_dq) {
    if (n.resolved_for.size() > 0 && (abs_dq.array() <= n.resolved_for.array()).all())
      return n.resolved_ok;
    n.resolved_for = n.resolved_for.size() > 0 ? n.resolved_for.cwiseMax(abs_dq) : abs_dq;
    n.resolved_ok = checker_.clearance(n.q, n.resolved, n.resolved_for);
    return n.resolved_ok;
  }

  bool certify(const TreeEdge& e) {
    std::vector<TreeNode>& tree = tree_[e.tree];
    TreeNode& child = tree[e.child];
    if (child.to_parent != EdgeState::Unknown) return child.to_parent == EdgeState::Free;
    TreeNode& parent = tree[child.parent];
    const Eigen::VectorXd abs_dq = (child.q - parent.q).cwiseAbs();
    ++certified_;
    const bool free = resolve(parent, abs_dq) && resolve(child, abs_dq) &&
                      checker_.certify(parent.q, parent.resolved, child.q, child.resolved);
    child.to_parent = free ? EdgeState::Free : EdgeState::Blocked;
    if (!free) {
      ++rejected_;
      // Children come after their parents, so one pass in insertion order cuts the subtree.
      child.cut = true;
      --live_[e.tree];
      for (std::size_t k = static_cast<std::size_t>(e.child) + 1; k < tree.size(); ++k) {
        if (!tree[k].cut && tree[k].parent >= 0 && tree[tree[k].parent].cut) {
          tree[k].cut = true;
          --live_[e.tree];
        }
      }
    }
    return free;
  }

  PathChecker checker_;
  bool lazy_;
  double step_;
  double resolution_;
  /// |Δq| of a step-long edge in a random direction (for the roots of certified trees)
  Eigen::VectorXd typical_;
  Eigen::VectorXd zero_;  ///< |Δq| = 0: validity-only checks
  std::vector<TreeNode> tree_[2];
  int live_[2] = {0, 0};
  int added_ = 0;
  int certified_ = 0;
  int rejected_ = 0;
};

}  // namespace

TreeResult connect_with_trees(Roadmap& roadmap, const std::vector<DynamicFactor*>& factors,
                              const Eigen::VectorXd& start,
                              const std::vector<Eigen::VectorXd>& goals, const TreeOptions& options,
                              const PlanControl& control, const TreeRootBounds* roots) {
  TreeResult result;
  // A step that is not positive would never get closer in the connect loop below.
  assert(options.step > 0 && options.lazy_step >= options.step && "tree steps must be positive");
  assert((!options.lazy || options.probe_resolution > 0) && "probe resolution must be positive");
  // Release builds: no trees rather than an endless connect loop.
  if (!(options.step > 0) || !std::isfinite(options.step)) return result;
  if (options.max_samples <= 0 || goals.empty()) return result;
  if (options.lazy && options.certified_rounds > 0) {
    // Certified short-step trees first: easy queries connect within a few rounds, on a nearly
    // straight path whose short edges are cheap to certify. Fresh lazy trees after them, not
    // grown on from their nodes: lazy edges from short-step nodes inside a pocket graze its
    // walls and fail certification (521-639 instead of 91 rejected, docs/motion.md).
    TreeOptions certified = options;
    certified.lazy = false;
    certified.max_samples = options.certified_rounds;
    TreeResult first =
        connect_with_trees(roadmap, factors, start, goals, certified, control, roots);
    // A stop in the last certified round still goes on to the lazy trees, which report it
    // before their first round: the same calls as before such stops were reported.
    if (first.status == PlanStatus::Success || first.samples < options.certified_rounds)
      return first;
    TreeOptions lazy = options;
    lazy.certified_rounds = 0;
    result = connect_with_trees(roadmap, factors, start, goals, lazy, control, roots);
    result.samples += first.samples;
    result.nodes += first.nodes;
    return result;
  }
  const int rounds = options.lazy ? options.lazy_max_samples : options.max_samples;
  constexpr int kStart = 0, kGoal = 1;
  // A lazy step that is long for the way to the nearest goal only makes a detour: the first
  // step goes that far toward a random sample before the other tree connects to it, and the
  // detour's long edges are then certified and shortcut (bench_motion, transfers of 1.4-1.9
  // rad: 0.011-0.014 s median CPU with the full lazy step). So the step is that distance times
  // kLazyStepPerDistance (its figures there), kept within [step, lazy_step].
  double step = options.step;
  if (options.lazy) {
    double nearest_goal = std::numeric_limits<double>::infinity();
    for (const Eigen::VectorXd& g : goals)
      nearest_goal = std::min(nearest_goal, (g - start).norm());
    // Ordered bounds: std::clamp with lazy_step < step (asserted against above) is undefined.
    step = std::clamp(kLazyStepPerDistance * nearest_goal, options.step,
                      std::max(options.step, options.lazy_step));
  }
  assert(!roots || roots->goals.size() == goals.size());
  Trees trees(roadmap, factors, options, step);
  if (!trees.add_root(kStart, start, 0, roots ? roots->start : nullptr)) return result;
  for (std::size_t g = 0; g < goals.size(); ++g)
    trees.add_root(kGoal, goals[g], static_cast<int>(g), roots ? roots->goals[g] : nullptr);
  if (trees.empty(kGoal)) return result;

  const Eigen::VectorXd& lo = roadmap.scene().robot->lower_limits();
  const Eigen::VectorXd& hi = roadmap.scene().robot->upper_limits();
  std::mt19937_64 rng(options.seed ^ kSeedSalt);
  Eigen::VectorXd q_rand(start.size());
  for (int round = 0; round < rounds; ++round) {
    if (control.should_stop()) {
      result.status = stop_status(control);
      break;
    }
    result.samples = round + 1;
    for (int j = 0; j < q_rand.size(); ++j) q_rand[j] = lo[j] + uniform01(rng) * (hi[j] - lo[j]);
    // Which tree explores; the other one then tries to reach the new node greedily. The trees
    // alternate, but lazy trees of unequal size let the smaller one explore (balanced
    // bidirectional search; TreeOptions::balance).
    int a = round % 2 == 0 ? kStart : kGoal;
    if (options.lazy && options.balance && trees.live(kStart) != trees.live(kGoal))
      a = trees.live(kStart) < trees.live(kGoal) ? kStart : kGoal;
    const int b = 1 - a;
    if (trees.extend(a, trees.nearest(a, q_rand), q_rand) == Extend::Trapped) continue;
    const int fresh = trees.size(a) - 1;
    const Eigen::VectorXd target = trees.node(a, fresh).q;
    int from = trees.nearest(b, target);
    Extend e = Extend::Advanced;
    // A long connect is dozens of certified edges: honour a stop between them, too.
    while (e == Extend::Advanced && !control.should_stop()) {
      e = trees.extend(b, from, target);
      from = trees.size(b) - 1;
    }
    if (e != Extend::Reached) continue;
    // Both trees now hold `target`: start root .. target .. goal root.
    const int in_start = a == kStart ? fresh : from;
    const int in_goal = a == kStart ? from : fresh;
    std::vector<Eigen::VectorXd> path = trees.chain(kStart, in_start);
    const std::vector<Eigen::VectorXd> back = trees.chain(kGoal, in_goal);
    path.insert(path.end(), back.rbegin() + 1, back.rend());
    if (options.lazy) {
      std::vector<TreeEdge> edges = trees.edges_to(kStart, in_start);
      const std::vector<TreeEdge> goal_side = trees.edges_to(kGoal, in_goal);
      edges.insert(edges.end(), goal_side.rbegin(), goal_side.rend());
      if (!trees.certify(edges, control)) continue;  // stops are reported at the top
    }
    result.path = std::move(path);
    result.goal = trees.node(kGoal, in_goal).root;
    result.status = PlanStatus::Success;
    break;
  }
  // A stop in the last round, in a connect loop or while certifying ends the loop without a
  // verdict: report it, not NoPath.
  if (result.status == PlanStatus::NoPath && control.should_stop())
    result.status = stop_status(control);
  result.nodes = trees.added();
  result.edges_certified = trees.certified();
  result.edges_rejected = trees.rejected();
  if (result.status != PlanStatus::Success) {
    // Cut-off nodes are left out; the others' parents are renumbered (parents come first).
    std::vector<int> index(trees.size(kGoal), -1);
    for (int i = 0; i < trees.size(kGoal); ++i) {
      const TreeNode& n = trees.node(kGoal, i);
      if (n.cut) continue;
      index[i] = static_cast<int>(result.goal_tree.size());
      result.goal_tree.push_back(n.q);
      result.goal_tree_parent.push_back(n.parent < 0 ? -1 : index[n.parent]);
      result.goal_tree_certified.push_back(n.to_parent == EdgeState::Free ? 1 : 0);
    }
  }
  return result;
}

}  // namespace attache::motion
