// Motion benchmark (issue 4): transit and transfer queries in the tables, dexterity and
// dexterity_board scenes; ours (certified lazy PRM on our distance engine, roadmap reused) vs.
// OMPL PRM and RRTConnect with FCL discrete checking (DiscreteMotionValidator, default
// resolution), same queries, same run. Per planner: success rate, median and max time, path
// length, and edges of returned paths that collide under a dense FCL check (1 mm steps). Then
// roadmap reuse: our first query (roadmap build included) vs. the median of the next N.
//
//   bench_motion [--time-limit S] [--reuse N] [--objects K] [--scenes a,b,..]
//                [--manipulation 0|1] [--ompl 0|1] [--verbose 0|1]
//
// --ompl 0 leaves out the OMPL rows (for profiling ours; the comparison needs them).
//
// Queries are joint-space, so every planner solves the same problem: transit = initial
// configuration -> pre-grasp of an object (IK, clear); transfer = object held, lifted above its
// support -> above a free place. Validity for all planners: every pair (links vs. statics,
// self, movables; held object vs. statics, movables, non-gripper links) > safety distance.

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>

#include "core/inverse_kinematics.h"
#include "core/scene_loader.h"
#include "planner/motion/cartesian_path.h"
#include "planner/motion/motion_planner.h"
#include "planner/motion/proximity_clearance_world.h"
#include "planner/motion/scene_bodies.h"
#include "tests/planner/motion/support/fcl_clearance_world.h"

using namespace attache;
using namespace attache::motion;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kDenseStep = 1e-3;  ///< [m]
constexpr double kLift = 0.05;       ///< [m] above the support for transfer ends
constexpr double kRefereeSlack = 2 * testing::FclClearanceWorld::kSlack;
/// The manipulation section's per-query limits: the module's defaults (planner/modules).
constexpr std::uint64_t kManipulationWork = 8000;
constexpr double kManipulationTimeLimit = 30.0;

/// --verbose 1: one stderr line of MotionStats per query of ours (where the time goes).
bool g_verbose = false;

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// CPU time of the whole process (all threads) [s]: wall time is meaningless on a loaded
/// machine, and every planner here may use more than one thread (OMPL's PRM does).
double cpu_now() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

struct Query {
  std::string name, kind;  // kind: transit / transfer
  Eigen::VectorXd start, goal;
  WorldState state;  // held object for transfers
};

struct Run {
  bool ok = false;
  double seconds = 0, length = 0;
  double cpu = 0;  ///< process CPU seconds
  int colliding_edges = 0;
};

/// Every pair a configuration of `state` must keep apart (static + dynamic).
std::vector<BodyPair> all_pairs(const Scene& scene, const WorldState& s) {
  const MotionBounds bounds(*scene.robot);
  std::vector<BodyPair> pairs = moving_pairs(static_pairs(scene), bounds);
  for (int m = 0; m < static_cast<int>(scene.movables.size()); ++m) {
    if (m == s.held) continue;
    for (const BodyPair& p : movable_pairs(scene, m)) pairs.push_back(p);
    if (s.held >= 0) pairs.push_back(attached_movable_pairs(m).front());
  }
  if (s.held >= 0) {
    for (const BodyPair& p : attached_pairs(scene)) pairs.push_back(p);
  }
  return pairs;
}

GeometryState geometry_of(const Scene& scene, const WorldState& s) {
  GeometryState g;
  g.X_WM = s.X_WM;
  if (s.held >= 0) {
    Attachment a;
    a.movable = s.held;
    a.link = scene.robot->tool_link();
    a.X_LO = scene.movables[s.held].find_grasp(s.held_grasp)->X_OG.inverse();
    g.attached = a;
  }
  return g;
}

/// FCL validity and dense edge check for one query's geometry.
class Referee {
 public:
  Referee(const Scene& scene, const testing::FclClearanceWorld& fcl, const WorldState& s)
      : scene_(scene),
        model_(fcl.make_model(all_pairs(scene, s), geometry_of(scene, s))),
        query_(model_->new_query()) {
    const GeometryState g = geometry_of(scene, s);
    const TriangleMesh* held = s.held >= 0 ? &scene.movables[s.held].mesh_O : nullptr;
    bounds_ = std::make_unique<MotionBounds>(*scene.robot, g.attached, held);
    travel_weights_ = bounds_->link_radii().colwise().maxCoeff().transpose();
    if (g.attached) {
      travel_weights_ = travel_weights_.cwiseMax(bounds_->body_weights({BodyKind::Attached, 0}));
    }
  }
  bool valid(const Eigen::VectorXd& q) {
    query_->set_configuration(q);
    return query_->all_at_least(scene_.options.safety_distance + kRefereeSlack);
  }
  bool edge_collides(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    const Eigen::VectorXd dq = b - a;
    const int steps =
        std::max(1, static_cast<int>(std::ceil(travel_weights_.dot(dq.cwiseAbs()) / kDenseStep)));
    for (int k = 0; k <= steps; ++k) {
      query_->set_configuration(a + dq * (static_cast<double>(k) / steps));
      if (!query_->all_at_least(scene_.options.safety_distance - kRefereeSlack)) return true;
    }
    return false;
  }
  int colliding_edges(const std::vector<Eigen::VectorXd>& path) {
    int n = 0;
    for (std::size_t i = 0; i + 1 < path.size(); ++i) n += edge_collides(path[i], path[i + 1]);
    return n;
  }

 private:
  const Scene& scene_;
  std::unique_ptr<ClearanceModel> model_;
  std::unique_ptr<ClearanceQuery> query_;
  std::unique_ptr<MotionBounds> bounds_;
  Eigen::VectorXd travel_weights_;
};

std::optional<Eigen::VectorXd> clear_ik(const Scene& scene, Referee& referee, const Isometry3& X_WG,
                                        const Eigen::VectorXd& seed) {
  IkOptions ik;
  ik.max_solutions = 8;
  ik.seed = 7;
  for (const Eigen::VectorXd& q : solve_ik(*scene.robot, scene.X_WR, X_WG, seed, ik)) {
    if (referee.valid(q)) return q;
  }
  return std::nullopt;
}

std::vector<Query> make_queries(const Scene& scene, const testing::FclClearanceWorld& fcl,
                                int objects) {
  std::vector<Query> out;
  WorldState initial;
  initial.q = scene.q_initial;
  for (const MovableObject& m : scene.movables) initial.X_WM.push_back(m.X_WO);
  int made = 0;
  for (int m = 0; m < static_cast<int>(scene.movables.size()) && made < objects; ++m) {
    const MovableObject& obj = scene.movables[m];
    Referee empty_hand(scene, fcl, initial);
    for (const Grasp& g : obj.grasps) {
      const Isometry3 X_WG = obj.X_WO * g.X_OG;
      const auto pre =
          clear_ik(scene, empty_hand,
                   X_WG * Eigen::Translation3d(-g.approach_G.normalized() * g.approach_distance),
                   scene.q_initial);
      if (!pre) continue;
      WorldState held = initial;
      held.held = m;
      held.held_grasp = g.name;
      Referee carrying(scene, fcl, held);
      const auto lifted = clear_ik(
          scene, carrying, Eigen::Translation3d(kLift * obj.X_WO.linear().col(2)) * X_WG, *pre);
      if (!lifted) continue;
      std::optional<Eigen::VectorXd> above;
      std::string place_name;
      for (const Place& p : scene.places) {
        if (p.name == obj.initial_place) continue;
        const Isometry3 X_WG_above =
            Eigen::Translation3d(kLift * p.X_WP.linear().col(2)) * p.X_WP * g.X_OG;
        above = clear_ik(scene, carrying, X_WG_above, *lifted);
        if (above) {
          place_name = p.name;
          break;
        }
      }
      if (!above) continue;
      out.push_back({obj.name + "/" + g.name, "transit", scene.q_initial, *pre, initial});
      held.q = *lifted;
      out.push_back({obj.name + "->" + place_name, "transfer", *lifted, *above, held});
      ++made;
      break;
    }
  }
  return out;
}

Run run_ompl(const std::string& planner, const Scene& scene, const testing::FclClearanceWorld& fcl,
             const Query& q, double time_limit) {
  const int dof = scene.robot->dof();
  auto space = std::make_shared<ob::RealVectorStateSpace>(dof);
  ob::RealVectorBounds limits(dof);
  for (int j = 0; j < dof; ++j) {
    limits.setLow(j, scene.robot->lower_limits()[j]);
    limits.setHigh(j, scene.robot->upper_limits()[j]);
  }
  space->setBounds(limits);
  og::SimpleSetup ss(space);
  Referee checker(scene, fcl, q.state);
  ss.setStateValidityChecker([&](const ob::State* st) {
    const double* v = st->as<ob::RealVectorStateSpace::StateType>()->values;
    return checker.valid(Eigen::Map<const Eigen::VectorXd>(v, dof));
  });
  ob::ScopedState<> start(space), goal(space);
  for (int j = 0; j < dof; ++j) {
    start[j] = q.start[j];
    goal[j] = q.goal[j];
  }
  ss.setStartAndGoalStates(start, goal);
  if (planner == "PRM") {
    ss.setPlanner(std::make_shared<og::PRM>(ss.getSpaceInformation()));
  } else {
    ss.setPlanner(std::make_shared<og::RRTConnect>(ss.getSpaceInformation()));
  }
  const auto t0 = Clock::now();
  const double c0 = cpu_now();
  const ob::PlannerStatus status = ss.solve(time_limit);
  Run r;
  r.ok = status == ob::PlannerStatus::EXACT_SOLUTION;
  if (r.ok) ss.simplifySolution();  // OMPL's usual post-processing, timed like our shortcutting
  r.seconds = since(t0);
  r.cpu = cpu_now() - c0;
  if (!r.ok) return r;
  std::vector<Eigen::VectorXd> path;
  for (const ob::State* st : ss.getSolutionPath().getStates()) {
    path.push_back(Eigen::Map<const Eigen::VectorXd>(
        st->as<ob::RealVectorStateSpace::StateType>()->values, dof));
  }
  double length = 0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) length += (path[i + 1] - path[i]).norm();
  r.length = length;
  Referee referee(scene, fcl, q.state);
  r.colliding_edges = referee.colliding_edges(path);
  return r;
}

Run run_ours(MotionPlanner& planner, const Scene& scene, const testing::FclClearanceWorld& fcl,
             const Query& q, double time_limit, std::uint64_t seed) {
  QueryOptions o;
  o.time_budget = time_limit;
  o.seed = seed;
  WorldState s = q.state;
  s.q = q.start;
  const auto t0 = Clock::now();
  const double c0 = cpu_now();
  const MotionResult m = planner.plan_to(s, q.goal, o);
  Run r;
  r.seconds = since(t0);
  r.cpu = cpu_now() - c0;
  r.ok = m.ok();
  if (g_verbose) {
    const MotionStats& st = m.stats;
    std::fprintf(
        stderr,
        "  ours %s %s: %s cpu %.3f s | search %.3f (%d searches) shortcut %.3f (%d/%d) roadmap "
        "%.3f | work %llu pair queries %llu | nodes %d (+%d) | length %.2f -> %.2f\n",
        q.kind.c_str(), q.name.c_str(), to_string(m.status), r.cpu, st.search_seconds, st.searches,
        st.shortcut_seconds, st.shortcuts_accepted, st.shortcut_attempts, st.roadmap_seconds,
        static_cast<unsigned long long>(st.work), static_cast<unsigned long long>(st.pair_queries),
        st.roadmap_nodes, st.nodes_added, st.path_length_raw, st.path_length);
  }
  if (!r.ok) return r;
  r.length = m.stats.path_length;
  Referee referee(scene, fcl, q.state);
  r.colliding_edges = referee.colliding_edges(m.path);
  return r;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void report(const std::string& scene, const std::string& kind, const std::string& planner,
            const std::vector<Run>& runs) {
  std::vector<double> times, cpus, lengths;
  int ok = 0, colliding = 0;
  double worst = 0, worst_cpu = 0;
  for (const Run& r : runs) {
    times.push_back(r.seconds);
    cpus.push_back(r.cpu);
    worst = std::max(worst, r.seconds);
    worst_cpu = std::max(worst_cpu, r.cpu);
    if (r.ok) {
      ++ok;
      lengths.push_back(r.length);
      colliding += r.colliding_edges;
    }
  }
  std::printf("| %s | %s | %s | %d/%zu | %.3f | %.3f | %.3f | %.3f | %.2f | %d |\n", scene.c_str(),
              kind.c_str(), planner.c_str(), ok, runs.size(), median(cpus), worst_cpu,
              median(times), worst, median(lengths), colliding);
  std::fflush(stdout);
}

struct Timed {
  MotionResult result;
  double cpu = 0, wall = 0;
};

Timed timed(const std::string& what, const std::function<MotionResult()>& f) {
  Timed t;
  const auto t0 = Clock::now();
  const double c0 = cpu_now();
  t.result = f();
  t.cpu = cpu_now() - c0;
  t.wall = since(t0);
  if (g_verbose) {
    const MotionStats& st = t.result.stats;
    std::fprintf(stderr,
                 "  %s: %s cpu %.3f s | ik %.3f search %.3f (%d searches, +%d nodes) shortcut "
                 "%.3f | work %llu | %s\n",
                 what.c_str(), to_string(t.result.status), t.cpu, st.ik_seconds, st.search_seconds,
                 st.searches, st.nodes_added, st.shortcut_seconds,
                 static_cast<unsigned long long>(st.work), t.result.message.c_str());
  }
  return t;
}

/// Real transit/transfer queries (IK, certified approach and lift, roadmap search, shortcut) as
/// the manipulation modules issue them, with the module's deterministic work budget.
std::string manipulation_queries(MotionPlanner& planner, const std::string& scene_name) {
  const Scene& scene = planner.scene();
  std::map<std::string, std::vector<Timed>> runs;
  for (int m = 0; m < static_cast<int>(scene.movables.size()); ++m) {
    const MovableObject& obj = scene.movables[m];
    for (const Grasp& g : obj.grasps) {
      QueryOptions o;
      o.work_budget = kManipulationWork;
      o.time_budget = kManipulationTimeLimit;
      WorldState state = planner.initial_state();
      Timed pick = timed("pick " + obj.name + " " + g.name,
                         [&] { return planner.plan_transit(state, obj.name, g.name, o); });
      runs["transit"].push_back(pick);
      if (!pick.result.ok()) continue;
      state.q = pick.result.q_final;
      state.held = m;
      state.held_grasp = g.name;
      for (const Place& p : scene.places) {
        if (p.name == obj.initial_place) continue;
        Timed put = timed("place " + obj.name + " " + g.name + " " + p.name,
                          [&] { return planner.plan_transfer(state, p.name, o); });
        runs["transfer"].push_back(put);
        if (put.result.ok()) break;
      }
    }
  }
  std::string out;
  for (const auto& [kind, v] : runs) {
    std::vector<double> cpu, wall, work;
    int ok = 0;
    double worst = 0;
    for (const Timed& t : v) {
      cpu.push_back(t.cpu);
      wall.push_back(t.wall);
      work.push_back(static_cast<double>(t.result.stats.work));
      worst = std::max(worst, t.cpu);
      ok += t.result.ok();
    }
    char line[256];
    std::snprintf(line, sizeof line, "| %s | %s | %d/%zu | %.3f | %.3f | %.3f | %.0f |\n",
                  scene_name.c_str(), kind.c_str(), ok, v.size(), median(cpu), worst, median(wall),
                  median(work));
    out += line;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  double time_limit = 5.0;
  int reuse = 100, objects = 2;
  bool manipulation = true, ompl = true;
  std::string scenes = "tables,dexterity,dexterity_board";
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--time-limit"))
      time_limit = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--reuse"))
      reuse = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--objects"))
      objects = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--scenes"))
      scenes = argv[i + 1];
    else if (!std::strcmp(argv[i], "--manipulation"))
      manipulation = std::atoi(argv[i + 1]) != 0;
    else if (!std::strcmp(argv[i], "--verbose"))
      g_verbose = std::atoi(argv[i + 1]) != 0;
    else if (!std::strcmp(argv[i], "--ompl"))
      ompl = std::atoi(argv[i + 1]) != 0;
    else {
      std::fprintf(stderr,
                   "usage: bench_motion [--time-limit S] [--reuse N] [--objects K] [--scenes a,b] "
                   "[--manipulation 0|1] [--ompl 0|1] [--verbose 0|1]\n");
      return 64;
    }
  }
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(1);
  std::printf(
      "time limit %.1f s per query; colliding = edges of returned paths that collide under "
      "a dense FCL check (1 mm steps)\n\n",
      time_limit);
  std::printf("load average at start: %s\n\n", load_average().c_str());
  std::printf(
      "| scene | query | planner | success | median CPU s | max CPU s | median wall s | max wall s "
      "| median length | colliding edges |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  std::stringstream list(scenes);
  std::string name;
  std::vector<std::string> reuse_lines, manipulation_lines;
  while (std::getline(list, name, ',')) {
    const auto scene = std::make_shared<const Scene>(
        load_scene(std::string(ATTACHE_SOURCE_DIR) + "/scenes/" + name + ".yaml"));
    const testing::FclClearanceWorld fcl(*scene);
    const std::vector<Query> queries = make_queries(*scene, fcl, objects);
    MotionPlanner planner(scene, make_proximity_clearance_world(scene));
    const auto t_prep = Clock::now();
    planner.prepare();
    const double prepare_seconds = since(t_prep);
    for (const char* kind : {"transit", "transfer"}) {
      std::map<std::string, std::vector<Run>> runs;
      for (const Query& q : queries) {
        if (q.kind != kind) continue;
        runs["ours"].push_back(run_ours(planner, *scene, fcl, q, time_limit, 1));
        if (!ompl) continue;
        runs["OMPL PRM + FCL"].push_back(run_ompl("PRM", *scene, fcl, q, time_limit));
        runs["OMPL RRTConnect + FCL"].push_back(run_ompl("RRTConnect", *scene, fcl, q, time_limit));
      }
      for (const auto& [planner_name, r] : runs) report(name, kind, planner_name, r);
    }
    // Roadmap reuse: a fresh planner; the first query pays for the roadmap.
    if (reuse > 0 && !queries.empty()) {
      MotionPlanner fresh(scene, make_proximity_clearance_world(scene));
      std::vector<double> later, later_cpu;
      double first = 0, first_cpu = 0;
      for (int i = 0; i <= reuse; ++i) {
        const Run r = run_ours(fresh, *scene, fcl, queries[i % queries.size()], time_limit, i + 1);
        if (i == 0) {
          first = r.seconds;
          first_cpu = r.cpu;
        } else {
          later.push_back(r.seconds);
          later_cpu.push_back(r.cpu);
        }
      }
      char line[256];
      std::snprintf(line, sizeof line, "| %s | %.2f | %.2f | %.2f | %.4f | %.4f | %d |",
                    name.c_str(), prepare_seconds, first_cpu, first, median(later_cpu),
                    median(later), reuse);
      reuse_lines.push_back(line);
    }
    if (manipulation) manipulation_lines.push_back(manipulation_queries(planner, name));
  }
  std::printf(
      "\nRoadmap reuse (ours):\n\n| scene | roadmap build wall s | 1st query CPU s | 1st query "
      "wall s | median of next N CPU s | median of next N wall s | N |\n"
      "|---|---|---|---|---|---|---|\n");
  for (const auto& l : reuse_lines) std::printf("%s\n", l.c_str());
  if (manipulation) {
    std::printf(
        "\nManipulation queries (ours, IK + approach/lift + roadmap, reused roadmap): every "
        "object x grasp pick, then a put-down at the first free place that succeeds\n\n"
        "| scene | query | success | median CPU s | max CPU s | median wall s | median work |\n"
        "|---|---|---|---|---|---|---|\n");
    for (const auto& l : manipulation_lines) std::printf("%s", l.c_str());
  }
  std::printf("\nload average at end: %s\n", load_average().c_str());
  return 0;
}
