#include "planner/modules/failure_memo.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <utility>

namespace attache::manipulation {
namespace {

constexpr char kTransit = static_cast<char>(CallKind::Transit);
constexpr char kTransfer = static_cast<char>(CallKind::Transfer);
/// failed_goals_ flags: which proofs a goal failed with somewhere.
constexpr int kProvedNoIk = 1, kProvedInWorld = 2;
/// Bits per word of a reachability row.
constexpr std::size_t kWordBits = std::numeric_limits<std::uint64_t>::digits;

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

/// The target's part of the relaxed task as a graph: nodes 0..np-1 are (on target place),
/// np..np+ng-1 are (holding target grasp); pick[i * ng + j] is an edge place i -> grasp j,
/// put[i * ng + j] an edge grasp j -> place i. Row v of the result: the nodes reachable from v
/// (v included), as kWordBits-bit words (Warshall on bit rows; graphs have a few dozen nodes).
std::vector<std::uint64_t> reachability(std::size_t np, std::size_t ng,
                                        const std::vector<char>& pick,
                                        const std::vector<char>& put) {
  const std::size_t n = np + ng, words = (n + kWordBits - 1) / kWordBits;
  std::vector<std::uint64_t> r(n * words, 0);
  const auto set = [&](std::size_t from, std::size_t to) {
    r[from * words + to / kWordBits] |= std::uint64_t{1} << (to % kWordBits);
  };
  for (std::size_t v = 0; v < n; ++v) set(v, v);
  for (std::size_t i = 0; i < np; ++i) {
    for (std::size_t j = 0; j < ng; ++j) {
      if (pick[i * ng + j]) set(i, np + j);
      if (put[i * ng + j]) set(np + j, i);
    }
  }
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t v = 0; v < n; ++v)
      if ((r[v * words + k / kWordBits] >> (k % kWordBits)) & 1U)
        for (std::size_t x = 0; x < words; ++x) r[v * words + x] |= r[k * words + x];
  return r;
}

}  // namespace

void FailureMemo::record(const GoalId& goal, const GeometricSnapshot& state,
                         motion::PlanStatus status, long roadmap_growth) {
  ++version_;
  switch (status) {
    case motion::PlanStatus::NoIkSolution:
      proofs_.emplace(ik_key(goal, state), status);
      failed_goals_[goal_key(goal)] |= kProvedNoIk;
      break;
    case motion::PlanStatus::GoalInCollision:
      proofs_.emplace(world_key(goal, state), status);
      failed_goals_[goal_key(goal)] |= kProvedInWorld;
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
  failed_goals_[goal_key(goal)] |= kProvedInWorld;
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

void FailureMemo::set_freeable_places(std::vector<bool> freeable) {
  ++version_;
  freeable_ = std::move(freeable);
}

std::vector<bool> FailureMemo::freeable_places(std::vector<bool> initially_free,
                                               const std::vector<int>& initial_places) {
  for (int p : initial_places)
    if (p >= 0 && static_cast<std::size_t>(p) < initially_free.size())
      initially_free[static_cast<std::size_t>(p)] = true;
  return initially_free;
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

const FailureMemo::Refusals& FailureMemo::refusals(int target, const std::vector<int>& grasps,
                                                   const std::vector<int>& places, int start_place,
                                                   bool prefer_known) {
  Refusals& r = refusals_[target];
  if (r.version == version_ && r.prefer_known == prefer_known && r.grasps == grasps &&
      r.places == places && r.start_place == start_place)
    return r;
  r.version = version_;
  r.prefer_known = prefer_known;
  r.grasps = grasps;
  r.places = places;
  r.start_place = start_place;
  r.at = places;
  if (start_place >= 0 && std::find(r.at.begin(), r.at.end(), start_place) == r.at.end())
    r.at.push_back(start_place);
  const std::size_t np = r.at.size(), ng = grasps.size();
  // Without knowledge every pick-up is possible, and every put-down onto a place that is not
  // only a start place and whose (free ?p) can become true (set_freeable_places: with the
  // informed domain a place under another object's footprint never does, so a way through it is
  // no way); the other preconditions (hand empty, ...) are the same either way.
  // A NoIkSolution proof holds in every world (the tool pose alone decides it, and fail_fast
  // refuses the call in every state from then on): the relaxed check refuses it as well.
  std::vector<char> pick(np * ng, 1), put(np * ng, 0);
  for (std::size_t i = 0; i < places.size(); ++i) {
    const auto p = static_cast<std::size_t>(places[i]);
    if (freeable_.empty() || (places[i] >= 0 && p < freeable_.size() && freeable_[p]))
      std::fill(put.begin() + static_cast<long>(i * ng),
                put.begin() + static_cast<long>((i + 1) * ng), 1);
  }
  r.pick.assign(np * ng, RelaxedRefusal::None);
  r.put.assign(np * ng, RelaxedRefusal::None);
  const auto proofs = [&](char kind, std::size_t i, std::size_t j) {
    const auto it = failed_goals_.find(goal_key(GoalId{kind, target, r.at[i], grasps[j]}));
    return it == failed_goals_.end() ? 0 : it->second;
  };
  for (std::size_t e = 0; e < np * ng; ++e) {
    if (proofs(kTransit, e / ng, e % ng) & kProvedNoIk) {
      pick[e] = 0;
      r.pick[e] = RelaxedRefusal::SteeredAway;
    }
    if (put[e] && (proofs(kTransfer, e / ng, e % ng) & kProvedNoIk)) {
      put[e] = 0;
      r.put[e] = RelaxedRefusal::SteeredAway;
    }
  }
  const std::vector<std::uint64_t> without = reachability(np, ng, pick, put);
  const auto refuse = [&](std::vector<char>& edges, std::vector<RelaxedRefusal>& why, std::size_t e,
                          RelaxedRefusal reason) {
    if (!edges[e]) return;
    edges[e] = 0;
    if (reachability(np, ng, pick, put) == without)
      why[e] = reason;
    else
      edges[e] = 1;  // it would cut a way: the call stays possible for the heuristic
  };
  // A goal failure is proven for the world it was found in only: steered away from where that
  // cuts no way, then the preference on top.
  for (std::size_t e = 0; e < np * ng; ++e) {
    for (const char kind : {kTransit, kTransfer}) {
      if (!steers_away(GoalId{kind, target, r.at[e / ng], grasps[e % ng]}, grasps)) continue;
      if (kind == kTransit)
        refuse(pick, r.pick, e, RelaxedRefusal::SteeredAway);
      else
        refuse(put, r.put, e, RelaxedRefusal::SteeredAway);
    }
  }
  if (prefer_known)
    for (std::size_t e = 0; e < np * ng; ++e)
      if (ranks_behind_known(target, r.at[e / ng], grasps[e % ng], grasps))
        refuse(pick, r.pick, e, RelaxedRefusal::Preference);
  return r;
}

FailureMemo::RelaxedRefusal FailureMemo::relaxed_refusal(const GoalId& goal,
                                                         const std::vector<int>& grasps,
                                                         const std::vector<int>& places,
                                                         int start_place, bool prefer_known) {
  const Refusals& r = refusals(goal.target, grasps, places, start_place, prefer_known);
  const auto i = std::find(r.at.begin(), r.at.end(), goal.place) - r.at.begin();
  const auto j = std::find(grasps.begin(), grasps.end(), goal.grasp) - grasps.begin();
  if (i == static_cast<long>(r.at.size()) || j == static_cast<long>(grasps.size()))
    return RelaxedRefusal::None;  // not a place or grasp of the target's graph: nothing learnt
  const std::size_t e = static_cast<std::size_t>(i) * grasps.size() + static_cast<std::size_t>(j);
  return goal.kind == kTransit ? r.pick[e] : r.put[e];
}

bool FailureMemo::prefers_other_grasp(int target, int place, int grasp,
                                      const std::vector<int>& grasps,
                                      const std::vector<int>& places, int start_place) {
  return relaxed_refusal(GoalId{kTransit, target, place, grasp}, grasps, places, start_place,
                         true) == RelaxedRefusal::Preference;
}

}  // namespace attache::manipulation
