#include "planner/modules/manipulation_session.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <optional>
#include <stdexcept>

#include "core/error.h"
#include "core/scene_loader.h"
#include "planner/modules/data_paths.h"
#include "planner/modules/place_occupancy.h"
#include "planner/motion/motion_planner.h"
#include "planner/motion/proximity_clearance_world.h"

namespace attache::manipulation {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// CPU time of the whole process (every thread) [s].
double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// Adds the CPU time of its scope to `sink`.
class CpuTimer {
 public:
  explicit CpuTimer(double& sink) : sink_(sink), start_(process_cpu_seconds()) {}
  ~CpuTimer() { sink_ += process_cpu_seconds() - start_; }
  CpuTimer(const CpuTimer&) = delete;
  CpuTimer& operator=(const CpuTimer&) = delete;

 private:
  double& sink_;
  double start_;
};

/// Sums the per-query statistics of a call's attempts; sizes are the last attempt's.
void add_stats(motion::MotionStats& sum, const motion::MotionStats& s) {
  sum.seconds += s.seconds;
  sum.roadmap_seconds += s.roadmap_seconds;
  sum.ik_seconds += s.ik_seconds;
  sum.search_seconds += s.search_seconds;
  sum.shortcut_seconds += s.shortcut_seconds;
  sum.shortcut_attempts += s.shortcut_attempts;
  sum.shortcuts_accepted += s.shortcuts_accepted;
  sum.roadmap_nodes = s.roadmap_nodes;
  sum.roadmap_edges = s.roadmap_edges;
  sum.nodes_added += s.nodes_added;
  sum.searches += s.searches;
  sum.tree_samples += s.tree_samples;
  sum.tree_nodes += s.tree_nodes;
  sum.ik_solutions = s.ik_solutions;
  sum.goal_candidates = s.goal_candidates;
  sum.pair_queries += s.pair_queries;
  sum.work += s.work;
  sum.factor_cache_hits += s.factor_cache_hits;
  sum.path_length_raw = s.path_length_raw;
  sum.path_length = s.path_length;
}

/// Where the static probe puts the movables it takes out of the way: far below the floor [m].
constexpr double kOutOfTheWay = -50.0;
/// The static probe's work budget: this times what the failed call's goal stage used, plus
/// kStaticProbeSlack (the goal stage alone; a probe that finds a clear goal stops soon after).
constexpr std::uint64_t kStaticProbeFactor = 2, kStaticProbeSlack = 50;

/// Earlier trajectories of one call tried per new state (each a re-certification).
constexpr std::size_t kMaxReuseCandidates = 4;
/// Configuration evaluations one re-certification may spend (typically 20-60; a fresh plan of
/// the same call costs hundreds to thousands): beyond it the path is not re-used.
constexpr std::uint64_t kMaxReuseWork = 2000;
/// Waypoints this close (max-norm, rad) are the same configuration.
constexpr double kSameConfiguration = 1e-9;

/// The call's identity without the poses of movables other than the target: kind, arguments,
/// arm, held object and grasp, and the target's pose, as exact bytes.
std::string reuse_key(char kind, const GeometricSnapshot& state, int target, int place, int grasp) {
  std::string k;
  const auto put = [&k](const void* p, std::size_t n) { k.append(static_cast<const char*>(p), n); };
  k.push_back(kind);
  put(&target, sizeof target);
  put(&place, sizeof place);
  put(&grasp, sizeof grasp);
  put(&state.held, sizeof state.held);
  k += state.held_grasp;
  k.push_back('\0');
  put(state.q.data(), state.q.size() * sizeof(double));
  put(state.poses[target].data(), sizeof(double) * kPoseFluents);
  return k;
}

/// Index of the waypoint where a put-down releases the object (its placing configuration), or
/// -1 (pick-ups, or not found).
int release_waypoint(CallKind kind, const GeometricResult& r) {
  if (kind != CallKind::Transfer || r.q_goal.empty()) return -1;
  const auto& wps = r.trajectory.waypoints();
  for (std::size_t i = 0; i < wps.size(); ++i) {
    double d = 0;
    for (std::size_t j = 0; j < r.q_goal.size(); ++j)
      d = std::max(d, std::abs(wps[i].q[static_cast<long>(j)] - r.q_goal[j]));
    if (d < kSameConfiguration) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace

ManipulationSession::ManipulationSession(const ModuleOptions& options) : options_(options) {
  const char* trace = std::getenv(kTraceVariable);
  trace_ = trace != nullptr && *trace != '\0' && std::string(trace) != "0";
  const std::string path = resolve_data_path(options.scene, options.base_dir);
  scene_ = std::make_shared<Scene>(load_scene(path));
  if (options.safety_distance) scene_->options.safety_distance = *options.safety_distance;
  encoding_ = std::make_unique<DomainEncoding>(*scene_);
  motion::PlannerOptions po;
  po.roadmap.seed = options.seed;
  po.roadmap.threads = options.threads;
  po.initial_nodes = options.initial_nodes >= 0 ? options.initial_nodes : kDefaultInitialNodes;
  if (options.growth_batch > 0) po.connector.growth_batch = options.growth_batch;
  // One plan per session on a small roadmap touches a fraction of the geometry: building all of
  // it up front cost more than it saved (dexterity-01 0.078 -> 0.12 s CPU, dexterity-11 with
  // the board 0.81 -> 0.83 s median, 5 seeds), so the distance meshes stay lazy here.
  po.precompute_geometry = false;
  // Every planner option before the planner is built: it keeps its own copy of `po`.
  if (options.tree_work_fraction > 0) po.connector.tree_work_fraction = options.tree_work_fraction;
  std::shared_ptr<const Scene> scene = scene_;
  world_ = motion::make_proximity_clearance_world(scene);
  planner_ = std::make_unique<motion::MotionPlanner>(scene, world_, po);
  knowledge_ = std::make_unique<GeometricKnowledge>(scene, world_);
  recertifier_ = std::make_unique<PathRecertifier>(scene, world_);
  if (options.informed) {
    // The informed domain's put-down needs (free ?p), which only a pick-up from p adds: a place
    // the problem does not start free (the same occupancy the generator writes, from this scene
    // and its safety distance) and that is nobody's initial place is never usable, so the
    // relaxed check's way to a place must not run through it (FailureMemo::relaxed_refusal).
    std::vector<int> initial;
    for (int m = 0; m < static_cast<int>(scene_->movables.size()); ++m)
      initial.push_back(encoding_->initial_place(m));
    const std::vector<bool> freeable = FailureMemo::freeable_places(
        free_places(*scene_, *encoding_, scene_->options.safety_distance), initial);
    never_free_places_ = static_cast<int>(std::count(freeable.begin(), freeable.end(), false));
    memo_.set_freeable_places(freeable);
  }
}

ManipulationSession::~ManipulationSession() = default;

bool ManipulationSession::prepare() {
  if (prepared_) return true;
  const auto t0 = Clock::now();
  const CpuTimer prepare_cpu(stats_.prepare_cpu_seconds);
  // The initial roadmap takes seconds on a loaded machine: a cancel must stop it too.
  motion::PlanControl control;
  control.cancel = cancel_;
  const bool built = planner_->prepare(control);
  stats_.prepare_seconds += seconds_since(t0);
  if (!built) return false;
  if (trace_)
    std::fprintf(stderr, "[manipulation] roadmap: %d nodes, %d edges in %.3f s\n",
                 planner_->roadmap().num_nodes(), planner_->roadmap().num_edges(),
                 stats_.prepare_seconds);
  prepared_ = true;
  return true;
}

double ManipulationSession::tree_work_fraction() const {
  return planner_->options().connector.tree_work_fraction;
}

int ManipulationSession::max_goal_candidates() const {
  return options_.goal_candidates > 0 ? options_.goal_candidates
                                      : motion::QueryOptions{}.max_goal_candidates;
}

int ManipulationSession::roadmap_nodes() const {
  return planner_->roadmap().num_nodes();
}
int ManipulationSession::roadmap_edges() const {
  return planner_->roadmap().num_edges();
}

GeometricResult ManipulationSession::plan(CallKind kind, const GeometricSnapshot& state, int target,
                                          int place, int grasp, const std::string& key) {
  GeometricResult r;
  const int m = target;
  const int k = encoding_->grasp_of(m, grasp);
  if (k < 0) {
    r.status = motion::PlanStatus::NoIkSolution;
    r.message = "object '" + encoding_->movables()[m] + "' has no grasp '" +
                encoding_->grasps()[grasp] + "'";
    return r;
  }
  const std::string& grasp_name = scene_->movables[m].grasps[k].name;
  if (fail_fast(kind, state, target, place, grasp, r)) {
    if (trace_)
      std::fprintf(stderr, "[manipulation] %s %s %s %s: refused without motion planning: %s\n",
                   kind == CallKind::Transit ? "transit" : "transfer",
                   encoding_->movables()[m].c_str(), encoding_->places()[place].name.c_str(),
                   grasp_name.c_str(), r.message.c_str());
    return r;
  }
  const CpuTimer geometry_cpu(stats_.geometry_cpu_seconds);
  if (options_.reuse && reuse(kind, state, target, place, grasp, r)) return r;
  if (!prepare()) {
    r.status = motion::PlanStatus::Cancelled;
    r.message = "cancelled while building the roadmap";
    return r;
  }
  motion::QueryOptions q;
  // A retry of a call the CPU-time limit cut gets seeds of its own: the same seed on the same
  // roadmap would repeat the same work up to the same limit. Salted, not advanced along the
  // call's chain: the attempts advance along it (query_with_restarts), so the retry's first seed
  // would be the cut call's second attempt's.
  const auto cut = timed_out_.find(key);
  q.seed = call_seed(options_.seed,
                     cut == timed_out_.end() ? key : key + "#cut" + std::to_string(cut->second));
  // The work budget bounds the call deterministically (same seed, same result under any load);
  // the process CPU time (not the wall clock, which load stretches) is only an outer safety
  // limit, shared by the call's attempts.
  q.work_budget = options_.call_work > 0 ? options_.call_work : kDefaultCallWork;
  q.control = motion::PlanControl{}.with_cpu_budget(
      options_.call_budget_seconds > 0 ? options_.call_budget_seconds : kDefaultCallBudget);
  q.time_budget = 0;
  q.control.cancel = cancel_;
  if (options_.goal_candidates > 0) q.max_goal_candidates = options_.goal_candidates;
  motion::WorldState world = state.world_state();
  if (kind == CallKind::Transit) {
    world.held = -1;
    world.held_grasp.clear();
  } else {
    world.held = m;
    world.held_grasp = grasp_name;
  }
  const GoalId goal{static_cast<char>(kind), target, place, grasp};
  int attempts = options_.attempts;
  const double share = memo_.retry_work_share(goal, state, grown_nodes_);
  if (share < 1.0 && q.work_budget > 0) {
    // The same goal ran out of work with these object poses and the roadmap has not grown
    // since: not a proof, so it is tried again, but with one short attempt.
    ++stats_.budget_retries;
    q.work_budget = std::max<std::uint64_t>(
        1, static_cast<std::uint64_t>(share * static_cast<double>(q.work_budget)));
    attempts = 1;
  }
  const auto t0 = Clock::now();
  motion::MotionResult mr =
      query_with_restarts(kind, world, m, place, grasp_name, key, attempts, q);
  if (kind == CallKind::Transfer && mr.ok() && options_.home) return_home(world, m, q, mr);
  grown_nodes_ += mr.stats.nodes_added;
  const double took = seconds_since(t0);
  stats_.motion_seconds += took;
  if (trace_) {
    std::fprintf(
        stderr, "[manipulation] %s %s %s %s: %s (%.3f s, roadmap %d nodes, +%d, work %llu) %s\n",
        kind == CallKind::Transit ? "transit" : "transfer", encoding_->movables()[m].c_str(),
        encoding_->places()[place].name.c_str(), grasp_name.c_str(), motion::to_string(mr.status),
        took, mr.stats.roadmap_nodes, mr.stats.nodes_added,
        static_cast<unsigned long long>(mr.stats.work), mr.message.c_str());
  }
  // Only the call's CPU-time safety limit gives TimedOut here (no wall deadline is set; the
  // run's limit arrives as cancellation): a cut call depends on the load, so count it.
  if (mr.status == motion::PlanStatus::TimedOut) ++stats_.timed_out_calls;
  r.ok = mr.ok();
  r.status = mr.status;
  r.message = mr.message;
  r.stats = mr.stats;
  if (r.ok) {
    r.trajectory = std::move(mr.trajectory);
    r.q_after.assign(mr.q_final.data(), mr.q_final.data() + mr.q_final.size());
    r.q_goal.assign(mr.q_goal.data(), mr.q_goal.data() + mr.q_goal.size());
    r.pose_after = encode_pose(mr.X_WO_final);
    memo_.record_success(goal);
    if (options_.reuse) remember(kind, state, target, place, grasp, r);
  } else {
    memo_.record(goal, state, r.status, grown_nodes_);
    if (r.status == motion::PlanStatus::GoalInCollision &&
        fails_without_movables(kind, world, m, place, grasp_name, q, mr.stats.work))
      memo_.record_static_collision(goal, state);
  }
  return r;
}

motion::MotionResult ManipulationSession::query_with_restarts(
    CallKind kind, const motion::WorldState& world, int target, int place,
    const std::string& grasp_name, const std::string& key, int attempts, motion::QueryOptions q) {
  // A call that runs out of work is retried with a fresh seed (other IK goals, other tree
  // samples) on the roadmap the earlier attempts grew; the budgets sum to the call's. The
  // work a query needs is heavy-tailed: the first side_0 pick of a rear cube under the board
  // (dexterity_board, seed 10) used its whole 8000 evaluations in one attempt, while the same
  // pick from the next state, with another seed, took 720 (docs/benchmarks.md, Table II).
  const std::vector<double> shares = attempt_shares(attempts);
  const std::uint64_t total = q.work_budget;
  motion::MotionResult mr;
  motion::MotionStats sum;
  std::string budgets;
  // An attempt that ran out of work found clear goal configurations; a later attempt's goal-stage
  // failure (its other IK seed found none) is then no proof, and the memo would keep it as one.
  std::optional<motion::MotionResult> budget_failure;
  for (std::size_t attempt = 0; attempt < shares.size(); ++attempt) {
    if (attempt > 0) {
      q.seed = call_seed(q.seed, key);
      ++stats_.restarts;
    }
    q.work_budget =
        total == 0
            ? 0
            : std::max<std::uint64_t>(
                  1, static_cast<std::uint64_t>(shares[attempt] * static_cast<double>(total)));
    if (kind == CallKind::Transit) {
      mr = planner_->plan_transit(world, scene_->movables[target].name, grasp_name, q);
    } else {
      const int scene_place = encoding_->places()[place].scene_place;
      mr = planner_->plan_transfer(world, scene_->places[scene_place].name, q);
    }
    add_stats(sum, mr.stats);
    budgets += (budgets.empty() ? "" : "+") + std::to_string(q.work_budget);
    if (trace_ && shares.size() > 1)
      std::fprintf(stderr,
                   "[manipulation]   attempt %zu: %s (%.3f s, +%d nodes, work %llu of %llu, %d "
                   "searches, %d tree rounds, seed %016llx)\n",
                   attempt + 1, motion::to_string(mr.status), mr.stats.seconds,
                   mr.stats.nodes_added, static_cast<unsigned long long>(mr.stats.work),
                   static_cast<unsigned long long>(q.work_budget), mr.stats.searches,
                   mr.stats.tree_samples, static_cast<unsigned long long>(q.seed));
    // Only a budget failure is worth another seed: the others are decided at the goal (IK,
    // clearance), by the start, or by the caller (cancel, wall clock).
    if (mr.status != motion::PlanStatus::NoPath || total == 0) break;
    budget_failure = mr;
  }
  if (budget_failure && (mr.status == motion::PlanStatus::NoIkSolution ||
                         mr.status == motion::PlanStatus::GoalInCollision)) {
    const std::string later = std::string(motion::to_string(mr.status)) + ": " + mr.message;
    mr = std::move(*budget_failure);
    mr.message += " (a later attempt: " + later + ")";
  }
  mr.stats = sum;
  if (mr.status == motion::PlanStatus::NoPath && shares.size() > 1)
    mr.message = "no path in " + std::to_string(shares.size()) + " attempts (work " + budgets +
                 " configuration evaluations); last: " + mr.message;
  return mr;
}

bool ManipulationSession::reuse(CallKind kind, const GeometricSnapshot& state, int target,
                                int place, int grasp, GeometricResult& r) {
  const auto it = reusable_.find(reuse_key(static_cast<char>(kind), state, target, place, grasp));
  if (it == reusable_.end()) return false;
  const auto t0 = Clock::now();
  motion::WorldState world = state.world_state();
  if (kind == CallKind::Transit) {
    world.held = -1;
    world.held_grasp.clear();
  } else {
    world.held = target;
    world.held_grasp = scene_->movables[target].grasps[encoding_->grasp_of(target, grasp)].name;
  }
  // Cancellation and the call's CPU-time limit stop a re-certification as they stop a query.
  motion::PlanControl control = motion::PlanControl{}.with_cpu_budget(
      options_.call_budget_seconds > 0 ? options_.call_budget_seconds : kDefaultCallBudget);
  control.cancel = cancel_;
  // Newest first: the latest state is usually the closest to this one.
  std::size_t tried = 0;
  for (auto c = it->second.rbegin(); c != it->second.rend() && tried < kMaxReuseCandidates;
       ++c, ++tried) {
    std::vector<int> moved;
    for (int k = 0; k < static_cast<int>(state.poses.size()); ++k) {
      if (k == target) continue;
      if (c->poses[k] != state.poses[k]) moved.push_back(k);
    }
    std::vector<Eigen::VectorXd> path;
    for (const auto& w : c->result.trajectory.waypoints()) path.push_back(w.q);
    std::uint64_t work = 0;
    const PathRecertifier::Outcome outcome = recertifier_->certify(
        path, release_waypoint(kind, c->result), world, moved, control, kMaxReuseWork, &work);
    const bool ok = outcome == PathRecertifier::Outcome::Certified;
    if (trace_) {
      std::string names;
      for (int k : moved) names += (names.empty() ? "" : ", ") + encoding_->movables()[k];
      std::fprintf(stderr,
                   "[manipulation] %s %s %s: earlier trajectory %s against %s (%.3f s, work "
                   "%llu)\n",
                   kind == CallKind::Transit ? "transit" : "transfer",
                   encoding_->movables()[target].c_str(), encoding_->places()[place].name.c_str(),
                   ok                                             ? "re-certified"
                   : outcome == PathRecertifier::Outcome::Stopped ? "not re-certified (stopped)"
                                                                  : "refused",
                   names.c_str(), seconds_since(t0), static_cast<unsigned long long>(work));
    }
    if (outcome == PathRecertifier::Outcome::Stopped) {
      // Nothing proven either way: not re-used, and no other candidate either (the same stop).
      ++stats_.reuse_stops;
      return false;
    }
    if (!ok) {
      ++stats_.reuse_rejects;
      continue;
    }
    ++stats_.reused;
    r = c->result;
    r.stats = motion::MotionStats{};
    r.stats.seconds = seconds_since(t0);
    r.stats.work = work;
    r.stats.roadmap_nodes = planner_->roadmap().num_nodes();
    r.stats.roadmap_edges = planner_->roadmap().num_edges();
    r.message = "re-used from an earlier state (re-certified against the moved objects)";
    stats_.motion_seconds += r.stats.seconds;
    return true;
  }
  return false;
}

void ManipulationSession::remember(CallKind kind, const GeometricSnapshot& state, int target,
                                   int place, int grasp, const GeometricResult& r) {
  reusable_[reuse_key(static_cast<char>(kind), state, target, place, grasp)].push_back(
      Reusable{state.poses, r});
}

bool ManipulationSession::fails_without_movables(CallKind kind, const motion::WorldState& world,
                                                 int target, int place,
                                                 const std::string& grasp_name,
                                                 motion::QueryOptions q, std::uint64_t work_used) {
  // The failure memo keys a goal-in-collision by every object pose, so the search pays the goal
  // stage again in each new state (dexterity_board: the rear cubes' top grasps under the board,
  // 8 grasps x every state). If the goal also fails with the other movables out of the way, the
  // IK solutions examined from this arm start are blocked by the statics, the robot and the
  // objects involved: refused from the same start whatever the other objects' poses
  // (FailureMemo::record_static_collision).
  motion::WorldState bare = world;
  bool any = false;
  for (int k = 0; k < static_cast<int>(bare.X_WM.size()); ++k) {
    if (k == target || k == world.held) continue;
    bare.X_WM[k].translation().z() += kOutOfTheWay;
    any = true;
  }
  if (!any) return true;  // nothing else in the world: the failure already was static
  ++stats_.static_probes;
  q.work_budget = kStaticProbeFactor * work_used + kStaticProbeSlack;
  const motion::MotionResult probe =
      kind == CallKind::Transit
          ? planner_->plan_transit(bare, scene_->movables[target].name, grasp_name, q)
          : planner_->plan_transfer(bare,
                                    scene_->places[encoding_->places()[place].scene_place].name, q);
  const bool fails = probe.status == motion::PlanStatus::GoalInCollision ||
                     probe.status == motion::PlanStatus::NoIkSolution;
  if (fails) ++stats_.static_proofs;
  if (trace_)
    std::fprintf(stderr, "[manipulation]   without the other movables: %s (work %llu)%s\n",
                 motion::to_string(probe.status), static_cast<unsigned long long>(probe.stats.work),
                 fails ? ": refused from this arm start in every state from now on" : "");
  return fails;
}

void ManipulationSession::return_home(const motion::WorldState& world, int target,
                                      const motion::QueryOptions& q, motion::MotionResult& mr) {
  // After a put-down the arm goes back to where the scene starts it. Every hand-empty state then
  // has the same arm fluents, so the search recognises a state it has seen (putting an object
  // back where it was is the state before picking it up), instead of treating every retreat
  // configuration as a new state — with them, class II/III searches never end.
  motion::WorldState after = world;
  after.held = -1;
  after.held_grasp.clear();
  after.X_WM[target] = mr.X_WO_final;
  after.q = mr.q_final;
  if ((after.q - scene_->q_initial).cwiseAbs().maxCoeff() == 0.0) return;
  const motion::MotionResult home = planner_->plan_to(after, scene_->q_initial, q);
  // The way home is part of what the put-down cost, whether or not it was found.
  mr.stats.seconds += home.stats.seconds;
  mr.stats.nodes_added += home.stats.nodes_added;
  mr.stats.work += home.stats.work;
  if (!home.ok()) return;  // still a valid put-down; it just ends where the retreat does
  std::vector<Eigen::VectorXd> path = mr.path;
  path.insert(path.end(), home.path.begin() + 1, home.path.end());
  mr.trajectory = motion::Trajectory::from_path(
      path,
      motion::timing_limits(scene_->robot->velocity_limits(), planner_->options().default_velocity,
                            planner_->options().acceleration_per_velocity));
  mr.path = std::move(path);
  mr.q_final = home.q_final;
  mr.stats.roadmap_nodes = home.stats.roadmap_nodes;
  mr.stats.path_length += home.stats.path_length;
  ++stats_.home_returns;
}

bool ManipulationSession::fail_fast(CallKind kind, const GeometricSnapshot& state, int target,
                                    int place, int grasp, GeometricResult& r) {
  const EncodedPlace& p = encoding_->places()[place];
  r.status = motion::PlanStatus::GoalInCollision;
  if (kind == CallKind::Transfer) {
    if (p.scene_place < 0) {
      // Implicit start places exist only to pick objects up from where the scene put them.
      ++stats_.quick_rejects;
      r.message = "'" + p.name + "' is a start pose, not a place";
      return true;
    }
    for (int k = 0; k < static_cast<int>(state.poses.size()); ++k) {
      if (k == target) continue;
      if (knowledge_->blocks(target, p.X_WP, k, decode_pose(state.poses[k].data()))) {
        ++stats_.occupancy_rejects;
        r.message = "'" + p.name + "' is occupied: '" + encoding_->movables()[target] +
                    "' would be closer than the safety distance to '" + encoding_->movables()[k] +
                    "'";
        return true;
      }
    }
  }
  const motion::PlanStatus proven =
      memo_.proven_failure(GoalId{static_cast<char>(kind), target, place, grasp}, state);
  if (proven != motion::PlanStatus::Success) {
    ++stats_.learned_rejects;
    r.status = proven;
    r.message = proven == motion::PlanStatus::NoIkSolution
                    ? "no arm configuration reaches this tool pose (learnt from an earlier call)"
                    : "no usable goal configuration with these object poses (learnt from an "
                      "earlier call)";
    return true;
  }
  return false;
}

bool ManipulationSession::relaxed_check(CallKind kind, int target, int place, int grasp) {
  ++stats_.relaxed_calls;
  if (encoding_->grasp_of(target, grasp) < 0) return false;
  if (kind == CallKind::Transfer && encoding_->places()[place].scene_place < 0) return false;
  if (!options_.knowledge) return true;
  // A grasp that failed here before: steer the relaxed plan (and so the preferred operators) to
  // one that has not; with prefer_known, rank the untried grasps behind one known to work here.
  // Neither where it would cut the object's way to a place (FailureMemo::relaxed_refusal): a
  // failure proven in one world must not make another world a dead end for the heuristic.
  if (scene_places_.empty()) {
    const auto& places = encoding_->places();
    for (int p = 0; p < static_cast<int>(places.size()); ++p)
      if (places[p].scene_place >= 0) scene_places_.push_back(p);
  }
  switch (memo_.relaxed_refusal(GoalId{static_cast<char>(kind), target, place, grasp},
                                encoding_->grasp_ids(target), scene_places_,
                                encoding_->initial_place(target), options_.prefer_known)) {
    case FailureMemo::RelaxedRefusal::SteeredAway:
      ++stats_.relaxed_rejects;
      return false;
    case FailureMemo::RelaxedRefusal::Preference:
      ++stats_.preference_rejects;
      return false;
    case FailureMemo::RelaxedRefusal::None:
      break;
  }
  return true;
}

const GeometricResult& ManipulationSession::keep(const std::string& key, GeometricResult r) {
  // A call cut by the CPU-time safety limit (or cancelled) proves nothing about the geometry: it
  // answers "no" now, but is not this state's answer — the next call of it in the same state
  // plans again (with its own seed, plan()), up to kMaxTimedOutTries cuts; after those the cut
  // result is kept, so one state's call never costs more than that many limits.
  if (r.status == motion::PlanStatus::Cancelled ||
      (r.status == motion::PlanStatus::TimedOut && ++timed_out_[key] < kMaxTimedOutTries)) {
    uncached_ = std::move(r);
    return uncached_;
  }
  return cache_.insert_or_assign(key, std::move(r)).first->second;
}

const GeometricResult& ManipulationSession::check(CallKind kind, const GeometricSnapshot& state,
                                                  int target, int place, int grasp) {
  const std::string key = state.key(static_cast<char>(kind), target, place, grasp);
  (kind == CallKind::Transit ? stats_.transit_calls : stats_.transfer_calls)++;
  const auto it = cache_.find(key);
  const GeometricResult& r =
      it != cache_.end() ? it->second : keep(key, plan(kind, state, target, place, grasp, key));
  if (!r.ok) (kind == CallKind::Transit ? stats_.transit_failures : stats_.transfer_failures)++;
  return r;
}

const GeometricResult& ManipulationSession::apply(CallKind kind, const GeometricSnapshot& state,
                                                  int target, int place, int grasp) {
  const std::string key = state.key(static_cast<char>(kind), target, place, grasp);
  ++stats_.apply_calls;
  auto it = cache_.find(key);
  if (it != cache_.end()) {
    ++stats_.cache_hits;
    return it->second;
  }
  ++stats_.cache_misses;
  return keep(key, plan(kind, state, target, place, grasp, key));
}

GeometricSnapshot ManipulationSession::successor(const GeometricSnapshot& state, CallKind kind,
                                                 int target, int grasp,
                                                 const GeometricResult& result) const {
  GeometricSnapshot next = state;
  next.q = result.q_after;
  next.poses[target] = result.pose_after;
  if (kind == CallKind::Transit) {
    next.held = target;
    const int k = encoding_->grasp_of(target, grasp);
    next.held_grasp = k >= 0 ? scene_->movables[target].grasps[k].name : "";
  } else {
    next.held = -1;
    next.held_grasp.clear();
  }
  return next;
}

std::vector<ReplayStep> ManipulationSession::replay(
    const GeometricSnapshot& initial,
    const std::vector<std::pair<std::string, std::vector<std::string>>>& plan) {
  std::vector<ReplayStep> steps;
  GeometricSnapshot state = initial;
  for (const auto& [action, args] : plan) {
    ReplayStep s;
    s.action = action;
    s.args = args;
    CallKind kind;
    if (action == "pick-up") {
      kind = CallKind::Transit;
    } else if (action == "put-down") {
      kind = CallKind::Transfer;
    } else {
      throw std::invalid_argument("plan step '" + action +
                                  "' is not an action of the manipulation domain");
    }
    if (args.size() != 3)
      throw std::invalid_argument("plan step '" + action + "' needs 3 arguments");
    s.target = encoding_->find_movable(args[0]);
    s.place = encoding_->find_place(args[1]);
    s.grasp = encoding_->find_grasp(args[2]);
    if (s.target < 0 || s.place < 0 || s.grasp < 0)
      throw std::invalid_argument("plan step (" + action + " " + args[0] + " " + args[1] + " " +
                                  args[2] + ") names an object the scene does not have");
    s.before = state;
    const std::string key = state.key(static_cast<char>(kind), s.target, s.place, s.grasp);
    s.cached = cache_.count(key) > 0;
    s.result = apply(kind, state, s.target, s.place, s.grasp);
    if (!s.result.ok) {
      s.after = state;
      steps.push_back(std::move(s));
      break;  // the rest of the plan has no geometric meaning
    }
    state = successor(state, kind, s.target, s.grasp, s.result);
    s.after = state;
    steps.push_back(std::move(s));
  }
  return steps;
}

}  // namespace attache::manipulation
