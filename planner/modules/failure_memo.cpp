#include "planner/modules/failure_memo.h"

#include <algorithm>

namespace attache::manipulation {
namespace {

constexpr char kTransit = static_cast<char>(CallKind::Transit);
constexpr char kTransfer = static_cast<char>(CallKind::Transfer);

std::string goal_key(const GoalId& g) {
  std::string key(1, g.kind);
  const int ids[3] = {g.target, g.place, g.grasp};
  key.append(reinterpret_cast<const char*>(ids), sizeof ids);
  return key;
}

void append_pose(std::string& key, const std::array<double, kPoseFluents>& pose) {
  key.append(reinterpret_cast<const char*>(pose.data()), sizeof(double) * pose.size());
}

/// The goal and every object pose (not the arm, not the held grasp: the grasp is the goal's).
std::string world_key(const GoalId& g, const GeometricSnapshot& state) {
  std::string key = goal_key(g);
  key.push_back('w');
  for (const auto& pose : state.poses) append_pose(key, pose);
  return key;
}

/// What decides an IK failure: the tool pose — the target's pose with the grasp (pick-up), or
/// the place with the grasp (put-down: X_WP * X_OG, the held object's current pose is not used).
std::string ik_key(const GoalId& g, const GeometricSnapshot& state) {
  std::string key = goal_key(g);
  key.push_back('i');
  if (g.kind == kTransit && g.target >= 0 && g.target < static_cast<int>(state.poses.size()))
    append_pose(key, state.poses[static_cast<std::size_t>(g.target)]);
  return key;
}

/// What the static probe proves a goal failure by: the tool pose (ik_key) and the arm's start.
/// The goal stage examines the IK solutions nearest the start first (at most
/// motion::QueryOptions::ik_solutions of them), so "none of them is clear of the statics" is a
/// statement about that start: a put-down starts at the grasp configuration, which differs from
/// state to state, and another start's solutions may be clear.
std::string static_key(const GoalId& g, const GeometricSnapshot& state) {
  std::string key = ik_key(g, state);
  key.push_back('s');
  key.append(reinterpret_cast<const char*>(state.q.data()), sizeof(double) * state.q.size());
  return key;
}

}  // namespace

void FailureMemo::record(const GoalId& goal, const GeometricSnapshot& state,
                         motion::PlanStatus status, long roadmap_growth) {
  ++version_;
  switch (status) {
    case motion::PlanStatus::NoIkSolution:
      proofs_.emplace(ik_key(goal, state), status);
      failed_goals_.insert(goal_key(goal));
      break;
    case motion::PlanStatus::GoalInCollision:
      proofs_.emplace(world_key(goal, state), status);
      failed_goals_.insert(goal_key(goal));
      break;
    case motion::PlanStatus::NoPath:
      budget_failures_[world_key(goal, state)] = roadmap_growth;
      ++budget_failure_counts_[goal_key(goal)];
      break;
    default:
      break;
  }
}

void FailureMemo::record_static_collision(const GoalId& goal, const GeometricSnapshot& state) {
  ++version_;
  proofs_.emplace(static_key(goal, state), motion::PlanStatus::GoalInCollision);
  failed_goals_.insert(goal_key(goal));
}

motion::PlanStatus FailureMemo::proven_failure(const GoalId& goal,
                                               const GeometricSnapshot& state) const {
  auto it = proofs_.find(ik_key(goal, state));
  if (it != proofs_.end()) return it->second;
  it = proofs_.find(static_key(goal, state));
  if (it != proofs_.end()) return it->second;
  it = proofs_.find(world_key(goal, state));
  if (it != proofs_.end()) return it->second;
  return motion::PlanStatus::Success;
}

double FailureMemo::retry_work_share(const GoalId& goal, const GeometricSnapshot& state,
                                     long roadmap_growth) const {
  const auto it = budget_failures_.find(world_key(goal, state));
  if (it == budget_failures_.end() || roadmap_growth > it->second) return 1.0;
  return kBudgetRetryShare;
}

bool FailureMemo::failed_somewhere(const GoalId& goal) const {
  return failed_goals_.count(goal_key(goal)) > 0;
}

void FailureMemo::record_success(const GoalId& goal) {
  if (succeeded_goals_.insert(goal_key(goal)).second) ++version_;
}

bool FailureMemo::succeeded_somewhere(const GoalId& goal) const {
  return succeeded_goals_.count(goal_key(goal)) > 0;
}

bool FailureMemo::steers_away(const GoalId& goal, const std::vector<int>& grasps) const {
  if (!failed_somewhere(goal)) return false;
  for (int g : grasps)
    if (!failed_somewhere(GoalId{goal.kind, goal.target, goal.place, g})) return true;
  return false;  // every grasp failed here: they all count as possible (no dead end by this)
}

bool FailureMemo::ranks_behind_known(int target, int place, int grasp,
                                     const std::vector<int>& grasps) const {
  if (succeeded_somewhere(GoalId{kTransit, target, place, grasp})) return false;
  for (int g : grasps) {
    const GoalId known{kTransit, target, place, g};
    if (g == grasp || !succeeded_somewhere(known) || failed_somewhere(known)) continue;
    const auto it = budget_failure_counts_.find(goal_key(known));
    if (it == budget_failure_counts_.end() || it->second < kPreferenceBudgetFailures) return true;
  }
  return false;
}

bool FailureMemo::prefers_other_grasp(int target, int place, int grasp,
                                      const std::vector<int>& grasps,
                                      const std::vector<int>& places, int start_place) {
  return ranks_behind_known(target, place, grasp, grasps) &&
         preference_is_safe(target, grasps, places, start_place);
}

bool FailureMemo::preference_is_safe(int target, const std::vector<int>& grasps,
                                     const std::vector<int>& places, int start_place) {
  SafeCache& cache = safe_cache_[target];
  if (cache.version == version_) return cache.safe;
  // The target's part of the relaxed task as a graph: nodes 0..np-1 are (on target place),
  // np..np+ng-1 are (holding target grasp); a pick-up is an edge place -> grasp, a put-down an
  // edge grasp -> place. Its other preconditions (hand empty, ...) are the same for every grasp.
  std::vector<int> at = places;
  if (start_place >= 0 && std::find(at.begin(), at.end(), start_place) == at.end())
    at.push_back(start_place);
  const std::size_t np = at.size(), ng = grasps.size(), n = np + ng;
  std::vector<char> pick(np * ng), pick_preferred(np * ng), put(np * ng);
  bool any_refused = false;
  for (std::size_t i = 0; i < np; ++i) {
    for (std::size_t j = 0; j < ng; ++j) {
      const std::size_t e = i * ng + j;
      pick[e] = !steers_away(GoalId{kTransit, target, at[i], grasps[j]}, grasps);
      pick_preferred[e] = pick[e] && !ranks_behind_known(target, at[i], grasps[j], grasps);
      any_refused = any_refused || pick[e] != pick_preferred[e];
      put[e] =
          i < places.size() && !steers_away(GoalId{kTransfer, target, at[i], grasps[j]}, grasps);
    }
  }
  auto closure = [&](std::size_t start, const std::vector<char>& picks) {
    std::vector<char> reached(n, 0);
    std::vector<std::size_t> frontier{start};
    reached[start] = 1;
    while (!frontier.empty()) {
      const std::size_t v = frontier.back();
      frontier.pop_back();
      for (std::size_t w = 0; w < n; ++w) {
        if (reached[w]) continue;
        const bool edge =
            v < np ? (w >= np && picks[v * ng + (w - np)]) : (w < np && put[w * ng + (v - np)]);
        if (edge) {
          reached[w] = 1;
          frontier.push_back(w);
        }
      }
    }
    return reached;
  };
  bool safe = true;
  for (std::size_t s = 0; any_refused && safe && s < n; ++s)
    safe = closure(s, pick) == closure(s, pick_preferred);
  cache = SafeCache{version_, safe};
  return safe;
}

}  // namespace attache::manipulation
