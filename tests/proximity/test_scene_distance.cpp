// Scene-level distances on the paper scenes (tables, dexterity with board) at random robot
// configurations: ours against brute force (the referee: every triangle pair, poses computed
// independently here), FCL against the same referee, the three query modes' contracts, held
// objects, collision checks, and concurrent const queries.
#include <gtest/gtest.h>

#include <cstdlib>
#include <random>
#include <thread>

#include "core/kinematics.h"
#include "core/scene_loader.h"
#include "proximity/distance_engine.h"
#include "proximity/triangle_distance.h"

namespace attache::proximity {
namespace {

constexpr double kTol = 1e-9;
/// all_distances() radius for the brute-force comparison: the lines the GUI would draw.
constexpr double kNearRadius = 0.15;
/// Random configurations per scene (brute force costs ~0.1 s each); ATTACHE_FULL_SWEEP=N runs N.
constexpr int kConfigs = 12;
/// FCL's OBBRSS distance is expected to agree with the referee to this (it is a reference).
constexpr double kFclTol = 1e-6;

int configs() {
  const char* full = std::getenv("ATTACHE_FULL_SWEEP");
  return full ? std::max(1, std::atoi(full)) : kConfigs;
}

std::shared_ptr<const Scene> load(const std::string& name) {
  return std::make_shared<const Scene>(
      load_scene(std::string(ATTACHE_SOURCE_DIR) + "/scenes/" + name + ".yaml"));
}

/// Half of the configurations uniform in the joint limits (many collide), half near the
/// scene's initial configuration (mostly free, small clearances).
Eigen::VectorXd random_q(const RobotModel& robot, const Eigen::VectorXd& q0, std::mt19937& rng,
                         int i) {
  std::uniform_real_distribution<double> u(0, 1);
  Eigen::VectorXd q(robot.dof());
  for (int k = 0; k < robot.dof(); ++k) {
    const double lo = robot.lower_limits()[k], hi = robot.upper_limits()[k];
    q[k] = i % 2 ? lo + (hi - lo) * u(rng) : std::clamp(q0[k] + 0.6 * (2 * u(rng) - 1), lo, hi);
  }
  return q;
}

/// Independent referee: world pose of every body, then all triangle pairs.
struct Referee {
  const DistanceEngine& engine;
  std::vector<Isometry3> X_WB;
  std::vector<const TriangleMesh*> mesh;

  Referee(const DistanceEngine& e, const SceneState& s) : engine(e) {
    const Scene& scene = e.scene();
    KinematicsData kin(*scene.robot);
    forward_kinematics(*scene.robot, scene.X_WR, s.q, kin);
    for (const Body& b : e.bodies()) {
      switch (b.kind) {
        case BodyKind::RobotLink:
          X_WB.push_back(kin.X_WL[b.index]);
          mesh.push_back(&scene.robot->links()[b.index].collision_L);
          break;
        case BodyKind::Static:
          X_WB.push_back(scene.statics[b.index].X_WO);
          mesh.push_back(&scene.statics[b.index].mesh_O);
          break;
        case BodyKind::Movable:
          X_WB.push_back(b.index == s.attached ? kin.X_WL[scene.robot->tool_link()] * s.X_TO
                                               : s.X_WO[b.index]);
          mesh.push_back(&scene.movables[b.index].mesh_O);
          break;
      }
    }
  }
  double box_distance(int a, int b) const {
    return mesh[a]->transformed(X_WB[a]).aabb().distance(mesh[b]->transformed(X_WB[b]).aabb());
  }
  DistanceResult pair(int a, int b) const {
    return mesh_distance_brute_force(*mesh[a], X_WB[a], *mesh[b], X_WB[b]);
  }
};

double point_to_body(const Referee& ref, int body, const Vec3& p_W) {
  const TriangleMesh m = ref.mesh[body]->transformed(ref.X_WB[body]);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < m.num_triangles(); ++t)
    best = std::min(
        best, (closest_point_on_triangle(p_W, m.corner(t, 0), m.corner(t, 1), m.corner(t, 2)) - p_W)
                  .norm());
  return best;
}

class SceneDistance : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    scene_ = load(GetParam());
    ours_ = make_distance_engine(EngineKind::Ours, scene_);
    fcl_ = make_distance_engine(EngineKind::Fcl, scene_);
  }
  SceneState state(const Eigen::VectorXd& q) const {
    SceneState s = SceneState::initial(*scene_);
    s.q = q;
    return s;
  }
  std::shared_ptr<const Scene> scene_;
  std::unique_ptr<DistanceEngine> ours_, fcl_;
};

TEST_P(SceneDistance, PairSetsFollowTheirDefinitions) {
  const SceneState s = SceneState::initial(*scene_);
  const auto& bodies = ours_->bodies();
  const auto env = ours_->pairs(PairSet::RobotEnvironment, s);
  const auto robot = ours_->pairs(PairSet::Robot, s);
  const auto all = ours_->pairs(PairSet::All, s);
  EXPECT_LT(env.size(), robot.size());
  EXPECT_LT(robot.size(), all.size());
  int links = 0;
  for (const Body& b : bodies) links += b.kind == BodyKind::RobotLink;
  const int world = static_cast<int>(bodies.size()) - links;
  EXPECT_EQ(static_cast<int>(env.size()), links * world);
  for (std::size_t i = env.size(); i < robot.size(); ++i) {
    const auto [a, b] = robot[i];
    ASSERT_EQ(bodies[a].kind, BodyKind::RobotLink);
    ASSERT_EQ(bodies[b].kind, BodyKind::RobotLink);
    EXPECT_FALSE(scene_->robot->adjacent(bodies[a].index, bodies[b].index));
  }
  for (std::size_t i = robot.size(); i < all.size(); ++i) {
    const auto [a, b] = all[i];
    EXPECT_EQ(bodies[a].kind, BodyKind::Movable);
    EXPECT_NE(bodies[b].kind, BodyKind::RobotLink);
  }
  // Held object: paired with the world and the arm, never with the gripper that holds it.
  ASSERT_FALSE(scene_->movables.empty());
  SceneState held = s;
  held.attached = 0;
  const int held_body = static_cast<int>(
      std::find_if(bodies.begin(), bodies.end(),
                   [](const Body& b) { return b.kind == BodyKind::Movable && b.index == 0; }) -
      bodies.begin());
  const int tool = scene_->robot->tool_link();
  int with_links = 0;
  for (const auto& [a, b] : ours_->pairs(PairSet::Robot, held)) {
    EXPECT_NE(b == held_body ? a : -1, held_body);
    if (b != held_body || bodies[a].kind != BodyKind::RobotLink) continue;
    ++with_links;
    EXPECT_NE(bodies[a].index, tool);
    EXPECT_FALSE(
        scene_->robot->adjacent(std::min(bodies[a].index, tool), std::max(bodies[a].index, tool)));
  }
  EXPECT_GT(with_links, 0);
}

TEST_P(SceneDistance, OursEqualsBruteForceAndFclAgreesAtRandomConfigurations) {
  std::mt19937 rng(2024);
  const auto ws = ours_->make_workspace();
  const auto wf = fcl_->make_workspace();
  int checked_pairs = 0, fcl_disagreements = 0, fcl_pairs = 0;
  for (int i = 0; i < configs(); ++i) {
    const SceneState s = state(random_q(*scene_->robot, scene_->q_initial, rng, i));
    const Referee ref(*ours_, s);
    std::vector<PairDistance> got, got_fcl;
    ours_->all_distances(s, PairSet::All, kNearRadius, *ws, got);
    fcl_->all_distances(s, PairSet::All, kNearRadius, *wf, got_fcl);
    // Every pair truly within the radius is reported, and nothing else.
    std::size_t k = 0;
    double truth_min = std::numeric_limits<double>::infinity();
    for (const auto& [a, b] : ours_->pairs(PairSet::All, s)) {
      if (ref.box_distance(a, b) > kNearRadius) continue;
      const DistanceResult truth = ref.pair(a, b);
      truth_min = std::min(truth_min, truth.distance);
      if (truth.distance >= kNearRadius) continue;
      ASSERT_LT(k, got.size()) << "config " << i << " missing pair " << a << "," << b;
      ASSERT_EQ(got[k].body_a, a);
      ASSERT_EQ(got[k].body_b, b);
      ASSERT_NEAR(got[k].distance, truth.distance, kTol) << "config " << i;
      EXPECT_NEAR((got[k].q_W - got[k].p_W).norm(), got[k].distance, kTol);
      EXPECT_LE(point_to_body(ref, a, got[k].p_W), 1e-9);
      EXPECT_LE(point_to_body(ref, b, got[k].q_W), 1e-9);
      ++k;
      ++checked_pairs;
    }
    EXPECT_EQ(k, got.size()) << "config " << i;
    for (const PairDistance& f : got_fcl) {
      const DistanceResult truth = ref.pair(f.body_a, f.body_b);
      ++fcl_pairs;
      EXPECT_GE(f.distance, truth.distance - kTol);  // FCL reports a real pair: never below
      if (std::abs(f.distance - truth.distance) > kFclTol) ++fcl_disagreements;
    }
    // The minimum over the Robot set in the three modes.
    double robot_truth = std::numeric_limits<double>::infinity();
    for (const auto& [a, b] : ours_->pairs(PairSet::Robot, s))
      if (ref.box_distance(a, b) < robot_truth)
        robot_truth = std::min(robot_truth, ref.pair(a, b).distance);
    const MinimumDistance m =
        ours_->minimum_distance(s, PairSet::Robot, QueryRequest::exact(), *ws);
    ASSERT_NEAR(m.result.distance, robot_truth, kTol) << "config " << i;
    ASSERT_TRUE(m.result.has_points);
    EXPECT_NEAR(ref.pair(m.body_a, m.body_b).distance, robot_truth, kTol);
    EXPECT_LE(m.pairs_tested, m.pairs_total);
    const MinimumDistance mf =
        fcl_->minimum_distance(s, PairSet::Robot, QueryRequest::exact(), *wf);
    EXPECT_NEAR(mf.result.distance, robot_truth, kFclTol) << "config " << i;
    EXPECT_EQ(ours_->in_collision(s, PairSet::Robot, *ws), robot_truth == 0) << "config " << i;
    EXPECT_EQ(fcl_->in_collision(s, PairSet::Robot, *wf), robot_truth == 0) << "config " << i;
    const double delta = std::max(1e-6, 1e-3 * robot_truth);
    const MinimumDistance above =
        ours_->minimum_distance(s, PairSet::Robot, QueryRequest::bounded(robot_truth + delta), *ws);
    ASSERT_FALSE(above.result.at_least_threshold) << "config " << i;
    EXPECT_LT(above.result.distance, robot_truth + delta);
    if (robot_truth - delta > 0) {
      const MinimumDistance below = ours_->minimum_distance(
          s, PairSet::Robot, QueryRequest::bounded(robot_truth - delta), *ws);
      ASSERT_TRUE(below.result.at_least_threshold) << "config " << i;
      EXPECT_GE(below.result.distance, robot_truth - delta);
      EXPECT_LE(below.result.distance, robot_truth + kTol);
    }
    for (double eps : {0.0, 1e-3, 1e-2}) {
      const MinimumDistance lb =
          ours_->minimum_distance(s, PairSet::Robot, QueryRequest::lower_bound(eps), *ws);
      ASSERT_LE(lb.result.distance, robot_truth + kTol) << "config " << i << " eps " << eps;
      ASSERT_GE(lb.result.distance, robot_truth - eps - kTol) << "config " << i << " eps " << eps;
    }
  }
  EXPECT_GT(checked_pairs, configs());
  // FCL is a reference: a rare disagreement is its known triangle-distance error, not ours.
  EXPECT_LE(fcl_disagreements, fcl_pairs / 50) << fcl_disagreements << " of " << fcl_pairs;
  std::cout << GetParam() << ": " << checked_pairs << " pairs vs brute force; FCL disagrees (>"
            << kFclTol << " m) on " << fcl_disagreements << " of " << fcl_pairs << "\n";
}

TEST_P(SceneDistance, HeldObjectMovesWithTheToolAndMatchesBruteForce) {
  const MovableObject& obj = scene_->movables.front();
  ASSERT_FALSE(obj.grasps.empty());
  std::mt19937 rng(7);
  const auto ws = ours_->make_workspace();
  for (int i = 0; i < std::max(2, configs() / 3); ++i) {
    SceneState s = state(random_q(*scene_->robot, scene_->q_initial, rng, 0));
    s.attached = 0;
    s.X_TO = obj.grasps.front().X_OG.inverse();
    const Referee ref(*ours_, s);
    const MinimumDistance m =
        ours_->minimum_distance(s, PairSet::Robot, QueryRequest::exact(), *ws);
    double truth = std::numeric_limits<double>::infinity();
    for (const auto& [a, b] : ours_->pairs(PairSet::Robot, s))
      if (ref.box_distance(a, b) < truth) truth = std::min(truth, ref.pair(a, b).distance);
    ASSERT_NEAR(m.result.distance, truth, kTol) << "config " << i;
    const MinimumDistance mf = fcl_->minimum_distance(s, PairSet::Robot, QueryRequest::exact());
    EXPECT_NEAR(mf.result.distance, truth, kFclTol) << "config " << i;
  }
}

TEST_P(SceneDistance, ConcurrentConstQueriesGiveTheSequentialAnswers) {
  constexpr int kThreads = 4, kQueries = 40;
  std::mt19937 rng(99);
  std::vector<SceneState> states;
  for (int i = 0; i < kQueries; ++i)
    states.push_back(state(random_q(*scene_->robot, scene_->q_initial, rng, i)));
  for (DistanceEngine* engine : {ours_.get(), fcl_.get()}) {
    // Fresh engine for ours so that the lazily built caches are built concurrently too.
    std::unique_ptr<DistanceEngine> fresh = make_distance_engine(engine->kind(), scene_);
    std::vector<double> expected;
    {
      const auto ws = engine->make_workspace();
      for (const SceneState& s : states)
        expected.push_back(
            engine->minimum_distance(s, PairSet::All, QueryRequest::exact(), *ws).result.distance);
    }
    std::vector<std::vector<double>> got(kThreads);
    std::vector<std::thread> threads;
    for (int t = 0; t < kThreads; ++t)
      threads.emplace_back([&, t] {
        const auto ws = fresh->make_workspace();
        for (int k = 0; k < kQueries; ++k) {
          const SceneState& s = states[(k + 7 * t) % kQueries];
          got[t].push_back(
              fresh->minimum_distance(s, PairSet::All, QueryRequest::exact(), *ws).result.distance);
        }
      });
    for (auto& th : threads) th.join();
    for (int t = 0; t < kThreads; ++t)
      for (int k = 0; k < kQueries; ++k)
        EXPECT_EQ(got[t][k], expected[(k + 7 * t) % kQueries])
            << engine_name(engine->kind()) << " thread " << t;
  }
}

TEST(DistanceEngineNames, RoundTrip) {
  for (EngineKind k : {EngineKind::Ours, EngineKind::Fcl})
    EXPECT_EQ(parse_engine_kind(engine_name(k)), k);
  EXPECT_FALSE(parse_engine_kind("pqp").has_value());
}

INSTANTIATE_TEST_SUITE_P(PaperScenes, SceneDistance,
                         ::testing::Values("tables", "dexterity_board"));

}  // namespace
}  // namespace attache::proximity
