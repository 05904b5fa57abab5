// The manipulation module library (the paper's libTraj.so): TFD/M entry points over a
// ManipulationSession. Sees the symbolic planner only through the public module API.
//
//   checkTransit  ?target ?place ?grasp   conditionchecker: can the empty hand reach and grasp
//   applyTransit  ... (q0)..(q6) (p0 ?target)..(p11 ?target)   effect: the grasp configuration
//   checkTransfer ?target ?place ?grasp   conditionchecker: can the held object be put at ?place
//   applyTransfer ... (q0)..(q6) (p0 ?target)..(p11 ?target)   effect: configuration, X_WP
//   initManipulation scene=.. seed=.. [safety=..] [budget=..] [threads=..] [nodes=..]
//   exitManipulation                       replays the plan for attacheManipulationReport()

#include <tfdm_interface.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "planner/modules/manipulation_report.h"
#include "planner/modules/manipulation_session.h"

namespace {

using attache::manipulation::CallKind;
using attache::manipulation::GeometricResult;
using attache::manipulation::GeometricSnapshot;
using attache::manipulation::ManipulationSession;
using nlohmann::json;

constexpr std::size_t kArgs = 3;  // ?target ?place ?grasp
/// Waypoints this close (max joint difference) are the planner's goal configuration [rad].
constexpr double kSameConfiguration = 1e-9;

struct LibraryState {
  std::unique_ptr<ManipulationSession> session;
  std::string base_dir;
  std::string report = "{}";
  const std::atomic<bool>* cancel = nullptr;
};

LibraryState& library() {
  static LibraryState state;
  return state;
}

ManipulationSession& session() {
  if (!library().session)
    throw std::logic_error("manipulation module called before initManipulation");
  return *library().session;
}

struct CallArgs {
  int target = -1, place = -1, grasp = -1;
};

CallArgs resolve(const ManipulationSession& s, const modules::ParameterList& params) {
  if (params.size() != kArgs)
    throw std::invalid_argument("manipulation module expects (?target ?place ?grasp), got " +
                                std::to_string(params.size()) + " parameters");
  CallArgs a;
  a.target = s.encoding().find_movable(params[0].value);
  a.place = s.encoding().find_place(params[1].value);
  a.grasp = s.encoding().find_grasp(params[2].value);
  if (a.target < 0 || a.place < 0 || a.grasp < 0)
    throw std::invalid_argument("manipulation module: (" + params[0].value + " " + params[1].value +
                                " " + params[2].value +
                                ") names an object the scene does not have");
  return a;
}

/// Arm and pose fluents through the numeric callback, in encoding order.
GeometricSnapshot read_snapshot(const ManipulationSession& s,
                                modules::numericalFluentCallbackType fluents) {
  const auto& enc = s.encoding();
  modules::NumericalFluentList list;
  for (const std::string& q : enc.arm_fluents()) list.emplace_back(q, modules::ParameterList{});
  for (const std::string& m : enc.movables())
    for (int k = 0; k < attache::manipulation::kPoseFluents; ++k)
      list.emplace_back(attache::manipulation::pose_fluent(k),
                        modules::ParameterList{modules::Parameter("o", "movable", m)});
  modules::NumericalFluentList* ptr = &list;
  if (!fluents(ptr))
    throw std::runtime_error("the planner does not know the manipulation fluents (q*, p* ?o)");
  GeometricSnapshot snap;
  std::size_t i = 0;
  for (int j = 0; j < enc.dof(); ++j) snap.q.push_back(list[i++].value);
  snap.poses.resize(enc.movables().size());
  for (auto& pose : snap.poses)
    for (double& v : pose) v = list[i++].value;
  return snap;
}

bool predicate_holds(modules::predicateCallbackType predicates, const std::string& name,
                     const std::vector<std::string>& args) {
  modules::ParameterList pl;
  for (const std::string& a : args) pl.emplace_back("", "", a);
  modules::PredicateList list{modules::Predicate(name, pl, false)};
  modules::PredicateList* ptr = &list;
  return predicates(ptr) && list[0].value;
}

double check(CallKind kind, const modules::ParameterList& params,
             modules::predicateCallbackType predicates,
             modules::numericalFluentCallbackType fluents, int relaxed) {
  ManipulationSession& s = session();
  const CallArgs a = resolve(s, params);
  if (relaxed != 0) {
    // The heuristic's question: answered from what the session knows, no motion planning.
    return s.relaxed_check(kind, a.target, a.place, a.grasp) ? 0.0 : modules::INFINITE_COST;
  }
  // The symbolic preconditions guarantee these; read them as the paper's modules do, so a
  // planner that calls us out of turn gets "does not hold" rather than a wrong motion.
  if (kind == CallKind::Transit) {
    if (!predicate_holds(predicates, "on", {params[0].value, params[1].value}))
      return modules::INFINITE_COST;
  } else if (!predicate_holds(predicates, "holding", {params[0].value, params[2].value})) {
    return modules::INFINITE_COST;
  }
  GeometricSnapshot snap = read_snapshot(s, fluents);
  return s.check(kind, snap, a.target, a.place, a.grasp).ok ? 0.0 : modules::INFINITE_COST;
}

int apply(CallKind kind, const modules::ParameterList& params,
          modules::numericalFluentCallbackType fluents, std::vector<double>& written) {
  ManipulationSession& s = session();
  const CallArgs a = resolve(s, params);
  const std::size_t dof = static_cast<std::size_t>(s.encoding().dof());
  if (written.size() != dof + attache::manipulation::kPoseFluents)
    throw std::invalid_argument(
        "manipulation effect module writes " + std::to_string(written.size()) +
        " fluents; the domain must list (q0).. and (p0 ?target)..(p11 ?target)");
  const GeometricSnapshot snap = read_snapshot(s, fluents);
  const GeometricResult& r = s.apply(kind, snap, a.target, a.place, a.grasp);
  if (!r.ok) return 0;
  std::copy(r.q_after.begin(), r.q_after.end(), written.begin());
  std::copy(r.pose_after.begin(), r.pose_after.end(), written.begin() + static_cast<long>(dof));
  return 1;
}

json pose_map(const ManipulationSession& s, const GeometricSnapshot& snap) {
  json poses = json::object();
  for (std::size_t m = 0; m < snap.poses.size(); ++m)
    poses[s.encoding().movables()[m]] = snap.poses[m];
  return poses;
}

json step_json(const ManipulationSession& s, const attache::manipulation::ReplayStep& st) {
  json j;
  j["action"] = st.action;
  j["args"] = st.args;
  j["cached"] = st.cached;
  j["status"] = attache::motion::to_string(st.result.status);
  j["message"] = st.result.message;
  json t;
  t["duration"] = st.result.trajectory.duration();
  json ts = json::array(), qs = json::array();
  for (const auto& w : st.result.trajectory.waypoints()) {
    ts.push_back(w.t);
    qs.push_back(std::vector<double>(w.q.data(), w.q.data() + w.q.size()));
  }
  t["t"] = std::move(ts);
  t["q"] = std::move(qs);
  j["trajectory"] = std::move(t);
  int release = -1;
  const auto& wps = st.result.trajectory.waypoints();
  for (std::size_t i = 0; i < wps.size() && !st.result.q_goal.empty(); ++i) {
    double d = 0;
    for (std::size_t k = 0; k < st.result.q_goal.size(); ++k)
      d = std::max(d, std::abs(wps[i].q[static_cast<long>(k)] - st.result.q_goal[k]));
    if (d < kSameConfiguration) {
      release = static_cast<int>(i);
      if (st.action == "put-down") break;  // placing comes before the retreat
    }
  }
  j["release_index"] = release;
  j["q_after"] = st.after.q;
  j["held_after"] = st.after.held >= 0 ? json(s.encoding().movables()[st.after.held]) : json();
  j["held_grasp_after"] = st.after.held_grasp;
  j["poses_after"] = pose_map(s, st.after);
  const auto& ms = st.result.stats;
  j["motion"] = {{"seconds", ms.seconds},         {"roadmap_seconds", ms.roadmap_seconds},
                 {"ik_seconds", ms.ik_seconds},   {"search_seconds", ms.search_seconds},
                 {"nodes_added", ms.nodes_added}, {"roadmap_nodes", ms.roadmap_nodes},
                 {"path_length", ms.path_length}, {"pair_queries", ms.pair_queries}};
  return j;
}

json stats_json(const ManipulationSession& s) {
  const auto& st = s.stats();
  return {{"transit_calls", st.transit_calls},
          {"transfer_calls", st.transfer_calls},
          {"transit_failures", st.transit_failures},
          {"transfer_failures", st.transfer_failures},
          {"apply_calls", st.apply_calls},
          {"cache_hits", st.cache_hits},
          {"cache_misses", st.cache_misses},
          {"relaxed_calls", st.relaxed_calls},
          {"quick_rejects", st.quick_rejects},
          {"occupancy_rejects", st.occupancy_rejects},
          {"learned_rejects", st.learned_rejects},
          {"budget_retries", st.budget_retries},
          {"restarts", st.restarts},
          {"relaxed_rejects", st.relaxed_rejects},
          {"preference_rejects", st.preference_rejects},
          {"home_returns", st.home_returns},
          {"reused", st.reused},
          {"static_probes", st.static_probes},
          {"static_proofs", st.static_proofs},
          {"reuse_rejects", st.reuse_rejects},
          {"reuse_stops", st.reuse_stops},
          {"timed_out_calls", st.timed_out_calls},
          {"occupancy_seconds", s.knowledge_stats().seconds},
          {"occupancy_checks", s.knowledge_stats().occupancy_checks},
          {"motion_seconds", st.motion_seconds},
          {"prepare_seconds", st.prepare_seconds},
          {"prepare_cpu_seconds", st.prepare_cpu_seconds},
          {"geometry_cpu_seconds", st.geometry_cpu_seconds},
          {"roadmap_nodes", s.roadmap_nodes()},
          {"roadmap_edges", s.roadmap_edges()},
          {"cached_results", s.cached_results()},
          {"never_free_places", s.never_free_places()}};
}

}  // namespace

#define ATTACHE_EXPORT __attribute__((visibility("default")))

extern "C" {

ATTACHE_EXPORT void initManipulation(int argc, char** argv) {
  std::vector<std::string> args(argv, argv + argc);
  attache::manipulation::ModuleOptions o = attache::manipulation::parse_module_options(args);
  if (o.base_dir.empty()) o.base_dir = library().base_dir;
  library().session.reset();
  library().report = "{}";
  library().session = std::make_unique<ManipulationSession>(o);
  library().session->set_cancel_flag(library().cancel);
  // The roadmap is built here, before the search, so a front end can show it as a phase.
  library().session->prepare();
}

ATTACHE_EXPORT void exitManipulation(const modules::RawPlan& plan, int, char**,
                                     modules::predicateCallbackType,
                                     modules::numericalFluentCallbackType fluents) {
  json report;
  try {
    ManipulationSession& s = session();
    const GeometricSnapshot initial = read_snapshot(s, fluents);
    std::vector<modules::RawAction> ordered(plan.begin(), plan.end());
    std::stable_sort(ordered.begin(), ordered.end(),
                     [](const modules::RawAction& a, const modules::RawAction& b) {
                       return a.start_time < b.start_time;
                     });
    std::vector<std::pair<std::string, std::vector<std::string>>> steps;
    for (const modules::RawAction& a : ordered) {
      std::vector<std::string> args;
      for (const modules::Parameter& p : a.parameters) args.push_back(p.value);
      steps.emplace_back(a.name, std::move(args));
    }
    report["initial"] = {{"q", initial.q}, {"poses", pose_map(s, initial)}};
    json js = json::array();
    for (const auto& st : s.replay(initial, steps)) js.push_back(step_json(s, st));
    report["steps"] = std::move(js);
    report["stats"] = stats_json(s);
    report["scene"] = s.scene().source_path;
    report["safety_distance"] = s.scene().options.safety_distance;
    report["motion_options"] = {{"tree_work_fraction", s.tree_work_fraction()},
                                {"max_goal_candidates", s.max_goal_candidates()}};
  } catch (const std::exception& e) {
    report["error"] = e.what();
    if (library().session) report["stats"] = stats_json(*library().session);
  }
  library().report = report.dump();
}

ATTACHE_EXPORT double checkTransit(const modules::ParameterList& params,
                                   modules::predicateCallbackType p,
                                   modules::numericalFluentCallbackType n, int relaxed) {
  return check(CallKind::Transit, params, p, n, relaxed);
}

ATTACHE_EXPORT int applyTransit(const modules::ParameterList& params,
                                modules::predicateCallbackType,
                                modules::numericalFluentCallbackType n, int,
                                std::vector<double>& written) {
  return apply(CallKind::Transit, params, n, written);
}

ATTACHE_EXPORT double checkTransfer(const modules::ParameterList& params,
                                    modules::predicateCallbackType p,
                                    modules::numericalFluentCallbackType n, int relaxed) {
  return check(CallKind::Transfer, params, p, n, relaxed);
}

ATTACHE_EXPORT int applyTransfer(const modules::ParameterList& params,
                                 modules::predicateCallbackType,
                                 modules::numericalFluentCallbackType n, int,
                                 std::vector<double>& written) {
  return apply(CallKind::Transfer, params, n, written);
}

/// The checkers answer relaxed questions (knowledge=1 makes the answers informative), and those
/// answers change as the session learns, so the planner must not memoize them; exact answers are
/// memoized by the session itself (keyed by the whole geometric state).
ATTACHE_EXPORT unsigned attacheModuleFlags(const char* function) {
  const std::string f = function != nullptr ? function : "";
  if (f == "checkTransit" || f == "checkTransfer")
    return modules::ATTACHE_MODULE_RELAXED | modules::ATTACHE_MODULE_NO_CACHE;
  return 0;
}

ATTACHE_EXPORT void attacheManipulationSetBaseDir(const char* dir) {
  library().base_dir = dir ? dir : "";
}

ATTACHE_EXPORT const char* attacheManipulationReport() {
  return library().report.c_str();
}

ATTACHE_EXPORT long attacheManipulationCalls() {
  return library().session ? library().session->calls() : 0;
}

ATTACHE_EXPORT void attacheManipulationSetCancelFlag(const void* flag) {
  library().cancel = static_cast<const std::atomic<bool>*>(flag);
  if (library().session) library().session->set_cancel_flag(library().cancel);
}

}  // extern "C"

VERIFY_INIT_MODULE_DEF(initManipulation);
VERIFY_EXIT_MODULE_DEF(exitManipulation);
VERIFY_CONDITIONCHECKER_DEF(checkTransit);
VERIFY_CONDITIONCHECKER_DEF(checkTransfer);
VERIFY_APPLYEFFECT_DEF(applyTransit);
VERIFY_APPLYEFFECT_DEF(applyTransfer);
