// MotionPlanner end to end on our distance engine: reachable picks and places in the tables and
// dexterity (board) scenes succeed with trajectories that start at the start, end at the goal
// and keep velocity limits; an object enclosed in a box fails quickly with a "no solution"
// reason, not a time-out; queries are deterministic for a seed; cancellation is honoured.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <thread>

#include "core/error.h"
#include "core/primitives.h"
#include "core/scene_loader.h"
#include "planner/motion/motion_planner.h"
#include "planner/motion/proximity_clearance_world.h"
#include "planner/motion/scene_bodies.h"
#include "tests/planner/motion/support/fcl_clearance_world.h"

namespace attache::motion {
namespace {

constexpr double kLimitSlack = 1e-6;
/// Small roadmaps keep CI fast; the planner grows them when a query needs more.
constexpr int kTestNodes = 300;
/// A query that needs longer than this is not "failing quickly" [s].
constexpr double kQuickFailure = 20.0;

std::shared_ptr<const Scene> load(const char* name) {
  return std::make_shared<const Scene>(
      load_scene(std::string(ATTACHE_SOURCE_DIR) + "/scenes/" + name + ".yaml"));
}

PlannerOptions test_options() {
  PlannerOptions o;
  o.initial_nodes = kTestNodes;
  return o;
}

/// Every waypoint of the path is clear by the safety distance under FCL (an independent check of
/// what the planner certified; dense edge checks are in test_edge_certifier).
void expect_path_clear_under_fcl(const Scene& scene, const MotionResult& r) {
  testing::FclClearanceWorld fcl(scene);
  const MotionBounds bounds(*scene.robot);
  const auto model =
      fcl.make_model(moving_pairs(static_pairs(scene), bounds), initial_geometry(scene));
  const auto query = model->new_query();
  for (const Eigen::VectorXd& q : r.path) {
    query->set_configuration(q);
    EXPECT_TRUE(query->all_at_least(scene.options.safety_distance));
  }
}

void expect_good_trajectory(const Scene& scene, const Eigen::VectorXd& start,
                            const MotionResult& r) {
  ASSERT_TRUE(r.ok()) << to_string(r.status) << ": " << r.message;
  ASSERT_FALSE(r.trajectory.empty());
  EXPECT_LE((r.trajectory.waypoints().front().q - start).norm(), 1e-9);
  EXPECT_LE((r.trajectory.waypoints().back().q - r.q_final).norm(), 1e-9);
  EXPECT_LE(r.trajectory.max_velocity_ratio(scene.robot->velocity_limits()), 1 + kLimitSlack);
  for (const Eigen::VectorXd& q : r.path) EXPECT_TRUE(scene.robot->within_limits(q, kLimitSlack));
  EXPECT_GT(r.stats.path_length, 0);
  EXPECT_LE(r.stats.path_length, r.stats.path_length_raw + 1e-9);
}

/// Picks `object` with the first grasp that works (some grasps are legitimately unreachable),
/// then places it at `place`.
void pick_and_place(MotionPlanner& planner, const std::string& object, const std::string& place) {
  const Scene& scene = planner.scene();
  const MovableObject* m = scene.find_movable(object);
  ASSERT_NE(m, nullptr);
  WorldState state = planner.initial_state();
  QueryOptions q;
  q.time_budget = 120;
  MotionResult pick;
  std::string grasp;
  for (const Grasp& g : m->grasps) {
    pick = planner.plan_transit(state, object, g.name, q);
    EXPECT_NE(pick.status, PlanStatus::TimedOut) << g.name << ": " << pick.message;
    if (pick.ok()) {
      grasp = g.name;
      break;
    }
  }
  expect_good_trajectory(scene, state.q, pick);
  expect_path_clear_under_fcl(scene, pick);
  state.q = pick.q_final;
  state.held = static_cast<int>(m - scene.movables.data());
  state.held_grasp = grasp;
  const MotionResult put = planner.plan_transfer(state, place, q);
  expect_good_trajectory(scene, state.q, put);
  EXPECT_TRUE(put.X_WO_final.isApprox(scene.find_place(place)->X_WP));
}

TEST(MotionPlanner, PicksAndPlacesInTheTablesScene) {
  MotionPlanner planner(load("tables"), make_proximity_clearance_world(load("tables")),
                        test_options());
  pick_and_place(planner, "red_box", "table2_p1");
  // The roadmap is kept: the second query starts from what the first built.
  EXPECT_GE(planner.roadmap().num_nodes(), kTestNodes);
}

TEST(MotionPlanner, PicksAndPlacesInTheDexterityBoardScene) {
  const auto scene = load("dexterity_board");
  MotionPlanner planner(scene, make_proximity_clearance_world(scene), test_options());
  pick_and_place(planner, "cube_front", "front_top2");
}

/// The tables scene with the red box enclosed in a closed crate (a static).
std::shared_ptr<const Scene> crated_red_box() {
  Scene scene = load_scene(std::string(ATTACHE_SOURCE_DIR) + "/scenes/tables.yaml");
  MovableObject& box = *scene.find_movable("red_box");
  // A closed hollow crate around the box: outer shell plus inward-facing inner shell, 2 cm
  // clear of the box on every side.
  const Aabb b = box.mesh_O.aabb();
  constexpr double kGap = 0.02, kWall = 0.01;
  TriangleMesh crate = make_box(b.extent() + Vec3::Constant(2 * (kGap + kWall)));
  TriangleMesh inner = make_box(b.extent() + Vec3::Constant(2 * kGap));
  std::vector<Triangle> flipped;
  for (Triangle t : inner.triangles()) flipped.push_back({t[0], t[2], t[1]});
  crate.append(TriangleMesh(inner.vertices(), flipped));
  EXPECT_TRUE(crate.is_closed());  // (ASSERT_* cannot return a value)
  SceneObject cage;
  cage.name = "crate";
  cage.mesh_O = crate;
  cage.X_WO = box.X_WO * Eigen::Translation3d(b.center());
  scene.statics.push_back(cage);
  return std::make_shared<const Scene>(std::move(scene));
}

TEST(MotionPlanner, EnclosedObjectFailsQuicklyWithoutTimeOut) {
  const auto shared = crated_red_box();
  MotionPlanner planner(shared, make_proximity_clearance_world(shared), test_options());
  ASSERT_TRUE(planner.prepare());
  QueryOptions q;
  q.time_budget = 300;  // far above kQuickFailure: a failure must come from the planner itself
  for (const Grasp& g : shared->find_movable("red_box")->grasps) {
    const MotionResult r = planner.plan_transit(planner.initial_state(), "red_box", g.name, q);
    EXPECT_TRUE(r.status == PlanStatus::NoPath || r.status == PlanStatus::NoIkSolution ||
                r.status == PlanStatus::GoalInCollision)
        << g.name << ": " << to_string(r.status) << " " << r.message;
    EXPECT_LT(r.stats.seconds, kQuickFailure) << g.name;
  }
}

/// Goal candidates (IK solution, clear, with a certified straight approach): at most
/// max_goal_candidates of them are kept, and when none is usable the message accounts for every
/// IK solution.
TEST(MotionPlanner, GoalCandidatesAreCappedAndUnusableSolutionsAccountedFor) {
  const auto scene = load("tables");
  MotionPlanner planner(scene, make_proximity_clearance_world(scene), test_options());
  QueryOptions q;
  q.time_budget = 120;
  for (const int cap : {1, 3}) {
    q.max_goal_candidates = cap;
    MotionResult r;
    for (const Grasp& g : scene->find_movable("red_box")->grasps) {
      r = planner.plan_transit(planner.initial_state(), "red_box", g.name, q);
      if (r.ok()) break;
    }
    ASSERT_TRUE(r.ok()) << cap << ": " << r.message;
    EXPECT_GE(r.stats.goal_candidates, 1);
    EXPECT_LE(r.stats.goal_candidates, cap);
    if (cap == 1) EXPECT_EQ(r.stats.goal_candidates, 1);
  }

  const auto crated = crated_red_box();
  MotionPlanner enclosed(crated, make_proximity_clearance_world(crated), test_options());
  int checked = 0;
  for (const Grasp& g : crated->find_movable("red_box")->grasps) {
    const MotionResult r = enclosed.plan_transit(enclosed.initial_state(), "red_box", g.name, q);
    if (r.status != PlanStatus::GoalInCollision) continue;
    EXPECT_EQ(r.stats.goal_candidates, 0);
    int solutions = -1, not_clear = -1, no_straight = -1, blocked = -1;
    const std::size_t at = r.message.find("usable: ");
    ASSERT_NE(at, std::string::npos) << r.message;
    ASSERT_EQ(std::sscanf(r.message.c_str(), "none of %d", &solutions), 1) << r.message;
    ASSERT_EQ(std::sscanf(r.message.c_str() + at,
                          "usable: %d not clear, %d without a straight "
                          "approach, %d with a blocked approach",
                          &not_clear, &no_straight, &blocked),
              3)
        << r.message;
    EXPECT_EQ(solutions, r.stats.ik_solutions);
    EXPECT_EQ(not_clear + no_straight + blocked, solutions) << r.message;
    ++checked;
  }
  EXPECT_GT(checked, 0) << "no grasp of the crated box ended with GoalInCollision";
}

TEST(MotionPlanner, SameSeedSamePath) {
  const auto scene = load("tables");
  std::vector<MotionResult> results;
  for (int run = 0; run < 2; ++run) {
    MotionPlanner planner(scene, make_proximity_clearance_world(scene), test_options());
    QueryOptions q;
    q.seed = 42;
    for (const Grasp& g : scene->find_movable("red_box")->grasps) {
      results.push_back(planner.plan_transit(planner.initial_state(), "red_box", g.name, q));
      if (results.back().ok()) break;
    }
  }
  ASSERT_TRUE(results.back().ok()) << results.back().message;
  ASSERT_EQ(results.size() % 2, 0u);
  const std::size_t half = results.size() / 2;
  for (std::size_t i = 0; i < half; ++i) {
    EXPECT_EQ(results[i].status, results[half + i].status);
    ASSERT_EQ(results[i].path.size(), results[half + i].path.size());
    for (std::size_t k = 0; k < results[i].path.size(); ++k) {
      EXPECT_EQ(results[i].path[k], results[half + i].path[k]);
    }
  }
}

/// Runs a pick and a place in a fresh planner with a work budget; with `busy`, a thread spins
/// on another core meanwhile, so wall-clock-dependent code would see a different machine.
std::vector<MotionResult> budgeted_pick_and_place(const std::shared_ptr<const Scene>& scene,
                                                  std::uint64_t work, bool busy) {
  std::atomic<bool> stop{false};
  std::thread spinner;
  if (busy) {
    spinner = std::thread([&stop] {
      volatile double x = 0;
      while (!stop.load(std::memory_order_relaxed)) x = x + 1.0;
    });
  }
  MotionPlanner planner(scene, make_proximity_clearance_world(scene), test_options());
  QueryOptions q;
  q.seed = 7;
  q.work_budget = work;
  q.time_budget = 600;  // outer safety limit only: never what ends these queries
  std::vector<MotionResult> out;
  WorldState state = planner.initial_state();
  // Grasps in scene order until one picks (a budget too small for any gives one failure each).
  for (const Grasp& g : scene->find_movable("red_box")->grasps) {
    out.push_back(planner.plan_transit(state, "red_box", g.name, q));
    if (!out.back().ok()) continue;
    state.q = out.back().q_final;
    state.held = static_cast<int>(scene->find_movable("red_box") - scene->movables.data());
    state.held_grasp = g.name;
    out.push_back(planner.plan_transfer(state, "table2_p1", q));
    break;
  }
  stop = true;
  if (spinner.joinable()) spinner.join();
  return out;
}

void expect_identical(const std::vector<MotionResult>& a, const std::vector<MotionResult>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].status, b[i].status) << a[i].message << " / " << b[i].message;
    EXPECT_EQ(a[i].message, b[i].message);
    EXPECT_EQ(a[i].stats.work, b[i].stats.work);
    EXPECT_EQ(a[i].stats.pair_queries, b[i].stats.pair_queries);
    ASSERT_EQ(a[i].trajectory.waypoints().size(), b[i].trajectory.waypoints().size());
    for (std::size_t k = 0; k < a[i].trajectory.waypoints().size(); ++k) {
      // Bit-for-bit: the same seed must give the same doubles, not merely close ones.
      EXPECT_EQ(a[i].trajectory.waypoints()[k].t, b[i].trajectory.waypoints()[k].t);
      EXPECT_EQ(a[i].trajectory.waypoints()[k].q, b[i].trajectory.waypoints()[k].q);
    }
  }
}

TEST(MotionPlanner, WorkBudgetMakesResultsIdenticalUnderLoad) {
  const auto scene = load("tables");
  constexpr std::uint64_t kBudget = 20000;
  const auto quiet = budgeted_pick_and_place(scene, kBudget, false);
  const auto loaded = budgeted_pick_and_place(scene, kBudget, true);
  ASSERT_GE(quiet.size(), 2u);
  EXPECT_TRUE(quiet[quiet.size() - 2].ok()) << "no grasp of red_box picks within the budget";
  for (const MotionResult& r : quiet) EXPECT_NE(r.status, PlanStatus::TimedOut) << r.message;
  expect_identical(quiet, loaded);
}

TEST(MotionPlanner, ExhaustedWorkBudgetIsADeterministicNoPath) {
  const auto scene = load("tables");
  // Far below what the pick needs (IK candidates and approach checks alone use more).
  constexpr std::uint64_t kTiny = 30;
  const auto a = budgeted_pick_and_place(scene, kTiny, false);
  const auto b = budgeted_pick_and_place(scene, kTiny, true);
  ASSERT_FALSE(a.empty());
  int cut = 0;
  for (const MotionResult& r : a) {
    EXPECT_NE(r.status, PlanStatus::TimedOut) << r.message;
    if (r.message.find("work budget") == std::string::npos) continue;
    ++cut;
    EXPECT_EQ(r.status, PlanStatus::NoPath);
    EXPECT_GE(r.stats.work, kTiny);
  }
  EXPECT_GT(cut, 0) << "no query was cut by the work budget";
  expect_identical(a, b);
}

TEST(MotionPlanner, ReportsProgressAndHonoursCancellation) {
  const auto scene = load("tables");
  {
    MotionPlanner planner(scene, make_proximity_clearance_world(scene), test_options());
    PlanControl control;
    int reports = 0;
    control.progress = [&](std::string_view, double) { ++reports; };
    EXPECT_TRUE(planner.prepare(control));
    EXPECT_GT(reports, 0);
  }
  MotionPlanner planner(scene, make_proximity_clearance_world(scene), test_options());
  std::atomic<bool> cancel{false};
  std::atomic<bool> reported{false};
  PlanControl control;
  control.cancel = &cancel;
  // The build waits at its first progress report until the other thread's cancel has landed: a
  // fixed delay raced the build, which lazy node bounds made fast enough to finish first.
  control.progress = [&](std::string_view, double) {
    reported = true;
    while (!cancel) std::this_thread::yield();
  };
  // As a GUI's cancel button would, from another thread while the roadmap is being built.
  std::thread canceller([&] {
    while (!reported) std::this_thread::yield();
    cancel = true;
  });
  const bool prepared = planner.prepare(control);
  canceller.join();
  EXPECT_TRUE(reported);
  EXPECT_FALSE(prepared);
  QueryOptions q;
  q.control = control;
  const MotionResult r = planner.plan_transit(planner.initial_state(), "red_box",
                                              scene->movables.front().grasps.front().name, q);
  EXPECT_EQ(r.status, PlanStatus::Cancelled);
}

/// Our world, counting ClearanceWorld::precompute calls.
class CountingWorld : public ClearanceWorld {
 public:
  explicit CountingWorld(std::shared_ptr<const Scene> scene)
      : world_(make_proximity_clearance_world(std::move(scene))) {}
  std::unique_ptr<ClearanceModel> make_model(std::vector<BodyPair> pairs,
                                             const GeometryState& state) const override {
    return world_->make_model(std::move(pairs), state);
  }
  void precompute(const std::function<bool()>& should_stop) const override {
    ++calls;
    world_->precompute(should_stop);
  }
  mutable std::atomic<int> calls{0};

 private:
  std::shared_ptr<const ClearanceWorld> world_;
};

TEST(MotionPlanner, PrecomputesTheGeometryOnceWithTheInitialRoadmapIfAsked) {
  const auto scene = load("tables");
  const std::string grasp = scene->movables.front().grasps.front().name;
  for (bool precompute : {true, false}) {
    PlannerOptions o = test_options();
    o.precompute_geometry = precompute;
    const auto world = std::make_shared<CountingWorld>(scene);
    MotionPlanner planner(scene, world, o);
    EXPECT_EQ(world->calls, 0);  // not at construction: prepare() or the first query does it
    planner.plan_transit(planner.initial_state(), "red_box", grasp, {});
    planner.plan_transit(planner.initial_state(), "red_box", grasp, {});
    EXPECT_EQ(world->calls, precompute ? 1 : 0) << precompute;
  }
}

TEST(MotionPlanner, BadNamesAreUserErrors) {
  const auto scene = load("tables");
  MotionPlanner planner(scene, make_proximity_clearance_world(scene), test_options());
  EXPECT_THROW(planner.plan_transit(planner.initial_state(), "no_such", "top_0", {}), Error);
  EXPECT_THROW(planner.plan_transfer(planner.initial_state(), "table2_p1", {}), Error);
  EXPECT_THROW(planner.plan_to(planner.initial_state(), Eigen::VectorXd::Zero(3), {}), Error);
}

}  // namespace
}  // namespace attache::motion
