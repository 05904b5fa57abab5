// The manipulation module library driven directly through its TFD/M entry points, as the planner
// would: init from module options, checkers and applicators on a hand-made state, cache hand-over
// from checker to applicator, and the exit replay report.

#include <dlfcn.h>
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <regex>
#include <stdexcept>
#include <vector>

#include "core/kinematics.h"
#include "core/scene_loader.h"
#include "planner/modules/domain_encoding.h"
#include "planner/modules/manipulation_report.h"
#include "planner/modules/manipulation_session.h"
#include "planner/modules/module_options.h"
#include "tests/planner/integrated/fake_state.h"

namespace attache {
namespace {

using testing::current_state;
using testing::fake_fluents;
using testing::fake_predicates;
using testing::FakeState;

struct Library {
  void* handle = nullptr;
  modules::moduleInitType init = nullptr;
  modules::moduleExitType exit = nullptr;
  modules::conditionCheckerType check_transit = nullptr, check_transfer = nullptr;
  modules::applyEffectType apply_transit = nullptr, apply_transfer = nullptr;
  attacheManipulationReportType report = nullptr;

  Library() {
    const std::string path =
        std::string(ATTACHE_MANIPULATION_MODULE_DIR) + "/libattache_manipulation.so";
    handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) return;
    init = reinterpret_cast<modules::moduleInitType>(dlsym(handle, "initManipulation"));
    exit = reinterpret_cast<modules::moduleExitType>(dlsym(handle, "exitManipulation"));
    check_transit = reinterpret_cast<modules::conditionCheckerType>(dlsym(handle, "checkTransit"));
    check_transfer =
        reinterpret_cast<modules::conditionCheckerType>(dlsym(handle, "checkTransfer"));
    apply_transit = reinterpret_cast<modules::applyEffectType>(dlsym(handle, "applyTransit"));
    apply_transfer = reinterpret_cast<modules::applyEffectType>(dlsym(handle, "applyTransfer"));
    report =
        reinterpret_cast<attacheManipulationReportType>(dlsym(handle, manipulation::kReportSymbol));
  }
  ~Library() {
    if (handle) dlclose(handle);
  }
};

/// The tables scene's initial state, as the problem generator encodes it.
FakeState initial_state(const Scene& scene, const manipulation::DomainEncoding& enc) {
  FakeState s;
  s.atoms["(handempty)"] = true;
  for (std::size_t m = 0; m < enc.movables().size(); ++m) {
    s.atoms["(on " + enc.movables()[m] + " " +
            enc.places()[enc.initial_place(static_cast<int>(m))].name + ")"] = true;
    const auto pose = manipulation::encode_pose(scene.movables[m].X_WO);
    for (int k = 0; k < manipulation::kPoseFluents; ++k)
      s.fluents["(p" + std::to_string(k) + " " + enc.movables()[m] + ")"] = pose[k];
  }
  for (int j = 0; j < enc.dof(); ++j)
    s.fluents["(q" + std::to_string(j) + ")"] = scene.q_initial[j];
  return s;
}

modules::ParameterList call(const std::string& o, const std::string& p, const std::string& g) {
  return {modules::Parameter("?target", "movable", o), modules::Parameter("?place", "place", p),
          modules::Parameter("?grasp", "grasp", g)};
}

void write_back(FakeState& s, const std::string& object, const std::vector<double>& w) {
  for (int j = 0; j < 7; ++j) s.fluents["(q" + std::to_string(j) + ")"] = w[j];
  for (int k = 0; k < 12; ++k) s.fluents["(p" + std::to_string(k) + " " + object + ")"] = w[7 + k];
}

class ManipulationModule : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_NE(lib.handle, nullptr) << dlerror();
    ASSERT_TRUE(lib.init && lib.exit && lib.check_transit && lib.check_transfer &&
                lib.apply_transit && lib.apply_transfer && lib.report);
  }
  void init(const std::vector<std::string>& args) {
    std::vector<std::string> a = {"initManipulation@libattache_manipulation.so"};
    a.insert(a.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& s : a) argv.push_back(s.data());
    lib.init(static_cast<int>(argv.size()), argv.data());
  }
  /// The first grasp of `object` at `place` whose pick-up check passes in the current fake
  /// state ("" when none does).
  std::string first_reachable_grasp(const manipulation::DomainEncoding& enc,
                                    const std::string& object, const std::string& place) {
    for (int g : enc.grasp_ids(enc.find_movable(object))) {
      if (lib.check_transit(call(object, place, enc.grasps()[g]), testing::fake_predicates,
                            testing::fake_fluents, 0) == 0.0)
        return enc.grasps()[g];
    }
    return "";
  }
  /// A pick-up of an object from its initial place with the first grasp whose check passes in
  /// the current fake state (first_reachable_grasp; its failed tries are learnt as usual).
  struct StartPick {
    int object = -1;
    std::string place, grasp;
    modules::ParameterList call;
  };
  /// Fills `out` for `object`; fails the test (fatally, for ASSERT_NO_FATAL_FAILURE) if the
  /// object is unknown or no grasp is reachable.
  void pick_from_start(const std::string& object, StartPick& out) {
    out.object = enc().find_movable(object);
    ASSERT_GE(out.object, 0) << object;
    out.place = start_place(out.object);
    out.grasp = first_reachable_grasp(enc(), object, out.place);
    ASSERT_FALSE(out.grasp.empty()) << "no grasp of " << object << " reachable";
    out.call = call(object, out.place, out.grasp);
  }
  /// Index of movable `object`; throws std::invalid_argument when the scene has none (the test
  /// then fails with that message).
  int movable(const std::string& object) const {
    const int index = enc().find_movable(object);
    if (index < 0) throw std::invalid_argument("no movable '" + object + "' in the scene");
    return index;
  }
  /// The name of movable `object`'s initial place.
  std::string start_place(int object) const {
    return enc().places()[enc().initial_place(object)].name;
  }
  /// Ends the session (the exit replay of an empty plan) and returns its report's statistics.
  nlohmann::json exit_stats() {
    lib.exit({}, 1, nullptr, testing::fake_predicates, testing::fake_fluents);
    const auto report = nlohmann::json::parse(lib.report());
    EXPECT_FALSE(report.contains("error")) << report.dump(2);
    return report["stats"];
  }
  /// Writes X_WO as `object`'s pose fluents into the current fake state.
  void set_pose(const std::string& object, const Isometry3& X_WO) {
    const auto pose = manipulation::encode_pose(X_WO);
    for (int k = 0; k < manipulation::kPoseFluents; ++k)
      state().fluents["(p" + std::to_string(k) + " " + object + ")"] = pose[k];
  }
  /// A scene, its encoding and its initial state, made the current fake state.
  struct World {
    explicit World(const std::string& scene_name)
        : scene(load_scene(std::string(ATTACHE_SOURCE_DIR) + "/scenes/" + scene_name + ".yaml")),
          enc(scene),
          state(initial_state(scene, enc)) {}
    const Scene scene;
    const manipulation::DomainEncoding enc;
    FakeState state;
  };
  /// Loads scenes/<scene_name>.yaml as the test's world and makes its initial state the current
  /// fake state; TearDown clears the current state.
  void load(const std::string& scene_name) {
    world_ = std::make_unique<World>(scene_name);
    current_state() = &world_->state;
  }
  const Scene& scene() const { return world_->scene; }
  const manipulation::DomainEncoding& enc() const { return world_->enc; }
  FakeState& state() { return world_->state; }
  void TearDown() override { current_state() = nullptr; }
  Library lib;

 private:
  std::unique_ptr<World> world_;
};

TEST_F(ManipulationModule, RejectsBadOptions) {
  EXPECT_THROW(init({"seed=1"}), std::invalid_argument);  // no scene
  EXPECT_THROW(init({"scene=scenes/tables.yaml", "speed=3"}), std::invalid_argument);
  EXPECT_THROW(init({"scene=scenes/tables.yaml", "seed=x"}), std::invalid_argument);
  // Counts that would wrap when stored as int (4294967296 -> 0 nodes, 3000000000 -> negative)
  // or overflow strtoull are refused, not silently replaced by a default.
  for (const char* bad : {"nodes=4294967296", "nodes=2147483648", "grow=3000000000", "grow=0",
                          "threads=99999999999", "seed=99999999999999999999999", "attempts=0",
                          "attempts=9", "goals=0", "trees=0", "trees=1.5", "reuse=2"})
    EXPECT_THROW(init({"scene=scenes/tables.yaml", bad}), std::invalid_argument) << bad;
  EXPECT_THROW(init({"scene=scenes/no_such_scene.yaml"}), std::exception);
}

TEST_F(ManipulationModule, ReportsTheMotionOptionsInEffect) {
  load("tables");
  const auto options = [&](const std::vector<std::string>& args) {
    init(args);
    lib.exit({}, 1, nullptr, testing::fake_predicates, testing::fake_fluents);
    const auto report = nlohmann::json::parse(lib.report());
    EXPECT_FALSE(report.contains("error")) << report.dump(2);
    return report["motion_options"];
  };
  // trees= and goals= reach the motion planner (trees= was once set after it was built).
  const auto given = options({"scene=scenes/tables.yaml", "nodes=0", "trees=0.25", "goals=5"});
  EXPECT_DOUBLE_EQ(given["tree_work_fraction"].get<double>(), 0.25);
  EXPECT_EQ(given["max_goal_candidates"].get<int>(), 5);
  const auto defaults = options({"scene=scenes/tables.yaml", "nodes=0"});
  EXPECT_GT(defaults["tree_work_fraction"].get<double>(), 0.25);
  EXPECT_GE(defaults["max_goal_candidates"].get<int>(), 1);
}

TEST_F(ManipulationModule, PickAndPlaceThroughCallbacks) {
  init({"scene=scenes/tables.yaml", "seed=3", "budget=20", "nodes=200"});
  load("tables");
  using testing::fake_fluents;
  using testing::fake_predicates;

  // Wrong place: the predicate (on red_box table2_p1) is false, so the checker refuses at once.
  const int red = enc().find_movable("red_box");
  ASSERT_GE(red, 0);
  const std::string first_grasp = enc().grasps()[enc().grasp_ids(red).front()];
  EXPECT_EQ(lib.check_transit(call("red_box", "table2_p1", first_grasp), fake_predicates,
                              fake_fluents, 0),
            modules::INFINITE_COST);

  // Some grasp of red_box must be reachable from the start.
  const std::string grasp = first_reachable_grasp(enc(), "red_box", "table1_p1");
  ASSERT_FALSE(grasp.empty()) << "no grasp of red_box reachable";
  const auto pick = call("red_box", "table1_p1", grasp);
  std::vector<double> written(19, 0.0);
  ASSERT_EQ(lib.apply_transit(pick, fake_predicates, fake_fluents, 0, written), 1);
  // The object does not move when grasped; the arm ends at a new configuration.
  for (int k = 0; k < 12; ++k)
    EXPECT_DOUBLE_EQ(written[7 + k], state().fluents["(p" + std::to_string(k) + " red_box)"]);
  double moved = 0;
  for (int j = 0; j < 7; ++j) moved += std::abs(written[j] - scene().q_initial[j]);
  EXPECT_GT(moved, 1e-3);
  write_back(state(), "red_box", written);
  state().atoms["(on red_box table1_p1)"] = false;
  state().atoms["(handempty)"] = false;
  state().atoms["(holding red_box " + grasp + ")"] = true;

  // Occupied by blue_box: the geometric check must fail (class II is discovered this way).
  EXPECT_EQ(
      lib.check_transfer(call("red_box", "table2_p2", grasp), fake_predicates, fake_fluents, 0),
      modules::INFINITE_COST);
  const auto put = call("red_box", "table2_p1", grasp);
  ASSERT_EQ(lib.check_transfer(put, fake_predicates, fake_fluents, 0), 0.0);
  ASSERT_EQ(lib.apply_transfer(put, fake_predicates, fake_fluents, 0, written), 1);
  const Place& p = *scene().find_place("table2_p1");
  // The put-down ends back home (home=1 is the default), so hand-empty states repeat.
  for (int j = 0; j < 7; ++j) EXPECT_EQ(written[j], scene().q_initial[j]) << "joint " << j;
  EXPECT_NEAR(written[7 + 3], p.X_WP.translation().x(), 1e-9);
  EXPECT_NEAR(written[7 + 7], p.X_WP.translation().y(), 1e-9);
  EXPECT_NEAR(written[7 + 11], p.X_WP.translation().z(), 1e-9);

  // Exit replay from the initial state: both steps come from the cache.
  FakeState initial = initial_state(scene(), enc());
  current_state() = &initial;
  modules::RawPlan plan = {modules::RawAction("pick-up", pick, 0, 1),
                           modules::RawAction("put-down", put, 1, 1)};
  lib.exit(plan, 1, nullptr, fake_predicates, fake_fluents);
  const auto report = nlohmann::json::parse(lib.report());
  ASSERT_FALSE(report.contains("error")) << report.dump(2);
  ASSERT_EQ(report["steps"].size(), 2u);
  for (const auto& step : report["steps"]) {
    EXPECT_TRUE(step["cached"].get<bool>());
    EXPECT_EQ(step["status"], "success");
    EXPECT_GE(step["trajectory"]["q"].size(), 2u);
  }
  EXPECT_EQ(report["steps"][0]["held_after"], "red_box");
  EXPECT_TRUE(report["steps"][1]["held_after"].is_null());
  EXPECT_NEAR(report["steps"][1]["poses_after"]["red_box"][3].get<double>(),
              p.X_WP.translation().x(), 1e-9);
  EXPECT_GE(report["stats"]["cache_hits"].get<long>(), 4);  // two applies + two replayed steps
  // The occupied place was refused by the occupancy check, without a motion query.
  EXPECT_EQ(report["stats"]["occupancy_rejects"].get<long>(), 1);
  EXPECT_EQ(report["stats"]["home_returns"].get<long>(), 1);
  EXPECT_GT(report["stats"]["roadmap_nodes"].get<int>(), 0);
}

/// Centre distance that leaves 1.5 cm between two 6 cm boxes [m].
constexpr double kBesideOffset = 0.075;

TEST_F(ManipulationModule, RelaxedChecksAvoidGraspsThatFailedWithKnowledge) {
  init({"scene=scenes/tables.yaml", "seed=3", "nodes=200", "knowledge=1"});
  load("tables");
  using testing::fake_fluents;
  using testing::fake_predicates;
  // Before any exact call every grasp is possible to the heuristic.
  for (std::size_t m = 0; m < enc().movables().size(); ++m) {
    const int mi = static_cast<int>(m);
    for (int g : enc().grasp_ids(mi))
      EXPECT_EQ(lib.check_transit(call(enc().movables()[m], start_place(mi), enc().grasps()[g]),
                                  fake_predicates, fake_fluents, 1),
                0.0);
  }
  // blue_box moved right beside red_box (1.5 cm gap): grasps whose fingers come down on that
  // side fail, the others still work. Which grasps fail depends on the IK samples the motion
  // planner draws, so the four sides are tried until one gives both kinds (one fixed side skipped
  // the test in some builds: every grasp worked there).
  const std::string object = "red_box";
  const int red = enc().find_movable(object);
  const int blue = enc().find_movable("blue_box");
  ASSERT_GE(red, 0);
  ASSERT_GE(blue, 0);
  const std::string place = start_place(red);
  std::vector<std::string> failed, worked;
  const double sides[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  for (const auto& side : sides) {
    Isometry3 X_WB = scene().movables[red].X_WO;
    X_WB.translation().x() += side[0] * kBesideOffset;
    X_WB.translation().y() += side[1] * kBesideOffset;
    set_pose("blue_box", X_WB);
    failed.clear();
    worked.clear();
    for (int g : enc().grasp_ids(red)) {
      const auto c = call(object, place, enc().grasps()[g]);
      (lib.check_transit(c, fake_predicates, fake_fluents, 0) == 0.0 ? worked : failed)
          .push_back(enc().grasps()[g]);
    }
    // A side where every grasp failed has marked them all as failed here: stop there.
    if (!failed.empty()) break;
  }
  if (failed.empty() || worked.empty())
    GTEST_SKIP() << "red_box beside blue_box on any side has " << failed.size() << " failing and "
                 << worked.size() << " working grasps";
  // Failed grasps are refused by the relaxed check while others remain; those still answer yes.
  for (const std::string& g : failed)
    EXPECT_EQ(lib.check_transit(call(object, place, g), fake_predicates, fake_fluents, 1),
              modules::INFINITE_COST)
        << object << " " << g;
  for (const std::string& g : worked)
    EXPECT_EQ(lib.check_transit(call(object, place, g), fake_predicates, fake_fluents, 1), 0.0)
        << object << " " << g;
  // The same call from another arm configuration (same object poses) is refused from what was
  // learnt, without motion planning.
  state().fluents["(q0)"] += 1e-3;
  EXPECT_EQ(
      lib.check_transit(call(object, place, failed.front()), fake_predicates, fake_fluents, 0),
      modules::INFINITE_COST);
  const auto st = exit_stats();
  EXPECT_GE(st["learned_rejects"].get<long>(), 1);
  EXPECT_GE(st["relaxed_rejects"].get<long>(), static_cast<long>(failed.size()));
}

TEST_F(ManipulationModule, RelaxedChecksPreferAGraspThatWorkedAtThePlace) {
  for (const bool prefer : {true, false}) {
    init({"scene=scenes/tables.yaml", "seed=3", "nodes=20", "knowledge=1",
          prefer ? "prefer=1" : "prefer=0"});
    load("tables");
    using testing::fake_fluents;
    using testing::fake_predicates;
    StartPick start;
    ASSERT_NO_FATAL_FAILURE(pick_from_start("red_box", start));
    const int red = start.object;
    const std::string& place = start.place;
    const std::string& grasp = start.grasp;
    // The grasps the helper tried before `grasp` failed (the relaxed check avoids them either
    // way); those after it were never tried: with prefer=1 they rank behind `grasp`.
    long untried = 0;
    bool after = false;
    for (int g : enc().grasp_ids(red)) {
      const std::string name = enc().grasps()[g];
      const double relaxed =
          lib.check_transit(call("red_box", place, name), fake_predicates, fake_fluents, 1);
      if (name == grasp) {
        EXPECT_EQ(relaxed, 0.0);
        after = true;
      } else if (after) {
        ++untried;
        EXPECT_EQ(relaxed, prefer ? modules::INFINITE_COST : 0.0) << name;
      } else {
        EXPECT_EQ(relaxed, modules::INFINITE_COST) << name << " failed here";
      }
    }
    ASSERT_GT(untried, 0) << "the last grasp of red_box was the first reachable one";
    // Elsewhere nothing is known: every grasp is possible to the heuristic (the target is not
    // there, but the relaxed plan may put it there).
    for (int g : enc().grasp_ids(red))
      EXPECT_EQ(lib.check_transit(call("red_box", "table2_p1", enc().grasps()[g]), fake_predicates,
                                  fake_fluents, 1),
                0.0);
    const auto st = exit_stats();
    EXPECT_EQ(st["preference_rejects"].get<long>(), prefer ? untried : 0);
  }
}

TEST_F(ManipulationModule, IkFailuresAreLearntWhateverTheOtherObjectsPoses) {
  init({"scene=scenes/tables.yaml", "seed=3", "nodes=20", "knowledge=1"});
  load("tables");
  const int red = movable("red_box");
  const std::string place = start_place(red);
  const auto move = [&](const std::string& object, double dx, double dy) {
    Isometry3 X = scene().movables[enc().find_movable(object)].X_WO;
    X.translation().x() += dx;
    X.translation().y() += dy;
    set_pose(object, X);
  };
  // red_box far out of the arm's reach: no grasp has an IK solution.
  constexpr double kOutOfReach = 4.0;  // [m] beyond the arm's ~1 m reach
  move("red_box", kOutOfReach, 0);
  const std::vector<int> grasps = enc().grasp_ids(red);
  for (int g : grasps)
    EXPECT_EQ(lib.check_transit(call("red_box", place, enc().grasps()[g]), fake_predicates,
                                fake_fluents, 0),
              modules::INFINITE_COST);
  // Another object moved and the arm elsewhere: IK never looked at either, so every grasp is
  // refused from what was learnt, without a motion query.
  move("blue_box", 0, 0.2);
  state().fluents["(q0)"] += 1e-3;
  for (int g : grasps)
    EXPECT_EQ(lib.check_transit(call("red_box", place, enc().grasps()[g]), fake_predicates,
                                fake_fluents, 0),
              modules::INFINITE_COST);
  // red_box itself moved (back into reach): the tool pose is new, nothing is refused.
  move("red_box", 0, 0);
  bool reachable = false;
  for (int g : grasps)
    reachable |= lib.check_transit(call("red_box", place, enc().grasps()[g]), fake_predicates,
                                   fake_fluents, 0) == 0.0;
  EXPECT_TRUE(reachable);
  const auto st = exit_stats();
  EXPECT_EQ(st["learned_rejects"].get<long>(), static_cast<long>(grasps.size()));
}

/// Distance a mid-path obstacle's origin keeps from the robot's mesh vertices at the path's ends
/// [m]: a 6 cm box centred there stays clear of the robot and of the safety distance.
constexpr double kClearOfTheEnds = 0.2;
/// Points of the robot at q: every vertex of its links' collision meshes and the link origins.
std::vector<Vec3> robot_points(const Scene& scene, const Eigen::VectorXd& q) {
  KinematicsData kin(*scene.robot);
  forward_kinematics(*scene.robot, scene.X_WR, q, kin);
  std::vector<Vec3> points;
  const auto& links = scene.robot->links();
  for (std::size_t i = 0; i < links.size(); ++i) {
    points.push_back(kin.X_WL[i].translation());
    for (const Vec3& v : links[i].collision_L.vertices()) points.push_back(kin.X_WL[i] * v);
  }
  return points;
}

struct MidPathPose {
  Isometry3 X_WB = Isometry3::Identity();
  double clearance = 0;  ///< distance from the robot's points at path.front() and path.back() [m]
};

/// The pose of a robot link at an interior point of `path` (a quarter, half or three quarters
/// along one of its segments) farthest from the robot's chain at both ends of the path.
MidPathPose pose_clear_of_the_ends(const Scene& scene, const std::vector<Eigen::VectorXd>& path) {
  std::vector<Vec3> ends = robot_points(scene, path.front());
  const std::vector<Vec3> last = robot_points(scene, path.back());
  ends.insert(ends.end(), last.begin(), last.end());
  KinematicsData kin(*scene.robot);
  MidPathPose best;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    for (const double t : {0.25, 0.5, 0.75}) {
      const Eigen::VectorXd q = path[i] + t * (path[i + 1] - path[i]);
      forward_kinematics(*scene.robot, scene.X_WR, q, kin);
      for (std::size_t l = 1; l < kin.X_WL.size(); ++l) {
        double d = std::numeric_limits<double>::infinity();
        for (const Vec3& p : ends) d = std::min(d, (p - kin.X_WL[l].translation()).norm());
        if (d > best.clearance) best = {kin.X_WL[l], d};
      }
    }
  }
  return best;
}

TEST_F(ManipulationModule, TrajectoriesAreReusedWhenOnlyOtherObjectsMovedAndRecertified) {
  init({"scene=scenes/tables.yaml", "seed=3", "nodes=20", "knowledge=1"});
  load("tables");
  using testing::fake_fluents;
  using testing::fake_predicates;
  StartPick red;
  ASSERT_NO_FATAL_FAILURE(pick_from_start("red_box", red));
  const std::string& grasp = red.grasp;
  const auto& pick = red.call;
  std::vector<double> first(19, 0.0);
  ASSERT_EQ(lib.apply_transit(pick, fake_predicates, fake_fluents, 0, first), 1);
  // green_box (on table3, across the robot) nudged along its table: a new state() for the
  // search, the same pick — its trajectory is re-certified against green_box, not planned again.
  constexpr double kNudge = 0.05;  // [m]
  Isometry3 X_green = scene().movables[enc().find_movable("green_box")].X_WO;
  X_green.translation().x() += kNudge;
  set_pose("green_box", X_green);
  EXPECT_EQ(lib.check_transit(pick, fake_predicates, fake_fluents, 0), 0.0);
  std::vector<double> again(19, 0.0);
  ASSERT_EQ(lib.apply_transit(pick, fake_predicates, fake_fluents, 0, again), 1);
  EXPECT_EQ(again, first);  // the same grasp configuration: the same trajectory
  // green_box where the arm's elbow is at the start: the earlier trajectory starts in
  // collision with it, so it is refused (and the call fails: the start is not clear).
  KinematicsData kin(*scene().robot);
  forward_kinematics(*scene().robot, scene().X_WR, scene().q_initial, kin);
  const int elbow = scene().robot->link_index("link_4");
  ASSERT_GE(elbow, 0);
  set_pose("green_box", kin.X_WL[elbow]);
  EXPECT_EQ(lib.check_transit(pick, fake_predicates, fake_fluents, 0), modules::INFINITE_COST);

  // green_box where a robot link passes in the middle of the cached path, clear of the robot at
  // both ends: a re-certifier that looked only at the start (or the end) would re-use it. The
  // cached path's waypoints come from the exit report's replay of the pick in the first state().
  FakeState first_state = initial_state(scene(), enc());
  current_state() = &first_state;
  lib.exit({modules::RawAction("pick-up", pick, 0, 1)}, 1, nullptr, fake_predicates, fake_fluents);
  current_state() = &state();
  const auto replayed = nlohmann::json::parse(lib.report());
  ASSERT_EQ(replayed["steps"].size(), 1u) << replayed.dump(2);
  ASSERT_TRUE(replayed["steps"][0]["cached"].get<bool>());
  std::vector<Eigen::VectorXd> path;
  for (const auto& q : replayed["steps"][0]["trajectory"]["q"]) {
    const auto v = q.get<std::vector<double>>();
    path.push_back(Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<long>(v.size())));
  }
  ASSERT_GE(path.size(), 2u);
  const MidPathPose mid = pose_clear_of_the_ends(scene(), path);
  ASSERT_GT(mid.clearance, kClearOfTheEnds)
      << "no link pose in the middle of the path is clear of the robot at both ends";
  set_pose("green_box", mid.X_WB);
  // Not re-used: planned again — a fresh path around green_box, or a failure; either is right.
  const bool fresh = lib.check_transit(pick, fake_predicates, fake_fluents, 0) == 0.0;
  const auto st = exit_stats();
  EXPECT_EQ(st["reused"].get<long>(), 1);
  EXPECT_EQ(st["reuse_rejects"].get<long>(), 2)
      << "a path blocked in its middle was re-used (fresh plan: " << fresh << ")";
}

TEST_F(ManipulationModule, AStoppedRecertificationIsNotARefusal) {
  init({"scene=scenes/tables.yaml", "seed=3", "nodes=20", "knowledge=1"});
  const auto set_cancel = reinterpret_cast<attacheManipulationSetCancelFlagType>(
      dlsym(lib.handle, manipulation::kSetCancelFlagSymbol));
  ASSERT_NE(set_cancel, nullptr);
  load("tables");
  using testing::fake_fluents;
  using testing::fake_predicates;
  StartPick red;
  ASSERT_NO_FATAL_FAILURE(pick_from_start("red_box", red));
  const auto& pick = red.call;
  const auto nudge_green = [&](double dx) {
    Isometry3 X = scene().movables[enc().find_movable("green_box")].X_WO;
    X.translation().x() += dx;
    set_pose("green_box", X);
  };
  // Cancelled: the re-certification stops before its first segment and proves nothing; the
  // call ends cancelled (the motion query sees the flag too).
  std::atomic<bool> cancel{true};
  set_cancel(&cancel);
  nudge_green(0.05);
  EXPECT_EQ(lib.check_transit(pick, fake_predicates, fake_fluents, 0), modules::INFINITE_COST);
  // Not learnt as a refusal: once the flag is clear, the same pick in another such state() is
  // re-used.
  cancel = false;
  nudge_green(0.04);
  EXPECT_EQ(lib.check_transit(pick, fake_predicates, fake_fluents, 0), 0.0);
  set_cancel(nullptr);
  const auto st = exit_stats();
  EXPECT_EQ(st["reuse_stops"].get<long>(), 1);
  EXPECT_EQ(st["reuse_rejects"].get<long>(), 0);
  EXPECT_EQ(st["reused"].get<long>(), 1);
  EXPECT_EQ(st["learned_rejects"].get<long>(), 0);
}

TEST_F(ManipulationModule, CallsCutByTheCpuTimeLimitEndTimedOutAndAreCounted) {
  load("tables");
  const int red = movable("red_box");
  const std::string place = start_place(red);
  // With the default limit some grasp of red_box is reachable and no call is cut.
  init({"scene=scenes/tables.yaml", "seed=3", "nodes=0"});
  const std::string grasp = first_reachable_grasp(enc(), "red_box", place);
  ASSERT_FALSE(grasp.empty()) << "no grasp of red_box reachable";
  EXPECT_EQ(exit_stats()["timed_out_calls"].get<long>(), 0);
  // budget= is CPU seconds of the process: a microsecond is used up before the call's first
  // poll, so the same pick ends timed_out (a failure), and the stats count it.
  init({"scene=scenes/tables.yaml", "seed=3", "nodes=0", "budget=0.000001"});
  EXPECT_EQ(lib.check_transit(call("red_box", place, grasp), fake_predicates, fake_fluents, 0),
            modules::INFINITE_COST);
  const auto st = exit_stats();
  EXPECT_EQ(st["timed_out_calls"].get<long>(), 1);
  EXPECT_EQ(st["transit_calls"].get<long>(), 1);
  EXPECT_EQ(st["transit_failures"].get<long>(), 1);
}

// A cut call proves nothing about the geometry: it is "no" for that call, not the state's cached
// answer. The same call in the same state plans again (and is cut again here) until the limit
// has cut it kMaxTimedOutTries times; then the cut result is kept, so a state's call costs at
// most that many limits. A call the limit does not cut is cached as before.
TEST_F(ManipulationModule, ACallCutByTheCpuTimeLimitIsPlannedAgainInTheSameState) {
  load("tables");
  const int red = movable("red_box");
  const std::string place = start_place(red);
  const auto pick = call("red_box", place, enc().grasps()[enc().grasp_ids(red).front()]);
  init({"scene=scenes/tables.yaml", "seed=3", "nodes=0", "budget=0.000001"});
  for (int i = 0; i < manipulation::kMaxTimedOutTries + 2; ++i)
    EXPECT_EQ(lib.check_transit(pick, fake_predicates, fake_fluents, 0), modules::INFINITE_COST);
  // The applicator of the same call in the same state gets the kept result (no plan again).
  std::vector<double> written(19, 0.0);
  EXPECT_EQ(lib.apply_transit(pick, fake_predicates, fake_fluents, 0, written), 0);
  auto st = exit_stats();
  EXPECT_EQ(st["timed_out_calls"].get<long>(), manipulation::kMaxTimedOutTries);
  EXPECT_EQ(st["transit_calls"].get<long>(), manipulation::kMaxTimedOutTries + 2);
  EXPECT_EQ(st["transit_failures"].get<long>(), manipulation::kMaxTimedOutTries + 2);
  EXPECT_EQ(st["cache_hits"].get<long>(), 1);
  EXPECT_EQ(st["learned_rejects"].get<long>(), 0);
}

/// The seeds the module trace (kTraceVariable) prints for each attempt of the calls `run` makes,
/// in order.
std::vector<std::string> traced_attempt_seeds(const std::function<void()>& run) {
  ::setenv(manipulation::kTraceVariable, "1", 1);
  ::testing::internal::CaptureStderr();
  run();
  const std::string trace = ::testing::internal::GetCapturedStderr();
  ::unsetenv(manipulation::kTraceVariable);
  std::vector<std::string> seeds;
  const std::regex attempt_seed(R"(attempt \d+: .*seed ([0-9a-f]{16})\))");
  for (std::sregex_iterator it(trace.begin(), trace.end(), attempt_seed), end; it != end; ++it)
    seeds.push_back((*it)[1]);
  return seeds;
}

// The retry of a call the CPU-time limit cut plans with seeds none of the cut call's attempts
// would use. The call's attempts advance its seed along one chain (S0, S1, ...); a retry that
// advanced along the same chain would start at S1 and repeat the second attempt of the call
// before it (same seed, same roadmap, same half budget) when that attempt was the one cut.
TEST_F(ManipulationModule, ARetryAfterACpuTimeCutPlansWithSeedsOfItsOwn) {
  load("tables");
  const int red = movable("red_box");
  const std::string place = start_place(red);
  const auto pick = call("red_box", place, enc().grasps()[enc().grasp_ids(red).front()]);
  // One evaluation of work per attempt: both attempts run out of work (the second one runs),
  // so the trace shows the seeds of the call's chain.
  const std::vector<std::string> chain = traced_attempt_seeds([&] {
    init({"scene=scenes/tables.yaml", "seed=3", "nodes=0", "attempts=2", "work=2"});
    EXPECT_EQ(lib.check_transit(pick, fake_predicates, fake_fluents, 0), modules::INFINITE_COST);
  });
  ASSERT_EQ(chain.size(), 2u) << "both attempts of the work-starved call should run";
  ASSERT_NE(chain[0], chain[1]);
  // The same call in the same state, cut at its first attempt, then planned again and cut again.
  const std::vector<std::string> cut = traced_attempt_seeds([&] {
    init({"scene=scenes/tables.yaml", "seed=3", "nodes=0", "attempts=2", "budget=0.000001"});
    for (int i = 0; i < manipulation::kMaxTimedOutTries; ++i)
      EXPECT_EQ(lib.check_transit(pick, fake_predicates, fake_fluents, 0), modules::INFINITE_COST);
  });
  ASSERT_EQ(cut.size(), static_cast<std::size_t>(manipulation::kMaxTimedOutTries))
      << "each cut call should stop at its first attempt";
  EXPECT_EQ(exit_stats()["timed_out_calls"].get<long>(), manipulation::kMaxTimedOutTries);
  // The first call starts the chain (uncut calls keep their seeds); the retry is off it.
  EXPECT_EQ(cut[0], chain[0]);
  EXPECT_NE(cut[1], chain[0]);
  EXPECT_NE(cut[1], chain[1]) << "the retry repeats the cut call's second attempt";
  // Deterministic per seed: the same two cut calls again give the same seeds.
  const std::vector<std::string> again = traced_attempt_seeds([&] {
    init({"scene=scenes/tables.yaml", "seed=3", "nodes=0", "attempts=2", "budget=0.000001"});
    for (int i = 0; i < manipulation::kMaxTimedOutTries; ++i)
      lib.check_transit(pick, fake_predicates, fake_fluents, 0);
  });
  EXPECT_EQ(again, cut);
}

TEST_F(ManipulationModule, GoalFailuresOfTheStaticsAloneAreRefusedInEveryState) {
  init({"scene=scenes/tables.yaml", "seed=3", "nodes=20", "knowledge=1"});
  load("tables");
  const int red = movable("red_box");
  const std::string place = start_place(red);
  const std::string grasp = enc().grasps()[enc().grasp_ids(red).front()];
  const auto pick = call("red_box", place, grasp);
  // green_box hovering just above red_box: every top grasp's gripper is in it — a goal failure
  // caused by a movable, so it is refused only with green_box there.
  constexpr double kAbove = 0.15;  // [m] above red_box's origin: over its top, under the wrist
  Isometry3 X_green = scene().movables[red].X_WO;
  X_green.translation().z() += kAbove;
  set_pose("green_box", X_green);
  EXPECT_EQ(lib.check_transit(pick, fake_predicates, fake_fluents, 0), modules::INFINITE_COST);
  set_pose("green_box", scene().movables[enc().find_movable("green_box")].X_WO);
  EXPECT_EQ(lib.check_transit(pick, fake_predicates, fake_fluents, 0), 0.0)
      << "a goal blocked by another movable must not be refused once it has gone";
  // red_box sunk into its table: no grasp configuration is clear of the table, whatever the
  // other objects — after one goal failure it is refused in every state() without a motion query.
  constexpr double kSunk =
      0.09;  // [m] of its 0.12: the fingertips (5 cm below its top) in the table
  Isometry3 X_red = scene().movables[red].X_WO;
  X_red.translation().z() -= kSunk;
  set_pose("red_box", X_red);
  EXPECT_EQ(lib.check_transit(pick, fake_predicates, fake_fluents, 0), modules::INFINITE_COST);
  Isometry3 X_blue = scene().movables[enc().find_movable("blue_box")].X_WO;
  X_blue.translation().y() += 0.05;
  set_pose("blue_box", X_blue);
  EXPECT_EQ(lib.check_transit(pick, fake_predicates, fake_fluents, 0), modules::INFINITE_COST);
  // From another arm start the goal stage examines other IK solutions (those nearest the start;
  // a put-down starts at the grasp configuration, which varies by state()): not refused from what
  // was learnt, asked again (and the static probe fails again).
  state().fluents["(q0)"] += 1e-3;
  EXPECT_EQ(lib.check_transit(pick, fake_predicates, fake_fluents, 0), modules::INFINITE_COST);
  const auto st = exit_stats();
  EXPECT_EQ(st["static_probes"].get<long>(), 3);
  EXPECT_EQ(st["static_proofs"].get<long>(), 2);
  EXPECT_EQ(st["learned_rejects"].get<long>(), 1);
}

TEST_F(ManipulationModule, BudgetFailuresAreRetriedWithAShortBudgetNeverRefused) {
  // work=1: every query that needs more than its first configuration evaluation runs out of
  // work — a budget failure, which proves nothing.
  init({"scene=scenes/dexterity.yaml", "seed=1", "nodes=0", "work=1", "knowledge=1"});
  load("dexterity");
  using testing::fake_fluents;
  using testing::fake_predicates;
  const int rear = enc().find_movable("cube_rear1");
  ASSERT_GE(rear, 0);
  const std::string place = start_place(rear);
  const auto pick = call("cube_rear1", place, "side_0");
  EXPECT_EQ(lib.check_transit(pick, fake_predicates, fake_fluents, 0), modules::INFINITE_COST);
  // The same goal with the same object poses from another arm configuration: tried again (one
  // short attempt), not refused as if proven.
  state().fluents["(q0)"] += 1e-3;
  EXPECT_EQ(lib.check_transit(pick, fake_predicates, fake_fluents, 0), modules::INFINITE_COST);
  // Nor does the heuristic treat the grasp as failed.
  EXPECT_EQ(lib.check_transit(pick, fake_predicates, fake_fluents, 1), 0.0);
  // Another object moved: a different world, the whole budget again.
  Isometry3 X = scene().movables[enc().find_movable("cube_front")].X_WO;
  X.translation().y() += 0.05;
  set_pose("cube_front", X);
  EXPECT_EQ(lib.check_transit(pick, fake_predicates, fake_fluents, 0), modules::INFINITE_COST);
  const auto st = exit_stats();
  EXPECT_EQ(st["transit_failures"].get<long>(), 3);
  EXPECT_EQ(st["learned_rejects"].get<long>(), 0);
  EXPECT_EQ(st["relaxed_rejects"].get<long>(), 0);
  EXPECT_EQ(st["budget_retries"].get<long>(), 1);
  // Default attempts=2: one restart for each call with the whole budget, none for the retry.
  EXPECT_EQ(st["restarts"].get<long>(), 2);
}

namespace never_free {

/// tests/planner/integrated/scenes/never_free_place.yaml: target, cover and blocker start at
/// explicit poses; goal_place is free, covered_place lies under the cover.
const std::string kScene =
    std::string(ATTACHE_SOURCE_DIR) + "/tests/planner/integrated/scenes/never_free_place.yaml";
/// Where the blocker hovers over goal_place: over a put-down box's top, in the way of the
/// gripper of every top grasp (as in GoalFailuresOfTheStaticsAloneAreRefusedInEveryState).
constexpr double kAbove = 0.15;      // [m]
constexpr double kOutOfReach = 4.0;  // [m] beyond the arm's ~1 m reach

}  // namespace never_free

// The reviewer's case of FailureMemo::set_freeable_places, end to end through the entry points.
// Only top_0 can pick the target from its start (no IK for the other grasps there), and top_0's
// put-down at goal_place found no clear goal configuration with the blocker over it — a proof for
// that world only. A regrasp at covered_place (put down with top_0, picked with another grasp,
// put down at goal_place with that one) would keep goal_place reachable in the relaxed task, so
// steering top_0 away from goal_place looks safe; but covered_place lies under the cover, which
// never moves off it, and is nobody's initial place: with the informed domain (free
// covered_place) never holds. Refusing top_0 at goal_place would then leave the target no way to
// goal_place at all, and every state a dead end for the heuristic, also once the blocker is gone.
TEST_F(ManipulationModule, TheRelaxedCheckRoutesNoWayThroughAPlaceThatNeverBecomesFree) {
  using testing::fake_fluents;
  using testing::fake_predicates;
  const Scene scene = load_scene(never_free::kScene);
  const manipulation::DomainEncoding enc(scene);
  for (const bool informed : {false, true}) {
    SCOPED_TRACE(informed ? "informed=1" : "informed=0");
    init({"scene=" + never_free::kScene, "seed=3", "nodes=20", "knowledge=1",
          informed ? "informed=1" : "informed=0"});
    FakeState state = initial_state(scene, enc);
    current_state() = &state;
    const auto set = [&](const std::string& object, const Isometry3& X_WO) {
      const auto pose = manipulation::encode_pose(X_WO);
      for (int k = 0; k < manipulation::kPoseFluents; ++k)
        state.fluents["(p" + std::to_string(k) + " " + object + ")"] = pose[k];
    };
    const int target = enc.find_movable("target");
    ASSERT_GE(target, 0);
    const Isometry3 X_target = scene.movables[target].X_WO;
    const std::string start = enc.places()[enc.initial_place(target)].name;
    // The target out of reach: no IK for top_1..top_3 at its start (a proof in every world).
    Isometry3 X_far = X_target;
    X_far.translation().x() += never_free::kOutOfReach;
    set("target", X_far);
    for (const char* g : {"top_1", "top_2", "top_3"})
      EXPECT_EQ(lib.check_transit(call("target", start, g), fake_predicates, fake_fluents, 0),
                modules::INFINITE_COST)
          << g;
    set("target", X_target);
    // Held with top_0 (from the initial arm configuration), the blocker over goal_place.
    state.atoms["(on target " + start + ")"] = false;
    state.atoms["(handempty)"] = false;
    state.atoms["(holding target top_0)"] = true;
    Isometry3 X_over = enc.places()[enc.find_place("goal_place")].X_WP;
    X_over.translation().z() += never_free::kAbove;
    set("blocker", X_over);
    const auto put = call("target", "goal_place", "top_0");
    EXPECT_EQ(lib.check_transfer(put, fake_predicates, fake_fluents, 0), modules::INFINITE_COST);
    // The heuristic: top_0 at goal_place is the target's only way there once covered_place is
    // left out; with every place usable (the plain domain) the regrasp there keeps another.
    EXPECT_EQ(lib.check_transfer(put, fake_predicates, fake_fluents, 1),
              informed ? 0.0 : modules::INFINITE_COST);
    EXPECT_EQ(
        lib.check_transfer(call("target", "goal_place", "top_1"), fake_predicates, fake_fluents, 1),
        0.0);
    const auto st = exit_stats();
    // The put-down failed at its goal because of the blocker (a movable), not by occupancy.
    EXPECT_EQ(st["transfer_failures"].get<long>(), 1);
    EXPECT_EQ(st["occupancy_rejects"].get<long>(), 0);
    EXPECT_EQ(st["static_probes"].get<long>(), 1);
    EXPECT_EQ(st["static_proofs"].get<long>(), 0);
    EXPECT_EQ(st["transit_failures"].get<long>(), 3);
    EXPECT_EQ(st["never_free_places"].get<int>(), informed ? 1 : 0);
    EXPECT_EQ(st["relaxed_rejects"].get<long>(), informed ? 0 : 1);
  }
}

}  // namespace
}  // namespace attache
