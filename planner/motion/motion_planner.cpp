#include "planner/motion/motion_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>

#include "core/error.h"
#include "core/inverse_kinematics.h"
#include "planner/motion/factor_cache.h"
#include "planner/motion/path_checker.h"
#include "planner/motion/scene_bodies.h"

namespace attache::motion {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// Tolerance on a start configuration's joint limits (values read back from text, rounding).
constexpr double kLimitTolerance = 1e-9;

std::string body_name(const Scene& scene, const GeometryState& g, const BodyId& b) {
  switch (b.kind) {
    case BodyKind::Link:
      return "link " + scene.robot->links()[b.index].name;
    case BodyKind::Static:
      return scene.statics[b.index].name;
    case BodyKind::Movable:
      return scene.movables[b.index].name;
    case BodyKind::Attached:
      return "held " + (g.attached ? scene.movables[g.attached->movable].name : std::string("?"));
  }
  return "?";
}

std::string millimetres(double metres) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f mm", metres * 1e3);
  return buf;
}

std::vector<Eigen::VectorXd> reversed(std::vector<Eigen::VectorXd> v) {
  std::reverse(v.begin(), v.end());
  return v;
}

/// IkOptions::stop for a query: cancellation and the wall clock, polled between IK attempts (the
/// attempts for one pose took 60 ms of CPU under ASan, 0.2 s at load 6, past the integrated
/// planner's deadline). Not the work budget, which IK does not consume. `stopped` records that
/// it fired: a search cut short proves nothing about reachability.
std::function<bool()> ik_stop(const PlanControl& control, bool& stopped) {
  return [&control, &stopped] { return stopped = control.cancelled() || control.expired(); };
}

}  // namespace

PlanStatus stop_status(const PlanControl& control) {
  if (control.cancelled()) return PlanStatus::Cancelled;
  if (control.work_exhausted()) return PlanStatus::NoPath;
  return PlanStatus::TimedOut;
}

const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::Success:
      return "success";
    case PlanStatus::StartInvalid:
      return "start_invalid";
    case PlanStatus::NoIkSolution:
      return "no_ik_solution";
    case PlanStatus::GoalInCollision:
      return "goal_in_collision";
    case PlanStatus::NoPath:
      return "no_path";
    case PlanStatus::TimedOut:
      return "timed_out";
    case PlanStatus::Cancelled:
      return "cancelled";
  }
  return "unknown";
}

struct MotionPlanner::GoalCandidate {
  Eigen::VectorXd q_connect;          ///< where the roadmap path ends
  std::vector<Eigen::VectorXd> tail;  ///< certified motion after q_connect (excluding it)
  Eigen::VectorXd q_goal;
};

struct MotionPlanner::QueryContext {
  QueryOptions options;
  PlanControl control;
  MotionResult result;
  Clock::time_point t0 = Clock::now();
  std::uint64_t queries_before = 0;
  std::uint64_t hits_before = 0;
  std::uint64_t work_before = 0;
  /// Per-query factors outside the cache (approach/lift exemptions); their work counts too.
  std::vector<const DynamicFactor*> temporaries;
};

std::uint64_t MotionPlanner::work_used(const QueryContext& ctx) const {
  std::uint64_t total =
      roadmap_->stats().certifier.configurations + factors_->total_configurations();
  for (const DynamicFactor* f : ctx.temporaries) total += f->stats().configurations;
  return total - ctx.work_before;
}

MotionPlanner::MotionPlanner(std::shared_ptr<const Scene> scene,
                             std::shared_ptr<const ClearanceWorld> world, PlannerOptions options)
    : scene_(std::move(scene)), world_(std::move(world)), options_(options) {
  roadmap_ = std::make_unique<Roadmap>(*scene_, *world_, options_.roadmap);
  factors_ = std::make_unique<FactorCache>(*scene_, *world_,
                                           std::make_shared<const MotionBounds>(*scene_->robot),
                                           options_.roadmap.clearance_margin);
}

MotionPlanner::~MotionPlanner() = default;

std::size_t MotionPlanner::cached_factors() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return factors_->size();
}

bool MotionPlanner::prepare(const PlanControl& control) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!prepared_) build_initial(control);
  return prepared_;
}

void MotionPlanner::build_initial(const PlanControl& control) {
  if (options_.precompute_geometry)
    world_->precompute([&control] { return control.should_stop(); });
  const int missing = options_.initial_nodes - roadmap_->num_nodes();
  if (missing > 0) roadmap_->grow(missing, control);
  if (control.should_stop()) return;
  if (options_.connector.eager_edges && !roadmap_->certify_all(control)) return;
  prepared_ = true;
}

WorldState MotionPlanner::initial_state() const {
  WorldState s;
  s.q = scene_->q_initial;
  for (const MovableObject& m : scene_->movables) s.X_WM.push_back(m.X_WO);
  return s;
}

void MotionPlanner::check_state(const WorldState& state) const {
  const int dof = scene_->robot->dof();
  if (state.q.size() != dof) {
    throw Error(ExitCode::DataError, "configuration has " + std::to_string(state.q.size()) +
                                         " values, the robot has " + std::to_string(dof) +
                                         " joints");
  }
  if (state.X_WM.size() != scene_->movables.size()) {
    throw Error(ExitCode::DataError, "world state has " + std::to_string(state.X_WM.size()) +
                                         " object poses, the scene has " +
                                         std::to_string(scene_->movables.size()) + " movables");
  }
  if (state.held >= static_cast<int>(scene_->movables.size())) {
    throw Error(ExitCode::DataError, "held object index out of range");
  }
}

std::vector<DynamicFactor*> MotionPlanner::main_factors(const WorldState& state,
                                                        const Attachment* attachment) {
  std::vector<DynamicFactor*> result;
  for (int m = 0; m < static_cast<int>(scene_->movables.size()); ++m) {
    if (m == state.held) continue;
    result.push_back(factors_->movable(m, state.X_WM[m]));
  }
  if (attachment) {
    result.push_back(factors_->attached(*attachment));
    for (int m = 0; m < static_cast<int>(scene_->movables.size()); ++m) {
      if (m == state.held) continue;
      result.push_back(factors_->attached_movable(*attachment, m, state.X_WM[m]));
    }
  }
  return result;
}

Attachment MotionPlanner::held_attachment(const WorldState& state) const {
  const MovableObject& held = scene_->movables[state.held];
  const Grasp* grasp = held.find_grasp(state.held_grasp);
  if (grasp == nullptr) {
    throw Error(ExitCode::DataError,
                "held object '" + held.name + "' has no grasp '" + state.held_grasp + "'");
  }
  Attachment a;
  a.movable = state.held;
  a.link = scene_->robot->tool_link();
  a.X_LO = grasp->X_OG.inverse();  // the tool link frame is the grasp frame G
  return a;
}

bool MotionPlanner::begin(QueryContext& ctx) {
  ctx.control = ctx.options.control.with_budget(ctx.options.time_budget);
  ctx.work_before = work_used(ctx);
  ctx.queries_before = roadmap_->stats().certifier.pair_queries + factors_->total_pair_queries();
  ctx.hits_before = factors_->total_cache_hits();
  factors_->begin_query();

  if (!prepared_) {
    const auto t0 = Clock::now();
    build_initial(ctx.control);
    ctx.result.stats.roadmap_seconds += seconds_since(t0);
    if (!prepared_) {
      ctx.result.status = stop_status(ctx.control);
      ctx.result.message = "stopped while building the roadmap";
      return false;
    }
  }
  // The initial roadmap is the scene's, not the query's: the work budget starts after it.
  // temporaries are still empty: an absolute count (work_used subtracts work_before, so reset
  // it first — else a query on a prepared roadmap measured the session's total work)
  ctx.work_before = 0;
  ctx.work_before = work_used(ctx);
  if (ctx.options.work_budget > 0) {
    ctx.control.out_of_work = [this, &ctx] { return work_used(ctx) >= ctx.options.work_budget; };
  }
  return true;
}

MotionResult MotionPlanner::end(QueryContext& ctx) {
  MotionResult& r = ctx.result;
  r.stats.seconds = seconds_since(ctx.t0);
  r.stats.roadmap_nodes = roadmap_->num_nodes();
  r.stats.roadmap_edges = roadmap_->num_edges();
  r.stats.pair_queries = roadmap_->stats().certifier.pair_queries + factors_->total_pair_queries() -
                         ctx.queries_before;
  r.stats.factor_cache_hits = factors_->total_cache_hits() - ctx.hits_before;
  r.stats.work = work_used(ctx);
  if (r.status == PlanStatus::NoPath && ctx.control.work_exhausted()) {
    r.message = "work budget used up (" + std::to_string(r.stats.work) + " of " +
                std::to_string(ctx.options.work_budget) + " configuration evaluations)" +
                (r.message.empty() ? "" : ": " + r.message);
  }
  if (r.ok() && r.message.empty()) r.message = "ok";
  return r;
}

std::string MotionPlanner::closest_pair(const Eigen::VectorXd& q,
                                        const std::vector<DynamicFactor*>& factors,
                                        const std::optional<Attachment>& attachment) {
  GeometryState names;
  names.attached = attachment;
  const double s = scene_->options.safety_distance;
  const double want = s + options_.roadmap.clearance_margin;
  double worst = std::numeric_limits<double>::infinity();
  std::string what = "nothing";
  const auto consider = [&](const ClearanceModel& model, std::size_t i, double eta) {
    if (eta < worst) {
      worst = eta;
      what = body_name(*scene_, names, model.pair(i).a) + " and " +
             body_name(*scene_, names, model.pair(i).b);
    }
  };
  const auto query = roadmap_->model().new_query();
  query->set_configuration(q);
  for (std::size_t i = 0; i < roadmap_->model().num_pairs(); ++i) {
    consider(roadmap_->model(), i, query->lower_bound(i, want));
  }
  for (DynamicFactor* f : factors) {
    const std::vector<double> eta = f->all_bounds(q);
    for (std::size_t i = 0; i < eta.size(); ++i) consider(f->model(), i, eta[i]);
  }
  return what + " are " + millimetres(std::max(0.0, worst)) + " apart (safety distance " +
         millimetres(s) + ")";
}

bool MotionPlanner::start_ok(QueryContext& ctx, const Eigen::VectorXd& q,
                             const std::vector<DynamicFactor*>& factors,
                             const std::optional<Attachment>& attachment) {
  if (!scene_->robot->within_limits(q, kLimitTolerance)) {
    ctx.result.status = PlanStatus::StartInvalid;
    ctx.result.message = "the start configuration is outside the joint limits";
    return false;
  }
  PathChecker checker(*roadmap_, factors);
  GroupClearance c;
  if (checker.clearance(q, c, Eigen::VectorXd::Zero(q.size()))) return true;
  ctx.result.status = PlanStatus::StartInvalid;
  ctx.result.message =
      "the start configuration is not clear: " + closest_pair(q, factors, attachment);
  return false;
}

void MotionPlanner::finish(QueryContext& ctx, const Eigen::VectorXd& start,
                           const std::vector<Eigen::VectorXd>& head,
                           const std::vector<GoalCandidate>& candidates,
                           const std::vector<DynamicFactor*>& factors) {
  MotionResult& result = ctx.result;
  const auto t_search = Clock::now();
  std::vector<Eigen::VectorXd> goals;
  for (const GoalCandidate& c : candidates) goals.push_back(c.q_connect);
  ConnectorOptions connector = options_.connector;
  connector.max_new_nodes = ctx.options.max_new_nodes;
  connector.trees.seed = ctx.options.seed;
  connector.work_budget = ctx.options.work_budget;
  ConnectResult cr = connect_through_roadmap(*roadmap_, factors, start, goals, connector,
                                             ctx.control, result.stats);
  result.stats.search_seconds = seconds_since(t_search);
  if (cr.status != PlanStatus::Success) {
    result.status = cr.status;
    result.message = cr.message;
    return;
  }
  std::vector<Eigen::VectorXd> path = std::move(cr.path);
  const std::size_t raw_vertices = path.size();
  const GoalCandidate& goal = candidates[cr.goal];
  result.stats.path_length_raw = path_length(head) + path_length(path) + path_length(goal.tail);
  if (!goal.tail.empty()) result.stats.path_length_raw += (goal.tail.front() - path.back()).norm();
  if (ctx.options.shortcut && path.size() > 2) {
    const auto t_short = Clock::now();
    PathChecker checker(*roadmap_, factors);
    ShortcutOptions so = options_.shortcut;
    so.seed = ctx.options.seed;
    const ShortcutStats ss = shortcut_path(path, checker, so, ctx.control);
    result.stats.shortcut_attempts = ss.attempts;
    result.stats.shortcuts_accepted = ss.accepted;
    result.stats.shortcut_seconds = seconds_since(t_short);
  }
  if (options_.keep_paths && raw_vertices > 2) {
    // Every vertex was proven clear and every segment certified in the static group and in
    // each of `factors` (roadmap edges, tree edges, shortcuts alike).
    for (int e : roadmap_->add_certified_path(path)) {
      if (e < 0) continue;
      for (DynamicFactor* f : factors) f->mark_edge_free(*roadmap_, e);
    }
  }
  // head ends at start, path starts at start: join without repeating it.
  std::vector<Eigen::VectorXd> full = head;
  full.insert(full.end(), path.begin() + (head.empty() ? 0 : 1), path.end());
  result.free_begin = head.empty() ? 0 : head.size() - 1;
  result.free_end = full.size() - 1;
  full.insert(full.end(), goal.tail.begin(), goal.tail.end());
  result.trajectory = Trajectory::from_path(
      full, timing_limits(scene_->robot->velocity_limits(), options_.default_velocity,
                          options_.acceleration_per_velocity));
  result.stats.path_length = path_length(full);
  result.path = std::move(full);
  result.q_goal = goal.q_goal;
  result.q_final = result.path.back();
  result.status = PlanStatus::Success;
}

MotionResult MotionPlanner::plan_to(const WorldState& state, const Eigen::VectorXd& q_goal,
                                    const QueryOptions& options) {
  check_state(state);
  const int dof = scene_->robot->dof();
  if (q_goal.size() != dof) {
    throw Error(ExitCode::DataError, "goal configuration has " + std::to_string(q_goal.size()) +
                                         " values, the robot has " + std::to_string(dof) +
                                         " joints");
  }
  if (!scene_->robot->within_limits(q_goal, kLimitTolerance)) {
    throw Error(ExitCode::DataError, "goal configuration is outside the joint limits");
  }
  std::optional<Attachment> attachment;
  if (state.held >= 0) attachment = held_attachment(state);
  std::lock_guard<std::mutex> lock(mutex_);
  QueryContext ctx;
  ctx.options = options;
  if (!begin(ctx)) return end(ctx);
  const auto factors = main_factors(state, attachment ? &*attachment : nullptr);
  if (!start_ok(ctx, state.q, factors, attachment)) return end(ctx);
  finish(ctx, state.q, {}, {GoalCandidate{q_goal, {}, q_goal}}, factors);
  if (ctx.result.status == PlanStatus::GoalInCollision) {
    ctx.result.message =
        "the goal configuration is not clear: " + closest_pair(q_goal, factors, attachment);
  }
  if (ctx.result.ok() && attachment) {
    ctx.result.X_WO_final =
        tool_pose(*scene_->robot, scene_->X_WR, ctx.result.q_final) * attachment->X_LO;
  }
  return end(ctx);
}

std::vector<MotionPlanner::GoalCandidate> MotionPlanner::goal_candidates(
    QueryContext& ctx, const std::vector<Eigen::VectorXd>& solutions, PathChecker& goal_checker,
    const std::function<CandidateVerdict(const Eigen::VectorXd&, GoalCandidate&)>& motions,
    CandidateCounts& counts) {
  std::vector<GoalCandidate> candidates;
  GroupClearance c;
  const Eigen::VectorXd validity_only = Eigen::VectorXd::Zero(scene_->robot->dof());
  for (const Eigen::VectorXd& q : solutions) {
    // Solutions come nearest to the start first: a few usable ones are enough to connect.
    if (static_cast<int>(candidates.size()) >= ctx.options.max_goal_candidates) break;
    if (ctx.control.should_stop()) break;
    if (!goal_checker.clearance(q, c, validity_only)) {
      ++counts.not_clear;
      continue;
    }
    GoalCandidate cand;
    switch (motions(q, cand)) {
      case CandidateVerdict::Usable:
        candidates.push_back(std::move(cand));
        break;
      case CandidateVerdict::NoStraightMotion:
        ++counts.no_straight;
        break;
      case CandidateVerdict::Blocked:
        ++counts.blocked;
        break;
    }
  }
  ctx.result.stats.goal_candidates = static_cast<int>(candidates.size());
  return candidates;
}

MotionResult MotionPlanner::plan_transit(const WorldState& state, const std::string& object,
                                         const std::string& grasp_name,
                                         const QueryOptions& options) {
  check_state(state);
  const MovableObject* target = scene_->find_movable(object);
  if (target == nullptr) throw Error(ExitCode::DataError, "unknown object '" + object + "'");
  const int m = static_cast<int>(target - scene_->movables.data());
  const Grasp* grasp = target->find_grasp(grasp_name);
  if (grasp == nullptr) {
    throw Error(ExitCode::DataError, "object '" + object + "' has no grasp '" + grasp_name + "'");
  }
  if (state.held >= 0) {
    throw Error(ExitCode::DataError, "cannot pick up '" + object + "': the gripper holds '" +
                                         scene_->movables[state.held].name + "'");
  }
  const RobotModel& robot = *scene_->robot;
  std::lock_guard<std::mutex> lock(mutex_);
  QueryContext ctx;
  ctx.options = options;
  if (!begin(ctx)) return end(ctx);
  const auto factors = main_factors(state, nullptr);
  if (!start_ok(ctx, state.q, factors, std::nullopt)) return end(ctx);

  // Grasp and approach: only the fingers may come closer than the safety distance to the target.
  const auto t_ik = Clock::now();
  GeometryState geometry;
  geometry.X_WM = state.X_WM;
  const auto target_contact = factors_->make(movable_pairs(*scene_, m, finger_links(robot)),
                                             geometry, factors_->robot_bounds());
  ctx.temporaries.push_back(target_contact.get());
  std::vector<DynamicFactor*> contact;
  for (int k = 0; k < static_cast<int>(scene_->movables.size()); ++k) {
    if (k != m) contact.push_back(factors_->movable(k, state.X_WM[k]));
  }
  contact.push_back(target_contact.get());
  const Isometry3 X_WO = state.X_WM[m];
  const Isometry3 X_WG = X_WO * grasp->X_OG;
  const Isometry3 X_WG_pre =
      X_WG * Eigen::Translation3d(-grasp->approach_G.normalized() * grasp->approach_distance);
  IkOptions ik;
  ik.max_solutions = options.ik_solutions;
  ik.max_attempts = options.ik_attempts;
  ik.seed = options.seed;
  bool ik_stopped = false;
  ik.stop = ik_stop(ctx.control, ik_stopped);
  const std::vector<Eigen::VectorXd> solutions = solve_ik(robot, scene_->X_WR, X_WG, state.q, ik);
  ctx.result.stats.ik_solutions = static_cast<int>(solutions.size());
  if (ik_stopped) {
    ctx.result.stats.ik_seconds = seconds_since(t_ik);
    ctx.result.status = stop_status(ctx.control);
    ctx.result.message = "stopped while solving inverse kinematics";
    return end(ctx);
  }
  if (solutions.empty()) {
    ctx.result.stats.ik_seconds = seconds_since(t_ik);
    ctx.result.status = PlanStatus::NoIkSolution;
    ctx.result.message =
        "no arm configuration reaches grasp '" + grasp_name + "' of '" + object + "'";
    return end(ctx);
  }
  PathChecker contact_checker(*roadmap_, contact);
  CandidateCounts counts;
  const std::vector<GoalCandidate> candidates = goal_candidates(
      ctx, solutions, contact_checker,
      [&](const Eigen::VectorXd& q_grasp, GoalCandidate& cand) {
        const auto back =
            cartesian_path(robot, scene_->X_WR, q_grasp, X_WG_pre, options_.cartesian);
        if (!back) return CandidateVerdict::NoStraightMotion;
        const std::vector<Eigen::VectorXd> approach = reversed(*back);  // pre-grasp .. grasp
        if (!contact_checker.certify_path(approach)) return CandidateVerdict::Blocked;
        cand = {approach.front(), {approach.begin() + 1, approach.end()}, q_grasp};
        return CandidateVerdict::Usable;
      },
      counts);
  ctx.result.stats.ik_seconds = seconds_since(t_ik);
  if (ctx.control.should_stop()) {
    ctx.result.status = stop_status(ctx.control);
    ctx.result.message = "stopped while computing grasp configurations";
    return end(ctx);
  }
  if (candidates.empty()) {
    ctx.result.status = PlanStatus::GoalInCollision;
    ctx.result.message = "none of " + std::to_string(solutions.size()) +
                         " arm configurations for grasp '" + grasp_name + "' of '" + object +
                         "' is usable: " + std::to_string(counts.not_clear) + " not clear, " +
                         std::to_string(counts.no_straight) + " without a straight approach, " +
                         std::to_string(counts.blocked) + " with a blocked approach";
    if (counts.not_clear == static_cast<int>(solutions.size())) {
      ctx.result.message += "; closest: " + closest_pair(solutions.front(), contact, std::nullopt);
    }
    return end(ctx);
  }
  finish(ctx, state.q, {}, candidates, factors);
  ctx.result.X_WO_final = X_WO;
  return end(ctx);
}

MotionResult MotionPlanner::plan_transfer(const WorldState& state, const std::string& place_name,
                                          const QueryOptions& options) {
  check_state(state);
  const Place* place = scene_->find_place(place_name);
  if (place == nullptr) throw Error(ExitCode::DataError, "unknown place '" + place_name + "'");
  if (state.held < 0) {
    throw Error(ExitCode::DataError, "cannot put down at '" + place_name + "': the hand is empty");
  }
  const RobotModel& robot = *scene_->robot;
  const int h = state.held;
  const Attachment att = held_attachment(state);
  const Grasp& grasp = *scene_->movables[h].find_grasp(state.held_grasp);
  std::lock_guard<std::mutex> lock(mutex_);
  QueryContext ctx;
  ctx.options = options;
  if (!begin(ctx)) return end(ctx);
  const double s = scene_->options.safety_distance;
  // Lifting/lowering must end clear of the support by more than the safety distance.
  constexpr double kLiftClearance = 0.01;
  const double lift = std::max(options_.lift_distance, s + kLiftClearance);
  const auto bounds = factors_->bounds_for(att);
  GeometryState geometry;
  geometry.X_WM = state.X_WM;
  geometry.attached = att;

  std::vector<DynamicFactor*> others;  // robot vs. other movables, held object vs. them
  for (int k = 0; k < static_cast<int>(scene_->movables.size()); ++k) {
    if (k == h) continue;
    others.push_back(factors_->movable(k, state.X_WM[k]));
    others.push_back(factors_->attached_movable(att, k, state.X_WM[k]));
  }
  const auto with = [&others](std::initializer_list<DynamicFactor*> extra) {
    std::vector<DynamicFactor*> v = others;
    v.insert(v.end(), extra.begin(), extra.end());
    return v;
  };

  // Lift: the held object may touch whatever static it stands on at the start.
  const auto t_ik = Clock::now();
  const Eigen::VectorXd& q_start = state.q;
  const Isometry3 X_WG_start = tool_pose(robot, scene_->X_WR, q_start);
  const Isometry3 X_WO_start = X_WG_start * att.X_LO;
  std::vector<int> touching;
  {
    std::vector<BodyPair> vs_statics;
    for (int k = 0; k < static_cast<int>(scene_->statics.size()); ++k) {
      vs_statics.push_back({{BodyKind::Attached, 0}, {BodyKind::Static, k}});
    }
    const auto probe = factors_->make(vs_statics, geometry, bounds);
    const std::vector<double> eta = probe->all_bounds(q_start);
    for (std::size_t i = 0; i < eta.size(); ++i) {
      if (!(eta[i] > s)) touching.push_back(probe->model().pair(i).b.index);
    }
  }
  const auto lift_held = factors_->make(attached_pairs(*scene_, touching), geometry, bounds);
  ctx.temporaries.push_back(lift_held.get());
  const std::vector<DynamicFactor*> lift_factors = with({lift_held.get()});
  if (!start_ok(ctx, q_start, lift_factors, att)) return end(ctx);
  const Isometry3 X_WG_lifted =
      Eigen::Translation3d(lift * X_WO_start.linear().col(2)) * X_WG_start;
  const auto lift_path =
      cartesian_path(robot, scene_->X_WR, q_start, X_WG_lifted, options_.cartesian);
  if (!lift_path || !PathChecker(*roadmap_, lift_factors).certify_path(*lift_path)) {
    ctx.result.status = PlanStatus::StartInvalid;
    ctx.result.message = "the held object cannot be lifted straight off its support";
    return end(ctx);
  }

  // Place: lowered straight onto the support, released, gripper retreats along its approach.
  std::vector<int> place_support;
  if (const SceneObject* support = scene_->find_static(place->support)) {
    place_support.push_back(static_cast<int>(support - scene_->statics.data()));
  }
  const auto lower_held = factors_->make(attached_pairs(*scene_, place_support), geometry, bounds);
  ctx.temporaries.push_back(lower_held.get());
  const std::vector<DynamicFactor*> place_factors = with({lower_held.get()});
  GeometryState placed = geometry;
  placed.attached.reset();
  placed.X_WM[h] = place->X_WP;
  const auto release = factors_->make(movable_pairs(*scene_, h, finger_links(robot)), placed,
                                      factors_->robot_bounds());
  ctx.temporaries.push_back(release.get());
  std::vector<DynamicFactor*> retreat_factors, after_factors;
  for (int k = 0; k < static_cast<int>(scene_->movables.size()); ++k) {
    if (k != h) retreat_factors.push_back(factors_->movable(k, state.X_WM[k]));
  }
  after_factors = retreat_factors;
  retreat_factors.push_back(release.get());
  after_factors.push_back(factors_->movable(h, place->X_WP));

  const Isometry3 X_WG_place = place->X_WP * grasp.X_OG;
  const Isometry3 X_WG_above =
      Eigen::Translation3d(lift * place->X_WP.linear().col(2)) * X_WG_place;
  const Isometry3 X_WG_retreat =
      X_WG_place * Eigen::Translation3d(-grasp.approach_G.normalized() * grasp.approach_distance);
  IkOptions ik;
  ik.max_solutions = options.ik_solutions;
  ik.max_attempts = options.ik_attempts;
  ik.seed = options.seed;
  bool ik_stopped = false;
  ik.stop = ik_stop(ctx.control, ik_stopped);
  const std::vector<Eigen::VectorXd> solutions =
      solve_ik(robot, scene_->X_WR, X_WG_place, q_start, ik);
  ctx.result.stats.ik_solutions = static_cast<int>(solutions.size());
  if (ik_stopped) {
    ctx.result.stats.ik_seconds = seconds_since(t_ik);
    ctx.result.status = stop_status(ctx.control);
    ctx.result.message = "stopped while solving inverse kinematics";
    return end(ctx);
  }
  if (solutions.empty()) {
    ctx.result.stats.ik_seconds = seconds_since(t_ik);
    ctx.result.status = PlanStatus::NoIkSolution;
    ctx.result.message = "no arm configuration puts '" + scene_->movables[h].name + "' at '" +
                         place_name + "' with grasp '" + state.held_grasp + "'";
    return end(ctx);
  }
  PathChecker place_checker(*roadmap_, place_factors);
  PathChecker retreat_checker(*roadmap_, retreat_factors);
  PathChecker after_checker(*roadmap_, after_factors);
  CandidateCounts counts;
  GroupClearance c;
  const Eigen::VectorXd validity_only = Eigen::VectorXd::Zero(robot.dof());
  const std::vector<GoalCandidate> candidates = goal_candidates(
      ctx, solutions, place_checker,
      [&](const Eigen::VectorXd& q_place, GoalCandidate& cand) {
        const auto up =
            cartesian_path(robot, scene_->X_WR, q_place, X_WG_above, options_.cartesian);
        const auto away =
            cartesian_path(robot, scene_->X_WR, q_place, X_WG_retreat, options_.cartesian);
        if (!up || !away) return CandidateVerdict::NoStraightMotion;
        const std::vector<Eigen::VectorXd> lower = reversed(*up);  // above .. place
        if (!place_checker.certify_path(lower) || !retreat_checker.certify_path(*away) ||
            !after_checker.clearance(away->back(), c, validity_only)) {
          return CandidateVerdict::Blocked;
        }
        cand.q_connect = lower.front();
        cand.tail.assign(lower.begin() + 1, lower.end());
        cand.tail.insert(cand.tail.end(), away->begin() + 1, away->end());
        cand.q_goal = q_place;
        return CandidateVerdict::Usable;
      },
      counts);
  ctx.result.stats.ik_seconds = seconds_since(t_ik);
  if (ctx.control.should_stop()) {
    ctx.result.status = stop_status(ctx.control);
    ctx.result.message = "stopped while computing placing configurations";
    return end(ctx);
  }
  if (candidates.empty()) {
    ctx.result.status = PlanStatus::GoalInCollision;
    ctx.result.message = "none of " + std::to_string(solutions.size()) +
                         " arm configurations placing '" + scene_->movables[h].name + "' at '" +
                         place_name + "' is usable: " + std::to_string(counts.not_clear) +
                         " not clear, " + std::to_string(counts.no_straight) +
                         " without straight lowering/retreat, " + std::to_string(counts.blocked) +
                         " with lowering or retreat blocked";
    if (counts.not_clear == static_cast<int>(solutions.size())) {
      ctx.result.message += "; closest: " + closest_pair(solutions.front(), place_factors, att);
    }
    return end(ctx);
  }
  const auto main = main_factors(state, &att);
  // Withdraw: after the lift, an object held with a horizontal approach (a side grasp) backs
  // out the way the hand came in, by the approach distance. An object picked from under an
  // obstacle (the board of the dexterity scene) then starts the roadmap search in the open;
  // from under the board the search found no way out even after 3000 new nodes. Kept only
  // where it is straight and clear; top grasps (vertical approach) are left as they were.
  std::vector<Eigen::VectorXd> head = *lift_path;
  constexpr double kHorizontalApproach = 0.5;  // |cos| between approach and the lift direction
  const Vec3 approach_W = X_WG_start.linear() * grasp.approach_G.normalized();
  if (std::abs(approach_W.dot(X_WO_start.linear().col(2))) < kHorizontalApproach) {
    const Isometry3 X_WG_out =
        Eigen::Translation3d(-grasp.approach_distance * approach_W) * X_WG_lifted;
    const auto out = cartesian_path(robot, scene_->X_WR, head.back(), X_WG_out, options_.cartesian);
    if (out && PathChecker(*roadmap_, main).certify_path(*out))
      head.insert(head.end(), out->begin() + 1, out->end());
  }
  finish(ctx, head.back(), head, candidates, main);
  ctx.result.X_WO_final = place->X_WP;
  return end(ctx);
}

}  // namespace attache::motion
