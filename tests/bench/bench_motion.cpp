// Motion benchmark (issue 4): the joint-space transit, transfer and way-home queries the
// manipulation modules actually issue in the tables, dexterity and dexterity_board scenes; ours
// (certified lazy PRM + certified trees on our distance engine, roadmap reused) vs. OMPL PRM and
// RRTConnect with FCL discrete checking (DiscreteMotionValidator, default resolution), same
// queries, same run, several roadmap/planner seeds. Per planner: success rate, median and max
// CPU time (per seed too, so the run-to-run spread is visible), path length, and edges of
// returned paths that collide under a dense FCL check (1 mm steps). Then roadmap reuse: our
// first query (roadmap build included) vs. the median of the next N, and (--manipulation 1) the
// full manipulation queries (IK, approach/lift, roadmap) as the modules issue them.
//
//   bench_motion [--time-limit S] [--reuse N] [--queries K] [--seeds N] [--scenes a,b,..]
//                [--manipulation 0|1] [--ompl 0|1] [--trees 0|1] [--nodes N]
//                [--tree-step R] [--tree-samples N] [--verbose 0|1] [--referee 0|1]
//                [--query-cache DIR] [--kinds a,b] [--keep-paths 0|1] [--ompl-planners a,b]
//                [--ompl-range R] [--tree-lazy 0|1] [--tree-probe R]
//                [--tree-certified-rounds N]
//
// --ompl 0 leaves out the OMPL rows (for profiling ours; the comparison needs them); --trees 0
// runs ours without the certified trees (ablation); --nodes N builds
// N-node initial roadmaps instead of the planner's 600 (the manipulation modules build 60-100).
//
// Where the queries come from: a separate planner (its own roadmap seed, never used for the
// timed rows) runs what the modules run — every object x grasp picked from the initial state
// (plan_transit), put down at the first place that works (plan_transfer), then the way home
// (plan_to q_initial with the object at its new place). The free-space part of each successful
// result (MotionResult::free_begin..free_end: after lift/withdraw, before approach/lowering) is
// a joint-space query. Queries whose straight segment is already free under the dense FCL check
// are left out (every planner solves them with one edge); of the rest, up to K per kind in
// scene order. Validity for all planners: every pair (links vs. statics, self, movables; held
// object vs. statics, movables, non-gripper links) > safety distance.
//
// OMPL's random streams are fixed per run: each OMPL run (planner, scene, query kind and name,
// seed index k = 1..N of --seeds) gets the seed splitmix64(FNV-1a-64("planner|scene|kind|name|k"))
// — derived mechanically from what names the run, never chosen by looking at results. Its state
// samplers (StateSpace::setup's projection-bounds estimate; RRTConnect's sampler_; PRM's
// valid-state and random-bounce samplers; the path repair of simplification, when a simplified
// path needs it) are allocated through StateSpace::setStateSamplerAllocator with
// RNG::setLocalSeed(seed mixed with the sampler's allocation index), and RNG::setSeed(seed) before
// the run fixes the instance seeds of OMPL's private generators created during it (the
// PathSimplifier's, PRM's rng_, GNAT's pivot selection; OMPL 1.5 reseeds its seed generator then,
// after logging that earlier generators are not affected). So a query with the same seed index
// draws the same numbers whatever else ran in the process (--scenes / --kinds / --ompl-planners
// subsets included). RRTConnect is then deterministic: the same validity checks, tree states and
// simplified path per run (only its CPU time varies). PRM is not and cannot be: it grows and
// expands its roadmap in time slices while another thread polls for a solution every millisecond,
// so how many of the (fixed) draws it uses before it stops depends on timing and load.

#include <ompl/base/PlannerData.h>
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
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>

#include "core/scene_loader.h"
#include "planner/motion/motion_planner.h"
#include "planner/motion/proximity_clearance_world.h"
#include "planner/motion/scene_bodies.h"
#include "planner/motion/seed_mix.h"
#include "tests/planner/motion/support/fcl_clearance_world.h"

using namespace attache;
using namespace attache::motion;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kDenseStep = 1e-3;  ///< [m]
constexpr double kRefereeSlack = 2 * testing::FclClearanceWorld::kSlack;
/// The manipulation section's per-query limits: the module's defaults (planner/modules).
constexpr std::uint64_t kManipulationWork = 8000;
constexpr double kManipulationTimeLimit = 30.0;

/// --verbose 1: one stderr line of MotionStats per query of ours (where the time goes).
bool g_verbose = false;
/// --referee 0: skip the dense FCL check of returned paths (profiling only: no colliding-edge
/// counts then; the check costs more CPU than the planners and drowns their profile).
bool g_referee = true;
/// --ompl-range R: RRTConnect's range [rad] (0: OMPL's default, 0.2 x the space's maximum
/// extent, 2.797 rad for this arm) — to compare step lengths with TreeOptions::step.
double g_ompl_range = 0;

/// FNV-1a (64 bit) of a run's name: a fixed, documented function, so OMPL's seeds follow from the
/// run's identity alone.
std::uint64_t fnv1a(const std::string& text) {
  constexpr std::uint64_t kOffsetBasis = 0xcbf29ce484222325ULL;
  constexpr std::uint64_t kPrime = 0x100000001b3ULL;
  std::uint64_t h = kOffsetBasis;
  for (const unsigned char c : text) {
    h ^= c;
    h *= kPrime;
  }
  return h;
}

/// OMPL's uniform real-vector sampler with a generator seeded by the bench, so a run's draws do
/// not depend on how many OMPL generators the process created before it.
class SeededOmplSampler : public ob::RealVectorStateSampler {
 public:
  SeededOmplSampler(const ob::StateSpace* space, std::uint32_t seed)
      : RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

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
  std::string name, kind;  // kind: transit / transfer / home
  Eigen::VectorXd start, goal;
  WorldState state;  // held object for transfers, objects where the plan left them
};

struct Run {
  int seed = 0;
  bool ok = false;
  double seconds = 0, length = 0;
  double cpu = 0;  ///< process CPU seconds
  int colliding_edges = 0;
  /// OMPL only (--verbose): validity checks of solve(), planner-data states, RRTConnect's range,
  /// the run's seed and how many state samplers the planner allocated from it.
  long long checks = 0;
  int states = 0;
  double range = 0;
  std::uint32_t ompl_seed = 0;
  int samplers = 0;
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

/// The seed of one OMPL run (see the header comment): `seed_index` is 1..N of --seeds.
std::uint32_t ompl_run_seed(const std::string& planner, const std::string& scene_name,
                            const Query& q, int seed_index) {
  return mix_seed(fnv1a(planner + "|" + scene_name + "|" + q.kind + "|" + q.name + "|" +
                        std::to_string(seed_index)));
}

Run run_ompl(const std::string& planner, const Scene& scene, const std::string& scene_name,
             const testing::FclClearanceWorld& fcl, const Query& q, double time_limit,
             int seed_index) {
  const std::uint32_t run_seed = ompl_run_seed(planner, scene_name, q, seed_index);
  // Before any OMPL object of this run exists: the generators OMPL keeps private (simplifier,
  // PRM's rng_, GNAT pivots) take their instance seeds from this sequence, in creation order.
  ompl::RNG::setSeed(run_seed);
  const int dof = scene.robot->dof();
  auto space = std::make_shared<ob::RealVectorStateSpace>(dof);
  ob::RealVectorBounds limits(dof);
  for (int j = 0; j < dof; ++j) {
    limits.setLow(j, scene.robot->lower_limits()[j]);
    limits.setHigh(j, scene.robot->upper_limits()[j]);
  }
  space->setBounds(limits);
  // Every state sampler of the run (header comment; PRM's valid-state sampler allocates its inner
  // one here too) gets its own stream: the run seed mixed with the allocation index, so two
  // samplers of one run never draw the same numbers.
  auto samplers = std::make_shared<int>(0);
  space->setStateSamplerAllocator([run_seed, samplers](const ob::StateSpace* s) {
    const std::uint64_t index = static_cast<std::uint64_t>((*samplers)++);
    return std::make_shared<SeededOmplSampler>(s,
                                               mix_seed((std::uint64_t{run_seed} << 32) | index));
  });
  og::SimpleSetup ss(space);
  Referee checker(scene, fcl, q.state);
  long long checks = 0;
  ss.setStateValidityChecker([&](const ob::State* st) {
    ++checks;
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
    auto rrt = std::make_shared<og::RRTConnect>(ss.getSpaceInformation());
    if (g_ompl_range > 0) rrt->setRange(g_ompl_range);
    ss.setPlanner(rrt);
  }
  const auto t0 = Clock::now();
  const double c0 = cpu_now();
  const ob::PlannerStatus status = ss.solve(time_limit);
  Run r;
  r.ok = status == ob::PlannerStatus::EXACT_SOLUTION;
  const long long solve_checks = checks;  // before the simplification's checks
  if (r.ok) ss.simplifySolution();  // OMPL's usual post-processing, timed like our shortcutting
  r.seconds = since(t0);
  r.cpu = cpu_now() - c0;
  r.checks = solve_checks;
  r.ompl_seed = run_seed;
  r.samplers = *samplers;
  if (g_verbose) {
    ob::PlannerData data(ss.getSpaceInformation());
    ss.getPlannerData(data);
    r.states = static_cast<int>(data.numVertices());
    if (const auto* rrt = dynamic_cast<const og::RRTConnect*>(ss.getPlanner().get()))
      r.range = rrt->getRange();
  }
  if (!r.ok) return r;
  std::vector<Eigen::VectorXd> path;
  for (const ob::State* st : ss.getSolutionPath().getStates()) {
    path.push_back(Eigen::Map<const Eigen::VectorXd>(
        st->as<ob::RealVectorStateSpace::StateType>()->values, dof));
  }
  double length = 0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) length += (path[i + 1] - path[i]).norm();
  r.length = length;
  if (!g_referee) return r;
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
        "  ours %s %s: %s cpu %.3f s | search %.3f (%d searches, trees %d/%d) shortcut %.3f "
        "(%d/%d) "
        "roadmap %.3f | work %llu pair queries %llu | nodes %d (+%d) | length %.2f -> %.2f\n",
        q.kind.c_str(), q.name.c_str(), to_string(m.status), r.cpu, st.search_seconds, st.searches,
        st.tree_samples, st.tree_nodes, st.shortcut_seconds, st.shortcuts_accepted,
        st.shortcut_attempts, st.roadmap_seconds, static_cast<unsigned long long>(st.work),
        static_cast<unsigned long long>(st.pair_queries), st.roadmap_nodes, st.nodes_added,
        st.path_length_raw, st.path_length);
  }
  if (!r.ok) return r;
  r.length = m.stats.path_length;
  if (!g_referee) return r;
  Referee referee(scene, fcl, q.state);
  r.colliding_edges = referee.colliding_edges(m.path);
  return r;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Summary {
  int ok = 0, n = 0, colliding = 0;
  int clean = 0;  ///< successes whose path has no colliding edge
  double median_cpu = 0, max_cpu = 0, median_wall = 0, max_wall = 0, median_length = 0;
  std::vector<double> seed_medians;  ///< median CPU per seed, in seed order
};

Summary summarise(const std::vector<Run>& runs, int seeds) {
  Summary out;
  std::vector<double> cpus, walls, lengths;
  std::vector<std::vector<double>> per_seed(seeds);
  for (const Run& r : runs) {
    ++out.n;
    cpus.push_back(r.cpu);
    walls.push_back(r.seconds);
    per_seed[r.seed].push_back(r.cpu);
    out.max_cpu = std::max(out.max_cpu, r.cpu);
    out.max_wall = std::max(out.max_wall, r.seconds);
    if (r.ok) {
      ++out.ok;
      lengths.push_back(r.length);
      out.colliding += r.colliding_edges;
      if (r.colliding_edges == 0) ++out.clean;
    }
  }
  out.median_cpu = median(cpus);
  out.median_wall = median(walls);
  out.median_length = median(lengths);
  for (const auto& v : per_seed) out.seed_medians.push_back(median(v));
  return out;
}

std::string join(const std::vector<double>& v, const char* format) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    char buf[32];
    std::snprintf(buf, sizeof buf, format, v[i]);
    out += (i ? " / " : "") + std::string(buf);
  }
  return out;
}

std::string report(const std::string& scene, const std::string& kind, const std::string& planner,
                   const Summary& s) {
  char line[512];
  std::snprintf(line, sizeof line,
                "| %s | %s | %s | %d/%d | %.4f | %.3f | %s | %.3f | %.2f | %d | %d/%d |\n",
                scene.c_str(), kind.c_str(), planner.c_str(), s.ok, s.n, s.median_cpu, s.max_cpu,
                join(s.seed_medians, "%.4f").c_str(), s.median_wall, s.median_length, s.colliding,
                s.clean, s.n);
  return line;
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
                 "  %s: %s cpu %.3f s | ik %.3f search %.3f (%d searches, +%d nodes, trees %d "
                 "rounds %d nodes) shortcut %.3f | work %llu | %s\n",
                 what.c_str(), to_string(t.result.status), t.cpu, st.ik_seconds, st.search_seconds,
                 st.searches, st.nodes_added, st.tree_samples, st.tree_nodes, st.shortcut_seconds,
                 static_cast<unsigned long long>(st.work), t.result.message.c_str());
  }
  return t;
}

/// The joint-space query inside a successful result (its free-space part).
Query free_part(const std::string& name, const std::string& kind, const MotionResult& r,
                WorldState state) {
  Query q;
  q.name = name;
  q.kind = kind;
  q.start = r.path[r.free_begin];
  q.goal = r.path[r.free_end];
  state.q = q.start;
  q.state = std::move(state);
  return q;
}

/// Runs what the manipulation modules run (every object x grasp picked from the initial state,
/// put down at the first place that works, then the way home) with the module's limits; the
/// timings go into the manipulation table, the free-space parts into `queries`.
std::string manipulation_queries(MotionPlanner& planner, const std::string& scene_name,
                                 std::vector<Query>& queries) {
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
      queries.push_back(free_part(obj.name + "/" + g.name, "transit", pick.result, state));
      state.q = pick.result.q_final;
      state.held = m;
      state.held_grasp = g.name;
      for (const Place& p : scene.places) {
        if (p.name == obj.initial_place) continue;
        Timed put = timed("place " + obj.name + " " + g.name + " " + p.name,
                          [&] { return planner.plan_transfer(state, p.name, o); });
        runs["transfer"].push_back(put);
        if (!put.result.ok()) continue;
        queries.push_back(
            free_part(obj.name + "/" + g.name + "->" + p.name, "transfer", put.result, state));
        WorldState after = state;
        after.held = -1;
        after.held_grasp.clear();
        after.X_WM[m] = put.result.X_WO_final;
        after.q = put.result.q_final;
        Timed home = timed("home after " + obj.name + " at " + p.name,
                           [&] { return planner.plan_to(after, scene.q_initial, o); });
        runs["home"].push_back(home);
        if (home.result.ok()) {
          queries.push_back(
              free_part(obj.name + "@" + p.name + "->home", "home", home.result, after));
        }
        break;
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

/// Up to `per_kind` queries of each kind whose straight segment is not free (dense FCL check).
std::vector<Query> hard_queries(const Scene& scene, const testing::FclClearanceWorld& fcl,
                                const std::vector<Query>& all, int per_kind) {
  std::vector<Query> out;
  std::map<std::string, int> taken;
  for (const Query& q : all) {
    if (taken[q.kind] >= per_kind) continue;
    Referee referee(scene, fcl, q.state);
    if (!referee.edge_collides(q.start, q.goal)) continue;
    out.push_back(q);
    ++taken[q.kind];
  }
  return out;
}

/// --query-cache DIR: the hard queries of scene S are read from DIR/S.txt if it exists (no
/// derivation run, no manipulation table), else derived and written there. For before/after
/// comparisons of planner changes on the same queries (a change in the planner also changes
/// which queries the derivation produces).
std::string g_query_cache;
/// --kinds a,b: time only queries of these kinds (transit, transfer, home; default all).
std::string g_kinds;
/// --ompl-planners a,b: run only these OMPL planners (PRM, RRTConnect; default both) — for
/// before/after experiments on one row; the comparison tables need both.
std::string g_ompl_planners;

void write_vector(std::ostream& out, const Eigen::VectorXd& v) {
  out << v.size();
  for (int i = 0; i < v.size(); ++i) out << ' ' << v[i];
  out << '\n';
}

Eigen::VectorXd read_vector(std::istream& in) {
  int n = 0;
  in >> n;
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) in >> v[i];
  return v;
}

void save_queries(const std::string& path, const std::vector<Query>& queries) {
  std::ofstream out(path);
  out.precision(17);
  out << queries.size() << '\n';
  for (const Query& q : queries) {
    out << q.name << '\n'
        << q.kind << '\n'
        << q.state.held << '\n'
        << (q.state.held_grasp.empty() ? "-" : q.state.held_grasp) << '\n';
    write_vector(out, q.start);
    write_vector(out, q.goal);
    out << q.state.X_WM.size() << '\n';
    for (const Isometry3& X : q.state.X_WM) {
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 4; ++c) out << X.matrix()(r, c) << ' ';
      }
      out << '\n';
    }
  }
}

bool load_queries(const std::string& path, std::vector<Query>& queries) {
  std::ifstream in(path);
  if (!in) return false;
  std::size_t n = 0;
  in >> n;
  for (std::size_t k = 0; k < n; ++k) {
    Query q;
    in >> q.name >> q.kind >> q.state.held >> q.state.held_grasp;
    if (q.state.held_grasp == "-") q.state.held_grasp.clear();
    q.start = read_vector(in);
    q.goal = read_vector(in);
    std::size_t poses = 0;
    in >> poses;
    for (std::size_t i = 0; i < poses; ++i) {
      Isometry3 X = Isometry3::Identity();
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 4; ++c) in >> X.matrix()(r, c);
      }
      q.state.X_WM.push_back(X);
    }
    q.state.q = q.start;
    queries.push_back(std::move(q));
  }
  return static_cast<bool>(in);
}

/// --nodes: initial roadmap size (0: the planner's default; the modules use 60-100).
int g_initial_nodes = 0;
/// --tree-step / --tree-samples / --tree-probe: TreeOptions (0: the planner's defaults; step and
/// samples set lazy_step / lazy_max_samples for lazy trees, else step / max_samples).
/// --tree-lazy 0|1: TreeOptions::lazy (-1: the default).
/// --tree-certified-rounds N: TreeOptions::certified_rounds of lazy trees (-1: the default).
double g_tree_step = 0;
int g_tree_samples = 0;
double g_tree_probe = 0;
int g_tree_lazy = -1;
int g_tree_certified_rounds = -1;
/// --keep-paths 0: found paths are not added to the roadmap (PlannerOptions::keep_paths).
bool g_keep_paths = true;

PlannerOptions planner_options(std::uint64_t roadmap_seed, bool trees) {
  PlannerOptions o;
  if (g_initial_nodes > 0) o.initial_nodes = g_initial_nodes;
  o.roadmap.seed = roadmap_seed;
  if (g_tree_lazy >= 0) o.connector.trees.lazy = g_tree_lazy != 0;
  if (g_tree_step > 0) {
    (o.connector.trees.lazy ? o.connector.trees.lazy_step : o.connector.trees.step) = g_tree_step;
  }
  if (g_tree_probe > 0) o.connector.trees.probe_resolution = g_tree_probe;
  if (g_tree_certified_rounds >= 0) o.connector.trees.certified_rounds = g_tree_certified_rounds;
  if (g_tree_samples > 0) {
    (o.connector.trees.lazy ? o.connector.trees.lazy_max_samples : o.connector.trees.max_samples) =
        g_tree_samples;
  }
  if (!trees) o.connector.trees.max_samples = 0;
  o.keep_paths = g_keep_paths;
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  double time_limit = 10.0;
  int reuse = 100, per_kind = 4, seeds = 3;
  bool manipulation = true, ompl = true, trees = true;
  std::string scenes = "tables,dexterity,dexterity_board";
  const auto usage = [] {
    std::fprintf(stderr,
                 "usage: bench_motion [--time-limit S] [--reuse N] [--queries K] [--seeds N] "
                 "[--scenes a,b] [--manipulation 0|1] [--ompl 0|1] [--trees 0|1] "
                 "[--nodes N] [--tree-step R] [--tree-samples N] [--verbose 0|1] [--referee 0|1] "
                 "[--query-cache DIR] [--kinds a,b] [--keep-paths 0|1] [--ompl-planners a,b] "
                 "[--ompl-range R] [--tree-lazy 0|1] [--tree-probe R] "
                 "[--tree-certified-rounds N]\n");
    return 64;
  };
  for (int i = 1; i < argc; i += 2) {
    // Every flag takes a value: a trailing one without it ran the whole default benchmark.
    if (i + 1 >= argc) return usage();
    if (!std::strcmp(argv[i], "--time-limit"))
      time_limit = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--reuse"))
      reuse = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--queries"))
      per_kind = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--seeds"))
      seeds = std::max(1, std::atoi(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--scenes"))
      scenes = argv[i + 1];
    else if (!std::strcmp(argv[i], "--manipulation"))
      manipulation = std::atoi(argv[i + 1]) != 0;
    else if (!std::strcmp(argv[i], "--verbose"))
      g_verbose = std::atoi(argv[i + 1]) != 0;
    else if (!std::strcmp(argv[i], "--keep-paths"))
      g_keep_paths = std::atoi(argv[i + 1]) != 0;
    else if (!std::strcmp(argv[i], "--kinds"))
      g_kinds = argv[i + 1];
    else if (!std::strcmp(argv[i], "--ompl-planners"))
      g_ompl_planners = argv[i + 1];
    else if (!std::strcmp(argv[i], "--ompl-range"))
      g_ompl_range = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--query-cache"))
      g_query_cache = argv[i + 1];
    else if (!std::strcmp(argv[i], "--referee"))
      g_referee = std::atoi(argv[i + 1]) != 0;
    else if (!std::strcmp(argv[i], "--ompl"))
      ompl = std::atoi(argv[i + 1]) != 0;
    else if (!std::strcmp(argv[i], "--nodes"))
      g_initial_nodes = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--tree-step"))
      g_tree_step = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--tree-samples"))
      g_tree_samples = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--tree-probe"))
      g_tree_probe = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--tree-certified-rounds"))
      g_tree_certified_rounds = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--tree-lazy"))
      g_tree_lazy = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--trees"))
      trees = std::atoi(argv[i + 1]) != 0;
    else
      return usage();
  }
  {
    // TreeOptions only asserts on these (Release: undefined or endless); refuse them here.
    const TreeOptions defaults;
    const bool lazy = g_tree_lazy >= 0 ? g_tree_lazy != 0 : defaults.lazy;
    const char* bad = nullptr;
    if (!std::isfinite(g_tree_step) || g_tree_step < 0)
      bad = "--tree-step must be a finite length >= 0 (0: the default)";
    else if (lazy && g_tree_step > 0 && g_tree_step < defaults.step)
      bad = "--tree-step of lazy trees (their lazy_step) must be >= TreeOptions::step";
    else if (!lazy && g_tree_step > defaults.lazy_step)
      bad = "--tree-step of certified trees must be <= TreeOptions::lazy_step";
    else if (!std::isfinite(g_tree_probe) || g_tree_probe < 0)
      bad = "--tree-probe must be a finite length >= 0 (0: the default)";
    if (bad != nullptr) {
      std::fprintf(stderr, "bench_motion: %s\n", bad);
      return 64;
    }
  }
  // Silences, among the rest, OMPL's error that RNG::setSeed comes after generation started:
  // run_ompl reseeds on purpose before every run (header comment).
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  std::printf(
      "time limit %.1f s per query; %d seeds; up to %d queries per kind and scene; trees %s; "
      "colliding = edges of returned paths that collide under a dense FCL check (1 mm steps)\n\n",
      time_limit, seeds, per_kind, trees ? "on" : "off");
  std::printf("load average at start: %s\n\n", load_average().c_str());
  std::stringstream list(scenes);
  std::string name;
  std::vector<std::string> rows, ratio_lines, reuse_lines, manipulation_lines;
  /// Seed of the planner that only derives the queries (never timed in the comparison).
  constexpr std::uint64_t kDerivationSeed = 1000;
  while (std::getline(list, name, ',')) {
    const auto scene = std::make_shared<const Scene>(
        load_scene(std::string(ATTACHE_SOURCE_DIR) + "/scenes/" + name + ".yaml"));
    const testing::FclClearanceWorld fcl(*scene);
    std::vector<Query> all, queries;
    const std::string cache = g_query_cache.empty() ? "" : g_query_cache + "/" + name + ".txt";
    if (cache.empty() || !load_queries(cache, queries)) {
      queries.clear();
      MotionPlanner deriver(scene, make_proximity_clearance_world(scene),
                            planner_options(kDerivationSeed, trees));
      deriver.prepare();
      const std::string lines = manipulation_queries(deriver, name, all);
      if (manipulation) manipulation_lines.push_back(lines);
      queries = hard_queries(*scene, fcl, all, per_kind);
      if (!cache.empty()) save_queries(cache, queries);
    }
    if (!g_kinds.empty()) {
      std::vector<Query> kept;
      for (Query& q : queries) {
        if (("," + g_kinds + ",").find("," + q.kind + ",") != std::string::npos)
          kept.push_back(std::move(q));
      }
      queries = std::move(kept);
    }
    std::fprintf(stderr, "%s: %zu queries from the manipulation run, %zu hard ones used\n",
                 name.c_str(), all.size(), queries.size());
    std::map<std::string, std::map<std::string, std::vector<Run>>> runs;  // kind -> planner
    for (int seed = 0; seed < seeds; ++seed) {
      MotionPlanner planner(scene, make_proximity_clearance_world(scene),
                            planner_options(static_cast<std::uint64_t>(seed) + 1, trees));
      const auto t_prep = Clock::now();
      const double c_prep = cpu_now();
      planner.prepare();
      std::fprintf(stderr, "%s seed %d: roadmap %.2f s CPU, %.2f s wall\n", name.c_str(), seed + 1,
                   cpu_now() - c_prep, since(t_prep));
      for (const Query& q : queries) {
        Run r = run_ours(planner, *scene, fcl, q, time_limit, static_cast<std::uint64_t>(seed) + 1);
        r.seed = seed;
        runs[q.kind]["ours"].push_back(r);
        if (!ompl) continue;
        for (const char* p : {"PRM", "RRTConnect"}) {
          if (!g_ompl_planners.empty() &&
              ("," + g_ompl_planners + ",").find(std::string(",") + p + ",") == std::string::npos)
            continue;
          Run o = run_ompl(p, *scene, name, fcl, q, time_limit, seed + 1);
          o.seed = seed;
          runs[q.kind][std::string("OMPL ") + p + " + FCL"].push_back(o);
          if (g_verbose) {
            std::fprintf(stderr,
                         "  OMPL %s %s %s seed %d (%u, %d samplers): %s cpu %.3f s length %.4f "
                         "colliding %d | checks %lld states %d range %.3f\n",
                         p, q.kind.c_str(), q.name.c_str(), seed + 1, o.ompl_seed, o.samplers,
                         o.ok ? "ok" : "failed", o.cpu, o.length, o.colliding_edges, o.checks,
                         o.states, o.range);
          }
        }
      }
    }
    for (const char* kind : {"transit", "transfer", "home"}) {
      if (!runs.count(kind)) continue;
      std::map<std::string, Summary> sums;
      for (const auto& [planner_name, r] : runs[kind]) {
        sums[planner_name] = summarise(r, seeds);
        rows.push_back(report(name, kind, planner_name, sums[planner_name]));
      }
      if (!ompl) continue;
      // Best OMPL configuration = lower median CPU among those with the higher success.
      std::string best;
      for (const auto& [planner_name, sm] : sums) {
        if (planner_name == "ours") continue;
        if (best.empty() || sm.ok > sums[best].ok ||
            (sm.ok == sums[best].ok && sm.median_cpu < sums[best].median_cpu)) {
          best = planner_name;
        }
      }
      const Summary& us = sums["ours"];
      const Summary& them = sums[best];
      std::vector<double> per_seed;
      for (int s = 0; s < seeds; ++s) {
        per_seed.push_back(us.seed_medians[s] > 0 ? them.seed_medians[s] / us.seed_medians[s] : 0);
      }
      char line[512];
      std::snprintf(line, sizeof line, "| %s | %s | %s %d/%d %.4f | %d/%d %.4f | %.1f× | %s | %s |",
                    name.c_str(), kind, best.c_str(), them.ok, them.n, them.median_cpu, us.ok, us.n,
                    us.median_cpu, us.median_cpu > 0 ? them.median_cpu / us.median_cpu : 0.0,
                    join(per_seed, "%.1f").c_str(),
                    us.ok >= them.ok && us.colliding == 0 ? "yes" : "no");
      ratio_lines.push_back(line);
    }
    // Roadmap reuse: a fresh planner; the first query pays for the roadmap.
    if (reuse > 0 && !queries.empty()) {
      MotionPlanner fresh(scene, make_proximity_clearance_world(scene), planner_options(1, trees));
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
      std::snprintf(line, sizeof line, "| %s | %.2f | %.2f | %.4f | %.4f | %d |", name.c_str(),
                    first_cpu, first, median(later_cpu), median(later), reuse);
      reuse_lines.push_back(line);
    }
  }
  std::printf(
      "| scene | query | planner | success | median CPU s | max CPU s | median CPU s per seed | "
      "median wall s | median length | colliding edges | successes without a colliding edge |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& l : rows) std::printf("%s", l.c_str());
  if (ompl) {
    std::printf(
        "\n| scene | query | best OMPL + FCL (success, median CPU s) | ours (success, median CPU "
        "s) | ratio | ratio per seed | equal success, 0 colliding "
        "|\n|---|---|---|---|---|---|---|\n");
    for (const auto& l : ratio_lines) std::printf("%s\n", l.c_str());
  }
  std::printf(
      "\nRoadmap reuse (ours, roadmap seed 1):\n\n| scene | 1st query CPU s (roadmap build "
      "included) | 1st query wall s | median of next N CPU s | median of next N wall s | N |\n"
      "|---|---|---|---|---|---|\n");
  for (const auto& l : reuse_lines) std::printf("%s\n", l.c_str());
  if (manipulation) {
    std::printf(
        "\nManipulation queries (ours, IK + approach/lift + roadmap, reused roadmap of the "
        "derivation planner): every object x grasp pick, a put-down at the first place that "
        "succeeds, then the way home\n\n"
        "| scene | query | success | median CPU s | max CPU s | median wall s | median work |\n"
        "|---|---|---|---|---|---|---|\n");
    for (const auto& l : manipulation_lines) std::printf("%s", l.c_str());
  }
  std::printf("\nload average at end: %s\n", load_average().c_str());
  return 0;
}
