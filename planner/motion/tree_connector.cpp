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

/// Keeps the tree's random stream apart from the shortcutter's, which uses the same query seed.
constexpr std::uint64_t kSeedSalt = 0x7265657472656574ULL;

struct TreeNode {
  Eigen::VectorXd q;
  GroupClearance c;
  int parent = -1;
  int root = -1;  ///< goal index for the goal tree, 0 for the start tree
};

enum class Extend { Trapped, Advanced, Reached };

class Trees {
 public:
  Trees(Roadmap& roadmap, const std::vector<DynamicFactor*>& factors, double step)
      : checker_(roadmap, factors),
        step_(step),
        typical_(Eigen::VectorXd::Constant(roadmap.dof(), step / std::sqrt(roadmap.dof()))) {}

  /// Adds q as a root of tree t if it is clear in every group.
  bool add_root(int t, const Eigen::VectorXd& q, int root) {
    TreeNode n;
    n.q = q;
    n.root = root;
    if (!checker_.clearance(q, n.c, typical_)) return false;
    tree_[t].push_back(std::move(n));
    return true;
  }

  bool empty(int t) const { return tree_[t].empty(); }
  int size(int t) const { return static_cast<int>(tree_[t].size()); }
  const TreeNode& node(int t, int i) const { return tree_[t][i]; }

  int nearest(int t, const Eigen::VectorXd& q) const {
    int best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for (int i = 0; i < size(t); ++i) {
      const double d = (tree_[t][i].q - q).squaredNorm();
      if (d < best_d) {
        best_d = d;
        best = i;
      }
    }
    return best;
  }

  /// One certified step from node `from` of tree t toward `target`.
  Extend extend(int t, int from, const Eigen::VectorXd& target) {
    const TreeNode& near = tree_[t][from];
    const Eigen::VectorXd dq = target - near.q;
    const double d = dq.norm();
    const bool reaches = d <= step_;
    TreeNode n;
    n.q = reaches ? target : Eigen::VectorXd(near.q + (step_ / d) * dq);
    // Bounds resolved per pair as far as this edge needs (EdgeCertifier::clearance_for_motion);
    // later edges from the node have about the same length. Resolving for the worst edge of
    // length step_ (step_ in every joint) made every pair exact and a round ~4 ms.
    if (!checker_.clearance(n.q, n.c, (n.q - near.q).cwiseAbs())) return Extend::Trapped;
    if (!checker_.certify(near.q, near.c, n.q, n.c)) return Extend::Trapped;
    n.parent = from;
    n.root = near.root;
    tree_[t].push_back(std::move(n));
    ++added_;
    return reaches ? Extend::Reached : Extend::Advanced;
  }

  /// Root .. node i of tree t.
  std::vector<Eigen::VectorXd> chain(int t, int i) const {
    std::vector<Eigen::VectorXd> out;
    for (int k = i; k >= 0; k = tree_[t][k].parent) out.push_back(tree_[t][k].q);
    std::reverse(out.begin(), out.end());
    return out;
  }

  int added() const { return added_; }

 private:
  PathChecker checker_;
  double step_;
  Eigen::VectorXd typical_;  ///< |Δq| of a step_-long edge in a random direction (for roots)
  std::vector<TreeNode> tree_[2];
  int added_ = 0;
};

}  // namespace

TreeResult connect_with_trees(Roadmap& roadmap, const std::vector<DynamicFactor*>& factors,
                              const Eigen::VectorXd& start,
                              const std::vector<Eigen::VectorXd>& goals, const TreeOptions& options,
                              const PlanControl& control) {
  TreeResult result;
  // A step that is not positive would never get closer in the connect loop below.
  assert(options.step > 0 && "TreeOptions::step must be positive");
  if (options.max_samples <= 0 || goals.empty()) return result;
  constexpr int kStart = 0, kGoal = 1;
  Trees trees(roadmap, factors, options.step);
  if (!trees.add_root(kStart, start, 0)) return result;
  for (std::size_t g = 0; g < goals.size(); ++g)
    trees.add_root(kGoal, goals[g], static_cast<int>(g));
  if (trees.empty(kGoal)) return result;

  const Eigen::VectorXd& lo = roadmap.scene().robot->lower_limits();
  const Eigen::VectorXd& hi = roadmap.scene().robot->upper_limits();
  std::mt19937_64 rng(options.seed ^ kSeedSalt);
  Eigen::VectorXd q_rand(start.size());
  for (int round = 0; round < options.max_samples; ++round) {
    if (control.should_stop()) {
      result.status = stop_status(control);
      break;
    }
    result.samples = round + 1;
    for (int j = 0; j < q_rand.size(); ++j) q_rand[j] = lo[j] + uniform01(rng) * (hi[j] - lo[j]);
    // Alternate which tree explores; the other one then tries to reach the new node greedily.
    const int a = round % 2 == 0 ? kStart : kGoal;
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
    result.path = trees.chain(kStart, in_start);
    std::vector<Eigen::VectorXd> back = trees.chain(kGoal, in_goal);
    result.path.insert(result.path.end(), back.rbegin() + 1, back.rend());
    result.goal = trees.node(kGoal, in_goal).root;
    result.status = PlanStatus::Success;
    break;
  }
  result.nodes = trees.added();
  if (result.status != PlanStatus::Success) {
    for (int i = 0; i < trees.size(kGoal); ++i) {
      result.goal_tree.push_back(trees.node(kGoal, i).q);
      result.goal_tree_parent.push_back(trees.node(kGoal, i).parent);
    }
  }
  return result;
}

}  // namespace attache::motion
