#include "planner/modules/failure_memo.h"

namespace attache::manipulation {
namespace {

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
  if (g.kind == 't' && g.target >= 0 && g.target < static_cast<int>(state.poses.size()))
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
      break;
    default:
      break;
  }
}

void FailureMemo::record_static_collision(const GoalId& goal, const GeometricSnapshot& state) {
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
  succeeded_goals_.insert(goal_key(goal));
}

bool FailureMemo::succeeded_somewhere(const GoalId& goal) const {
  return succeeded_goals_.count(goal_key(goal)) > 0;
}

bool FailureMemo::prefers_other_grasp(int target, int place, int grasp,
                                      const std::vector<int>& grasps,
                                      const std::vector<int>& places) const {
  constexpr char kTransit = 't', kTransfer = 'f';
  if (succeeded_somewhere(GoalId{kTransit, target, place, grasp})) return false;
  for (int g : grasps) {
    if (g == grasp || !succeeded_somewhere(GoalId{kTransit, target, place, g}) ||
        failed_somewhere(GoalId{kTransit, target, place, g}))
      continue;
    // `g` picks the target here. It stands in for the untried grasps only while it can still be
    // put down somewhere else: once its put-downs failed at every other place, a plan needs
    // another grasp from here (no regrasp is possible), and refusing the untried ones would
    // make the heuristic call the state a dead end.
    for (int p : places)
      if (p != place && !failed_somewhere(GoalId{kTransfer, target, p, g})) return true;
  }
  return false;
}

}  // namespace attache::manipulation
