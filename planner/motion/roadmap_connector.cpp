#include "planner/motion/roadmap_connector.h"

#include <algorithm>
#include <chrono>
#include <numeric>

#include "planner/motion/path_checker.h"
#include "planner/motion/roadmap_search.h"

namespace attache::motion {

namespace {

/// Validity probes of a direct segment before its ends are resolved and it is certified
/// (PathChecker::probe): pieces of at most this length [rad], at most 2^kDirectProbeDepth - 1
/// probes. Direct segments of the tables queries that need the roadmap are 0.9-5.2 rad long and
/// all blocked; certifying them until a midpoint proved them blocked was ~10 % of those queries'
/// instructions. bench_motion tables (callgrind, 3 seeds x 3 queries; the same paths in every
/// query of all scenes): midpoint only 1.251 G instructions, 0.45 rad / depth 3 1.195 G,
/// 0.45 / 4 1.197 G, 0.2 / 5 1.191 G, 0.1 / 6 1.163 G, 0.05 / 7 1.163 G, 0.02 / 9 1.163 G.
constexpr double kDirectProbeResolution = 0.1;
constexpr int kDirectProbeDepth = 6;

int edge_between(const Roadmap& roadmap, int a, int b) {
  for (const auto& [n, e] : roadmap.node(a).adjacent) {
    if (n == b) return e;
  }
  return -1;
}

/// Edges at `node` known blocked statically or in one of the factors.
int known_blocked_at(const Roadmap& roadmap, const std::vector<DynamicFactor*>& factors, int node) {
  int count = 0;
  for (const auto& [m, e] : roadmap.node(node).adjacent) {
    const bool blocked =
        roadmap.edge(e).state == EdgeState::Blocked ||
        std::any_of(factors.begin(), factors.end(),
                    [e = e](const DynamicFactor* f) { return f->edge_known_blocked(e); });
    count += blocked ? 1 : 0;
  }
  return count;
}

}  // namespace

std::vector<int> validation_order(const Roadmap& roadmap,
                                  const std::vector<DynamicFactor*>& factors,
                                  const std::vector<int>& path_edges) {
  std::vector<int> order;
  for (std::size_t lo = 0, hi = path_edges.size(); lo < hi;) {
    order.push_back(path_edges[lo++]);
    if (lo < hi) order.push_back(path_edges[--hi]);
  }
  std::vector<int> score(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    const RoadmapEdge& e = roadmap.edge(order[i]);
    score[i] =
        std::max(known_blocked_at(roadmap, factors, e.a), known_blocked_at(roadmap, factors, e.b));
  }
  std::vector<std::size_t> rank(order.size());
  std::iota(rank.begin(), rank.end(), std::size_t{0});
  std::stable_sort(rank.begin(), rank.end(),
                   [&score](std::size_t x, std::size_t y) { return score[x] > score[y]; });
  std::vector<int> sorted;
  sorted.reserve(order.size());
  for (std::size_t i : rank) sorted.push_back(order[i]);
  return sorted;
}

namespace {

/// Checks the candidate path's nodes and edges in every group, cheapest and most decisive first:
/// nodes (cached per factor), then edges in validation_order(). Returns false at the first
/// failure, which is cached.
bool validate(Roadmap& roadmap, const std::vector<DynamicFactor*>& factors,
              const std::vector<int>& nodes) {
  std::vector<int> edges;
  for (std::size_t i = 1; i < nodes.size(); ++i)
    edges.push_back(edge_between(roadmap, nodes[i - 1], nodes[i]));
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    for (DynamicFactor* f : factors) {
      // An edge known free in f proves both its ends valid in f (an earlier query's path).
      if ((i > 0 && f->edge_known_free(edges[i - 1])) ||
          (i < edges.size() && f->edge_known_free(edges[i]))) {
        continue;
      }
      if (!f->node_valid(roadmap, nodes[i])) return false;
    }
  }
  const std::vector<int> order = validation_order(roadmap, factors, edges);
  for (int e : order) {
    if (roadmap.certify_edge(e) != EdgeState::Free) return false;
  }
  for (int e : order) {
    for (DynamicFactor* f : factors) {
      if (f->edge_state(roadmap, e) != EdgeState::Free) return false;
    }
  }
  return true;
}

/// Configuration evaluations of this query's groups so far (what the work budget counts).
std::uint64_t evaluations(const Roadmap& roadmap, const std::vector<DynamicFactor*>& factors) {
  std::uint64_t total = roadmap.stats().certifier.configurations;
  for (const DynamicFactor* f : factors) total += f->stats().configurations;
  return total;
}

/// The query's control, stopping also once the trees have used their share of the work budget.
/// Deterministic like the budget itself: it counts evaluations, not time.
PlanControl tree_control(const Roadmap& roadmap, const std::vector<DynamicFactor*>& factors,
                         const ConnectorOptions& options, const PlanControl& control) {
  PlanControl c = control;
  if (options.work_budget == 0 || options.tree_work_fraction >= 1.0) return c;
  const auto share = static_cast<std::uint64_t>(
      std::max(1.0, options.tree_work_fraction * static_cast<double>(options.work_budget)));
  const std::uint64_t before = evaluations(roadmap, factors);
  c.out_of_work = [&roadmap, &factors, share, before, parent = control.out_of_work] {
    return (parent && parent()) || evaluations(roadmap, factors) - before >= share;
  };
  return c;
}

}  // namespace

ConnectResult connect_through_roadmap(Roadmap& roadmap, const std::vector<DynamicFactor*>& factors,
                                      const Eigen::VectorXd& start,
                                      const std::vector<Eigen::VectorXd>& goals,
                                      const ConnectorOptions& options, const PlanControl& control,
                                      MotionStats& stats) {
  using Clock = std::chrono::steady_clock;
  ConnectResult result;
  PathChecker checker(roadmap, factors);
  // Direct segment to the nearest goal first, its ends resolved per pair only as far as this
  // one segment needs: short moves need no roadmap at all, and when it succeeds the ends are
  // never resolved to the roadmap's margin (most of such a query's cost otherwise). When it
  // fails, the checks below start over with node bounds. Validity probes first
  // (PathChecker::probe): a blocked direct segment is the common case for queries that need the
  // roadmap, and resolving both ends, then bisecting the segment level by level until a
  // midpoint proves it blocked, cost more than the rest of an easy query. A segment a probe
  // rejects or certify() fails is not tried again below.
  int tried_direct = -1;
  if (!goals.empty()) {
    std::size_t nearest = 0;
    for (std::size_t g = 1; g < goals.size(); ++g) {
      if ((goals[g] - start).squaredNorm() < (goals[nearest] - start).squaredNorm()) nearest = g;
    }
    const Eigen::VectorXd abs_dq = (goals[nearest] - start).cwiseAbs();
    GroupClearance a, b;
    if (!checker.probe(start, goals[nearest], kDirectProbeResolution, kDirectProbeDepth)) {
      tried_direct = static_cast<int>(nearest);
    } else if (checker.clearance(start, a, abs_dq) &&
               checker.clearance(goals[nearest], b, abs_dq)) {
      tried_direct = static_cast<int>(nearest);
      if (checker.certify(start, a, goals[nearest], b)) {
        result.status = PlanStatus::Success;
        result.goal = tried_direct;
        result.path = {start, goals[nearest]};
        return result;
      }
    }
  }
  // Ends that are roadmap nodes already (the scene's initial configuration, an earlier query's
  // path) reuse the bounds kept there instead of a full evaluation at the roadmap's margin.
  const auto end_clearance = [&roadmap, &checker](const Eigen::VectorXd& q, GroupClearance& c) {
    const int n = roadmap.find_node(q);
    return n >= 0 ? checker.node_clearance(n, c) : checker.clearance(q, c);
  };
  // Each end costs a full evaluation at the roadmap's margin (the first one near an object also
  // builds the proximity engine's lazy hulls), and nothing below polls until all are done: under
  // ASan on a loaded machine that prefix ran 0.85 s past the integrated planner's deadline
  // (docs/robustness.md). Cancellation and the wall clock are polled per end; the work budget is
  // not, so a budget-bounded call ends where it always did.
  const auto interrupted = [&control, &result] {
    if (!control.cancelled() && !control.expired()) return false;
    result.status = control.cancelled() ? PlanStatus::Cancelled : PlanStatus::TimedOut;
    result.message = "stopped while checking the start and goal configurations";
    return true;
  };
  if (interrupted()) return result;
  GroupClearance c_start;
  if (!end_clearance(start, c_start)) {
    result.status = PlanStatus::StartInvalid;
    result.message = "the start configuration is not clear by the safety distance";
    return result;
  }
  std::vector<int> valid;
  std::vector<GroupClearance> c_goal(goals.size());
  for (std::size_t g = 0; g < goals.size(); ++g) {
    if (interrupted()) return result;
    if (end_clearance(goals[g], c_goal[g])) valid.push_back(static_cast<int>(g));
  }
  if (valid.empty()) {
    result.status = PlanStatus::GoalInCollision;
    result.message = "no goal configuration is clear by the safety distance";
    return result;
  }
  // Direct segment to the nearest valid goal, unless that one was examined above (its ends
  // have their bounds at the margin now).
  std::stable_sort(valid.begin(), valid.end(), [&](int a, int b) {
    return (goals[a] - start).squaredNorm() < (goals[b] - start).squaredNorm();
  });
  if (valid.front() != tried_direct &&
      checker.probe(start, goals[valid.front()], kDirectProbeResolution, kDirectProbeDepth) &&
      checker.certify(start, c_start, goals[valid.front()], c_goal[valid.front()])) {
    result.status = PlanStatus::Success;
    result.goal = valid.front();
    result.path = {start, goals[valid.front()]};
    return result;
  }
  if (control.should_stop()) {
    result.status = stop_status(control);
    return result;
  }

  // The bounds just computed (static and every factor's, each group's margin) are what a node
  // keeps: the factors take theirs over instead of evaluating the node again in node_valid()
  // (callgrind, bench_motion tables: 2 % of the queries' instructions before).
  const int k_ends = std::max(options.endpoint_neighbours, roadmap.options().neighbours);
  const auto add_end = [&](const Eigen::VectorXd& q, GroupClearance& c) {
    const int n = roadmap.add_configuration(q, c.eta[0], k_ends);
    if (n < 0) return n;
    for (std::size_t f = 0; f < factors.size(); ++f)
      factors[f]->adopt_node_eta(roadmap, n, c.eta[f + 1]);  // copied: the trees use c too
    return n;
  };
  const int start_node = add_end(start, c_start);
  std::vector<int> goal_nodes;
  std::vector<int> goal_of_node;  // parallel to goal_nodes
  for (int g : valid) {
    const int n = add_end(goals[g], c_goal[g]);
    if (n < 0) continue;
    goal_nodes.push_back(n);
    goal_of_node.push_back(g);
  }
  if (start_node < 0 || goal_nodes.empty()) {
    // Cannot happen for configurations that passed the static group above; kept as a guard.
    result.status = start_node < 0 ? PlanStatus::StartInvalid : PlanStatus::GoalInCollision;
    result.message = "start or goal rejected by the roadmap";
    return result;
  }

  SearchFilter filter;
  filter.node_ok = [&factors](int n) {
    return std::none_of(factors.begin(), factors.end(),
                        [n](const DynamicFactor* f) { return f->node_known_invalid(n); });
  };
  filter.edge_ok = [&factors](int e) {
    return std::none_of(factors.begin(), factors.end(),
                        [e](const DynamicFactor* f) { return f->edge_known_blocked(e); });
  };

  const auto succeed = [&](const std::vector<int>& nodes) {
    const auto it = std::find(goal_nodes.begin(), goal_nodes.end(), nodes.back());
    result.goal = goal_of_node[static_cast<std::size_t>(it - goal_nodes.begin())];
    result.path.reserve(nodes.size());
    result.path.push_back(start);
    for (std::size_t i = 1; i + 1 < nodes.size(); ++i)
      result.path.push_back(roadmap.node(nodes[i]).q);
    result.path.push_back(goals[result.goal]);
    result.status = PlanStatus::Success;
    return result;
  };

  // A route certified in every group already (paths kept from earlier queries, edges earlier
  // searches certified) needs no check at all; the lazy search below would prefer any shorter
  // route through unchecked edges and, after its first rejection, run the trees.
  SearchFilter known = filter;
  known.edge_ok = [&roadmap, &factors](int e) {
    return roadmap.edge(e).state == EdgeState::Free &&
           std::all_of(factors.begin(), factors.end(), [e](const DynamicFactor* f) {
             return f->trivial() || f->edge_known_free(e);
           });
  };
  ++stats.searches;
  if (const std::vector<int> nodes = shortest_path(roadmap, start_node, goal_nodes, known);
      !nodes.empty() && validate(roadmap, factors, nodes)) {
    return succeed(nodes);
  }

  int added = 0;
  int dropped = 0;  // candidate paths the lazy checks rejected
  bool tried_trees = options.trees.max_samples <= 0;
  for (;;) {
    if (control.should_stop()) {
      result.status = stop_status(control);
      result.message = "stopped during the roadmap search";
      return result;
    }
    ++stats.searches;
    const std::vector<int> nodes = shortest_path(roadmap, start_node, goal_nodes, filter);
    if (!tried_trees && (nodes.empty() || dropped >= options.searches_before_trees)) {
      tried_trees = true;
      std::vector<Eigen::VectorXd> tree_goals;
      // The ends' bounds at the margin, computed above: the trees' roots need no evaluation.
      TreeRootBounds roots;
      roots.start = &c_start;
      for (int g : valid) {
        tree_goals.push_back(goals[g]);
        roots.goals.push_back(&c_goal[g]);
      }
      TreeResult tr = connect_with_trees(roadmap, factors, start, tree_goals, options.trees,
                                         tree_control(roadmap, factors, options, control), &roots);
      stats.tree_samples += tr.samples;
      stats.tree_nodes += tr.nodes;
      if (tr.status == PlanStatus::Success) {
        result.status = PlanStatus::Success;
        result.goal = valid[tr.goal];
        result.path = std::move(tr.path);
        return result;
      }
      if (options.keep_goal_tree) {
        // Each segment's ends are exactly its tree nodes, so the tree's structure is kept. Only
        // certified segments become Free edges (a lazy tree's other edges were only probed).
        for (std::size_t i = 0; i < tr.goal_tree.size(); ++i) {
          const int parent = tr.goal_tree_parent[i];
          if (parent < 0 || !tr.goal_tree_certified[i]) continue;
          for (int e : roadmap.add_certified_path({tr.goal_tree[parent], tr.goal_tree[i]})) {
            if (e < 0) continue;
            for (DynamicFactor* f : factors) f->mark_edge_free(roadmap, e);
          }
        }
      }
      continue;  // stops are reported at the top of the loop
    }
    if (nodes.empty()) {
      if (added >= options.max_new_nodes) {
        result.status = PlanStatus::NoPath;
        result.message = "no path after growing the roadmap by " + std::to_string(added) +
                         " nodes (to " + std::to_string(roadmap.num_nodes()) + ")";
        return result;
      }
      const auto t0 = Clock::now();
      const int batch = std::min(options.growth_batch, options.max_new_nodes - added);
      const int grown = roadmap.grow(batch, control);
      if (options.eager_edges) roadmap.certify_all(control);
      stats.roadmap_seconds += std::chrono::duration<double>(Clock::now() - t0).count();
      added += std::max(grown, 1);  // a roadmap that cannot grow still exhausts the budget
      stats.nodes_added += grown;
      control.report("search", static_cast<double>(added) / options.max_new_nodes);
      continue;
    }
    if (!validate(roadmap, factors, nodes)) {
      ++dropped;
      continue;
    }
    return succeed(nodes);
  }
}

}  // namespace attache::motion
