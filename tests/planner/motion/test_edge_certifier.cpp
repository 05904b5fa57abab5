// Certified edges against an independent referee. On random short edges between valid
// configurations of the dexterity scene with the board, every edge our certifier (on our distance
// engine) calls Free must stay clear under a dense FCL check: steps small enough that no robot
// point moves more than 1 mm, same safety distance. The same edges go through OMPL's
// DiscreteMotionValidator at its default resolution (with FCL state checks) to count how many
// colliding edges it accepts.
//
// CI checks kDefaultEdges edges; the documented full run (docs/benchmarks.md, "Motion") is
//   ATTACHE_MOTION_EDGES=10000 build/tests/planner/motion/test_motion_edge_certifier \
//     --gtest_filter='*DenseReferee*'
// Edge i is drawn from its own seed, so the run can be split into shards that add up to exactly
// the full run: ATTACHE_MOTION_EDGE_FIRST=k runs edges [k, ATTACHE_MOTION_EDGES) only.

#include <gtest/gtest.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <limits>
#include <random>
#include <thread>

#include "core/scene_loader.h"
#include "planner/motion/edge_certifier.h"
#include "planner/motion/proximity_clearance_world.h"
#include "planner/motion/scene_bodies.h"
#include "tests/planner/motion/support/fcl_clearance_world.h"
#include "tests/planner/motion/support/static_certifier.h"

namespace attache::motion {
namespace {

namespace ob = ompl::base;

constexpr int kDefaultEdges = 50;    // CI sample: ~0.2-0.3 s CPU per edge (sampling + referee)
constexpr double kDenseStep = 1e-3;  ///< [m] most any robot point moves between dense checks
/// FCL's reference distances are lowered by kSlack (rounding); the referee allows for it.
constexpr double kRefereeSlack = 2 * testing::FclClearanceWorld::kSlack;
constexpr int kProgressEvery = 500;  ///< edges per thread between progress lines (stderr)
constexpr double kMinEdge = 0.03, kMaxEdge = 0.15;  ///< [rad] near-obstacle offset

std::string scene_path(const char* name) {
  return std::string(ATTACHE_SOURCE_DIR) + "/scenes/" + name + ".yaml";
}

/// End of the edge range: the run covers edges [first_edge(), edge_count()).
int edge_count() {
  const char* env = std::getenv("ATTACHE_MOTION_EDGES");
  return env ? std::max(1, std::atoi(env)) : kDefaultEdges;
}

/// First edge of this shard (0 unless ATTACHE_MOTION_EDGE_FIRST is set).
int first_edge() {
  const char* env = std::getenv("ATTACHE_MOTION_EDGE_FIRST");
  return env ? std::max(0, std::atoi(env)) : 0;
}

struct EdgeOutcome {
  EdgeStatus ours = EdgeStatus::Unproven;
  /// The same edge with both ends resolved per pair for it (clearance_for_motion), as the
  /// planner does for shortcuts and approach motions.
  EdgeStatus ours_per_pair = EdgeStatus::Unproven;
  bool dmv_accepts = false;
  bool collides = false;  ///< under the dense referee (only evaluated if someone accepted it)
  int dense_steps = 0;
};

struct Totals {
  int edges = 0, free = 0, blocked = 0, unproven = 0, colliding_checked = 0;
  int ours_free_colliding = 0, dmv_accepted = 0, dmv_accepted_colliding = 0;
  int per_pair_free = 0, per_pair_free_colliding = 0;
  long dense_steps = 0;
};

class EdgeExperiment {
 public:
  explicit EdgeExperiment(const Scene& scene)
      : scene_(scene),
        bounds_(*scene.robot),
        pairs_(moving_pairs(static_pairs(scene), bounds_)),
        ours_world_(scene),
        fcl_world_(scene),
        ours_(ours_world_.make_model(pairs_, initial_geometry(scene))),
        fcl_(fcl_world_.make_model(pairs_, initial_geometry(scene))),
        certifier_(*ours_, bounds_, scene.options.safety_distance) {}

  /// Edges [begin, end) of the deterministic sequence (edge i is drawn from seed i).
  void run(int begin, int end, std::vector<EdgeOutcome>& out) const {
    const RobotModel& robot = *scene_.robot;
    const int dof = robot.dof();
    const double s = scene_.options.safety_distance;
    auto ours_q = ours_->new_query();
    auto fcl_q = fcl_->new_query();
    auto space = std::make_shared<ob::RealVectorStateSpace>(dof);
    ob::RealVectorBounds limits(dof);
    for (int j = 0; j < dof; ++j) {
      limits.setLow(j, robot.lower_limits()[j]);
      limits.setHigh(j, robot.upper_limits()[j]);
    }
    space->setBounds(limits);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    // Default resolution (1% of the space's extent), DiscreteMotionValidator (the default).
    si->setStateValidityChecker([&](const ob::State* st) {
      const double* v = st->as<ob::RealVectorStateSpace::StateType>()->values;
      fcl_q->set_configuration(Eigen::Map<const Eigen::VectorXd>(v, dof));
      return fcl_q->all_at_least(s + kRefereeSlack);
    });
    si->setup();
    ob::State* sa = si->allocState();
    ob::State* sb = si->allocState();
    const auto fcl_valid = [&](const Eigen::VectorXd& q) {
      fcl_q->set_configuration(q);
      return fcl_q->all_at_least(s + kRefereeSlack);
    };
    // The dense referee: a step collides when some pair is closer than s by more than FCL's
    // rounding allowance. all_at_least culls pairs by their AABBs (at distance >= the bound) and
    // runs FCL's distance with an early out at the bound for the rest.
    const auto dense_clear = [&](const Eigen::VectorXd& q) {
      fcl_q->set_configuration(q);
      return fcl_q->all_at_least(s - kRefereeSlack);
    };
    CertifierStats stats;
    int done = 0, free = 0, free_colliding = 0, dmv = 0, dmv_colliding = 0;
    for (int i = begin; i < end; ++i) {
      std::mt19937_64 rng(static_cast<std::uint64_t>(i) * 7919 + 17);
      Eigen::VectorXd q_a(dof), q_b(dof);
      // Edges near obstacles, where verdicts differ: even i graze (q_a is valid but a nearby
      // configuration is not), odd i cross (their midpoint region holds an invalid
      // configuration, both ends are valid).
      for (;;) {
        for (int j = 0; j < dof; ++j) {
          q_a[j] = std::uniform_real_distribution<double>(robot.lower_limits()[j],
                                                          robot.upper_limits()[j])(rng);
        }
        if (!fcl_valid(q_a)) continue;
        Eigen::VectorXd u(dof);
        for (int j = 0; j < dof; ++j) u[j] = std::normal_distribution<double>()(rng);
        u.normalize();
        const double length = std::uniform_real_distribution<double>(kMinEdge, kMaxEdge)(rng);
        const Eigen::VectorXd q_c = q_a + length * u;
        if (!robot.within_limits(q_c) || fcl_valid(q_c)) continue;
        if (i % 2 == 0) {
          Eigen::VectorXd v(dof);
          for (int j = 0; j < dof; ++j) v[j] = std::normal_distribution<double>()(rng);
          q_b = q_a + length * v.normalized();
        } else {
          q_b = q_a + 2 * length * u;
        }
        if (!robot.within_limits(q_b) || !fcl_valid(q_b)) continue;
        break;
      }
      EdgeOutcome& o = out[i];
      o.ours = certifier_.certify(*ours_q, q_a, q_b, stats);
      {
        const Eigen::VectorXd abs_dq = (q_b - q_a).cwiseAbs();
        std::vector<double> eta_a, eta_b;
        const bool ends_ok = certifier_.clearance_for_motion(*ours_q, q_a, abs_dq, eta_a, stats) &&
                             certifier_.clearance_for_motion(*ours_q, q_b, abs_dq, eta_b, stats);
        o.ours_per_pair = ends_ok ? certifier_.certify(*ours_q, q_a, q_b, eta_a, eta_b, stats)
                                  : EdgeStatus::Blocked;
      }
      std::copy(q_a.data(), q_a.data() + dof,
                sa->as<ob::RealVectorStateSpace::StateType>()->values);
      std::copy(q_b.data(), q_b.data() + dof,
                sb->as<ob::RealVectorStateSpace::StateType>()->values);
      o.dmv_accepts = si->checkMotion(sa, sb);
      if (o.ours == EdgeStatus::Free || o.ours_per_pair == EdgeStatus::Free || o.dmv_accepts) {
        const Eigen::VectorXd dq = q_b - q_a;
        const double travel = (bounds_.link_radii() * dq.cwiseAbs()).maxCoeff();
        o.dense_steps = std::max(1, static_cast<int>(std::ceil(travel / kDenseStep)));
        for (int k = 0; k <= o.dense_steps && !o.collides; ++k) {
          o.collides = !dense_clear(q_a + (static_cast<double>(k) / o.dense_steps) * dq);
        }
      }
      // Partial counts of long runs survive an interrupted run.
      ++done;
      free += o.ours == EdgeStatus::Free;
      free_colliding += o.ours == EdgeStatus::Free && o.collides;
      dmv += o.dmv_accepts;
      dmv_colliding += o.dmv_accepts && o.collides;
      if (done % kProgressEvery == 0) {
        std::fprintf(stderr,
                     "[edges %d..%d] %d done: certified free %d (colliding %d); "
                     "DiscreteMotionValidator accepted %d (colliding %d)\n",
                     begin, end, done, free, free_colliding, dmv, dmv_colliding);
      }
    }
    si->freeState(sa);
    si->freeState(sb);
  }

 private:
  const Scene& scene_;
  MotionBounds bounds_;
  std::vector<BodyPair> pairs_;
  ProximityClearanceWorld ours_world_;
  testing::FclClearanceWorld fcl_world_;
  std::unique_ptr<ClearanceModel> ours_, fcl_;
  EdgeCertifier certifier_;
};

TEST(EdgeCertifier, DenseRefereeFindsNoCollisionOnCertifiedEdgesInDexterityBoard) {
  const Scene scene = load_scene(scene_path("dexterity_board"));
  const EdgeExperiment experiment(scene);
  const int last = edge_count();
  const int first = std::min(first_edge(), last - 1);
  const int n = last - first;
  std::vector<EdgeOutcome> out(last);
  const std::clock_t cpu0 = std::clock();
  const auto wall0 = std::chrono::steady_clock::now();
  const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) {
    pool.emplace_back([&, t] {
      const int begin = first + static_cast<int>(static_cast<long>(n) * t / threads);
      const int end = first + static_cast<int>(static_cast<long>(n) * (t + 1) / threads);
      experiment.run(begin, end, out);
    });
  }
  for (auto& th : pool) th.join();
  const double cpu = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  Totals t;
  for (int i = first; i < last; ++i) {
    const EdgeOutcome& o = out[i];
    ++t.edges;
    t.free += o.ours == EdgeStatus::Free;
    t.blocked += o.ours == EdgeStatus::Blocked;
    t.unproven += o.ours == EdgeStatus::Unproven;
    t.colliding_checked += o.collides;
    t.ours_free_colliding += o.ours == EdgeStatus::Free && o.collides;
    t.dmv_accepted += o.dmv_accepts;
    t.per_pair_free += o.ours_per_pair == EdgeStatus::Free;
    t.per_pair_free_colliding += o.ours_per_pair == EdgeStatus::Free && o.collides;
    t.dmv_accepted_colliding += o.dmv_accepts && o.collides;
    t.dense_steps += o.dense_steps;
  }
  std::printf(
      "edges [%d, %d) = %d: certified free %d, blocked %d, unproven %d; dense referee (%ld steps "
      "of <= 1 mm): "
      "%d accepted edges collide, of them certified free %d; OMPL DiscreteMotionValidator "
      "(default resolution) accepts %d, of them colliding %d\n",
      first, last, t.edges, t.free, t.blocked, t.unproven, t.dense_steps, t.colliding_checked,
      t.ours_free_colliding, t.dmv_accepted, t.dmv_accepted_colliding);
  std::printf("per-pair end bounds: certified free %d, of them colliding %d\n", t.per_pair_free,
              t.per_pair_free_colliding);
  std::printf("%u threads: %.1f s CPU, %.1f s wall (%.3f s CPU per edge)\n", threads, cpu, wall,
              cpu / n);
  EXPECT_EQ(t.ours_free_colliding, 0);
  EXPECT_EQ(t.per_pair_free_colliding, 0);
  // The sample must exercise both verdicts, or it proves nothing.
  EXPECT_GT(t.free, n / 10);
  EXPECT_GT(t.per_pair_free, n / 10);
  EXPECT_GT(t.blocked, 0);
}

// A validity check (|Δq| = 0: roadmap samples, the lazy search's probes) skips the kinematics
// and radii a motion needs. Its bounds must be exactly those of the full computation for a
// vanishing motion (λ/2 ~ 1e-300 m rounds away next to s), its verdicts and work counts too.
TEST(EdgeCertifier, ValidityCheckAtRestHasTheBoundsOfAVanishingMotion) {
  const testing::StaticCertifierScene setup(load_scene(scene_path("dexterity_board")));
  const EdgeCertifier& certifier = setup.static_certifier.certifier();
  const auto at_rest_query = setup.static_certifier.model().new_query();
  const auto moving_query = setup.static_certifier.model().new_query();
  const RobotModel& robot = *setup.scene.robot;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(robot.dof());
  const Eigen::VectorXd vanishing = Eigen::VectorXd::Constant(robot.dof(), 1e-300);
  std::mt19937_64 rng(5);
  CertifierStats at_rest_stats, moving_stats;
  std::vector<double> eta_at_rest, eta_moving;
  int valid = 0, invalid = 0;
  for (int i = 0; i < 200; ++i) {
    Eigen::VectorXd q(robot.dof());
    for (int j = 0; j < robot.dof(); ++j) {
      q[j] = std::uniform_real_distribution<double>(robot.lower_limits()[j],
                                                    robot.upper_limits()[j])(rng);
    }
    at_rest_query->reset_warm_start();
    moving_query->reset_warm_start();
    const bool a =
        certifier.clearance_for_motion(*at_rest_query, q, zero, eta_at_rest, at_rest_stats);
    const bool b =
        certifier.clearance_for_motion(*moving_query, q, vanishing, eta_moving, moving_stats);
    ASSERT_EQ(a, b) << "configuration " << i;
    ASSERT_EQ(at_rest_stats.pair_queries, moving_stats.pair_queries) << "configuration " << i;
    if (!b) {
      ++invalid;
      continue;
    }
    ++valid;
    ASSERT_EQ(eta_at_rest.size(), eta_moving.size());
    for (std::size_t p = 0; p < eta_moving.size(); ++p)
      ASSERT_EQ(eta_at_rest[p], eta_moving[p]) << "configuration " << i << " pair " << p;
  }
  EXPECT_EQ(at_rest_stats.configurations, moving_stats.configurations);
  // Random configurations of this scene are often in collision (the board, the arm itself).
  EXPECT_GT(valid, 10);
  EXPECT_GT(invalid, 10);
}

/// Our engine's query with its cheap bound hidden (the interface's default), so
/// clearance_for_motion asks every pair for its configuration-dependent want; or shown. Records
/// the want of each pair's last lower_bound() call since set_configuration().
class CheapBoundSwitch : public ClearanceQuery {
 public:
  CheapBoundSwitch(std::unique_ptr<ClearanceQuery> inner, bool show)
      : inner_(std::move(inner)), show_(show) {}
  void set_configuration(const Eigen::VectorXd& q) override {
    wants.clear();
    inner_->set_configuration(q);
  }
  double lower_bound(std::size_t i, double want) override {
    if (wants.size() <= i) wants.resize(i + 1, std::numeric_limits<double>::quiet_NaN());
    wants[i] = want;
    return inner_->lower_bound(i, want);
  }
  double cheap_lower_bound(std::size_t i) override {
    return show_ ? inner_->cheap_lower_bound(i) : ClearanceQuery::cheap_lower_bound(i);
  }
  bool closer_than(std::size_t i, double d) override { return inner_->closer_than(i, d); }
  bool all_at_least(double d) override { return inner_->all_at_least(d); }
  double tolerance() const override { return inner_->tolerance(); }
  void reset_warm_start() override { inner_->reset_warm_start(); }

 public:
  std::vector<double> wants;

 private:
  std::unique_ptr<ClearanceQuery> inner_;
  bool show_;
};

TEST(EdgeCertifier, CheapBoundsGiveTheBoundsOfTheConfigurationDependentWant) {
  // clearance_for_motion settles a pair by its cheap bound (bounding spheres) when that clears
  // the want of the whole-range weights, and computes the kinematics and radii only for the
  // pairs that do not. The bounds, verdicts and pair queries must be those of asking every pair
  // for its configuration-dependent want, on motions short and long, and the cheap bound must
  // settle some pairs but not all (else the test would not see the difference).
  const testing::StaticCertifierScene setup(load_scene(scene_path("tables")));
  const EdgeCertifier& certifier = setup.static_certifier.certifier();
  CheapBoundSwitch hidden(setup.static_certifier.model().new_query(), false);
  CheapBoundSwitch shown(setup.static_certifier.model().new_query(), true);
  const RobotModel& robot = *setup.scene.robot;
  std::mt19937_64 rng(7);
  CertifierStats hidden_stats, shown_stats;
  std::vector<double> eta_hidden, eta_shown;
  int valid = 0, settled = 0, computed = 0;
  for (int i = 0; i < 300; ++i) {
    Eigen::VectorXd q(robot.dof()), abs_dq(robot.dof());
    const double scale = i % 3 == 0 ? 0.02 : i % 3 == 1 ? 0.2 : 1.0;  // [rad]
    for (int j = 0; j < robot.dof(); ++j) {
      q[j] = std::uniform_real_distribution<double>(robot.lower_limits()[j],
                                                    robot.upper_limits()[j])(rng);
      abs_dq[j] = scale * std::uniform_real_distribution<double>(0.0, 1.0)(rng);
    }
    hidden.reset_warm_start();
    shown.reset_warm_start();
    const bool a = certifier.clearance_for_motion(hidden, q, abs_dq, eta_hidden, hidden_stats);
    const bool b = certifier.clearance_for_motion(shown, q, abs_dq, eta_shown, shown_stats);
    ASSERT_EQ(a, b) << "configuration " << i;
    ASSERT_EQ(hidden_stats.pair_queries, shown_stats.pair_queries) << "configuration " << i;
    ASSERT_EQ(eta_hidden.size(), eta_shown.size());
    // The hidden query is asked every pair up to where the check stopped; the shown one only
    // the pairs its cheap bound does not settle.
    ASSERT_GE(hidden.wants.size(), shown.wants.size());
    for (std::size_t p = 0; p < hidden.wants.size(); ++p) {
      ASSERT_EQ(eta_hidden[p], eta_shown[p]) << "configuration " << i << " pair " << p;
      if (p < shown.wants.size() && !std::isnan(shown.wants[p])) {
        ASSERT_EQ(shown.wants[p], hidden.wants[p]) << "configuration " << i << " pair " << p;
        ++computed;
        continue;
      }
      // Settled without a lower_bound() call: the cheap bound clears the pair's own want, so
      // lower_bound() would have answered it.
      ASSERT_GE(shown.cheap_lower_bound(p), hidden.wants[p]) << "configuration " << i;
      ASSERT_EQ(eta_shown[p], shown.cheap_lower_bound(p)) << "configuration " << i;
      ++settled;
    }
    valid += b;
  }
  EXPECT_EQ(hidden_stats.configurations, shown_stats.configurations);
  EXPECT_GT(valid, 30);
  EXPECT_GT(settled, 100);
  EXPECT_GT(computed, 100);
}

TEST(EdgeCertifier, CheapLowerBoundIsWhatLowerBoundAnswersAtOrBelowIt) {
  // The promise clearance_for_motion relies on: for every want at or below
  // cheap_lower_bound(i), lower_bound(i, want) is exactly that value (our engine: the bounding
  // spheres' distance), and a lower bound of the distance FCL's reference world measures.
  const testing::StaticCertifierScene setup(load_scene(scene_path("tables")));
  const ClearanceModel& model = setup.static_certifier.model();
  const auto query = model.new_query();
  std::vector<BodyPair> pairs;
  for (std::size_t p = 0; p < model.num_pairs(); ++p) pairs.push_back(model.pair(p));
  const testing::FclClearanceWorld fcl_world(setup.scene);
  const auto fcl_model = fcl_world.make_model(pairs, initial_geometry(setup.scene));
  const auto fcl_query = fcl_model->new_query();
  const RobotModel& robot = *setup.scene.robot;
  std::mt19937_64 rng(11);
  int checked = 0;
  for (int i = 0; i < 50; ++i) {
    Eigen::VectorXd q(robot.dof());
    for (int j = 0; j < robot.dof(); ++j) {
      q[j] = std::uniform_real_distribution<double>(robot.lower_limits()[j],
                                                    robot.upper_limits()[j])(rng);
    }
    query->set_configuration(q);
    fcl_query->set_configuration(q);
    for (std::size_t p = 0; p < model.num_pairs(); ++p) {
      const double cheap = query->cheap_lower_bound(p);
      // FCL's distances are lowered by its kSlack; kRefereeSlack allows for that and rounding.
      EXPECT_LE(cheap,
                fcl_query->lower_bound(p, std::numeric_limits<double>::infinity()) + kRefereeSlack)
          << "configuration " << i << " pair " << p;
      if (!(cheap > 0)) continue;
      for (const double want : {cheap, 0.5 * cheap, 0.0}) {
        ASSERT_EQ(query->lower_bound(p, want), cheap) << "configuration " << i << " pair " << p;
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(EdgeCertifier, BodiesLeftOutOfTheSlotSubsetNeverTightenABound) {
  // certify() computes the radius, speed, weight and rate tables only for the bodies of the
  // pairs still open. Its soundness must not rest on that bookkeeping: a body left out gets rows
  // that bound it no tighter than its computed rows would (whole-range weights, no speed bound),
  // so a pair's λ from a subset's tables is never below its λ from all bodies' tables. Checked
  // row by row with and without a held object, and pair by pair on the certifier's pairs.
  const testing::StaticCertifierScene setup(load_scene(scene_path("tables")));
  const EdgeCertifier& certifier = setup.static_certifier.certifier();
  const Scene& scene = setup.scene;
  const RobotModel& robot = *scene.robot;
  ASSERT_TRUE(!scene.movables.empty() && !scene.movables.front().grasps.empty());
  Attachment held;
  held.movable = 0;
  held.link = robot.tool_link();
  held.X_LO = scene.movables.front().grasps.front().X_OG.inverse();
  const MotionBounds held_bounds(robot, held, &scene.movables.front().mesh_O);
  constexpr int kSubsetSegments = 60;
  constexpr double kLengths[] = {0.05, 0.3, 1.0};  // [rad]
  KinematicsData kin(robot);
  std::mt19937_64 rng(13);
  int rows_compared = 0, pairs_compared = 0;
  for (const MotionBounds* bounds : {&setup.bounds, &held_bounds}) {
    std::vector<int> all(bounds->num_slots());
    for (int b = 0; b < bounds->num_slots(); ++b) all[b] = b;
    for (int s = 0; s < kSubsetSegments; ++s) {
      Eigen::VectorXd q_a(robot.dof()), u(robot.dof());
      for (int j = 0; j < robot.dof(); ++j) {
        q_a[j] = std::uniform_real_distribution<double>(robot.lower_limits()[j],
                                                        robot.upper_limits()[j])(rng);
        u[j] = std::normal_distribution<double>()(rng);
      }
      const Eigen::VectorXd q_b = (q_a + kLengths[s % 3] * u.normalized())
                                      .cwiseMax(robot.lower_limits())
                                      .cwiseMin(robot.upper_limits());
      const Eigen::VectorXd dq = q_b - q_a;
      const Eigen::VectorXd abs_dq = dq.cwiseAbs();
      std::vector<int> subset, left_out;
      for (int b = 0; b < bounds->num_slots(); ++b) (rng() % 2 ? subset : left_out).push_back(b);
      EdgePointBounds full[3], part[3];
      for (int k = 0; k < 3; ++k) {
        const Eigen::VectorXd q = q_a + (0.5 * k) * dq;
        bounds->edge_point(q, dq, kin, full[k], &all);
        bounds->edge_point(q, dq, kin, part[k], &subset);
      }
      SubSegmentBounds whole_full, whole_part, left_full, right_full, left_part, right_part;
      bounds->sub_segment(full[0], full[2], abs_dq, 1.0, whole_full, &all);
      bounds->sub_segment(part[0], part[2], abs_dq, 1.0, whole_part, &subset);
      bounds->bisect(full[0], full[1], full[2], abs_dq, 0.0, 1.0, left_full, right_full, &all);
      bounds->bisect(part[0], part[1], part[2], abs_dq, 0.0, 1.0, left_part, right_part, &subset);
      const std::pair<const SubSegmentBounds*, const SubSegmentBounds*> halves[] = {
          {&whole_full, &whole_part}, {&left_full, &left_part}, {&right_full, &right_part}};
      for (int b : left_out) {
        for (int k = 0; k < 3; ++k) {
          ASSERT_TRUE((part[k].R.row(b).array() >= full[k].R.row(b).array()).all())
              << "segment " << s << " slot " << b;
          ASSERT_GE(part[k].V[b], full[k].V[b]) << "segment " << s << " slot " << b;
        }
        for (const auto& [f, p] : halves) {
          ASSERT_TRUE((p->W.row(b).array() >= f->W.row(b).array()).all())
              << "segment " << s << " slot " << b;
          ASSERT_GE(p->rates[b], f->rates[b]) << "segment " << s << " slot " << b;
          ASSERT_TRUE(std::isfinite(p->rates[b])) << "segment " << s << " slot " << b;
        }
        ++rows_compared;
      }
      if (bounds != &setup.bounds) continue;  // the certifier's pairs hold no object
      for (std::size_t pair = 0; pair < setup.static_certifier.model().num_pairs(); ++pair) {
        for (const auto& [f, p] : halves) {
          const double lambda_part = certifier.motion_bound(pair, p->W, p->rates, p->abs_dq);
          ASSERT_TRUE(std::isfinite(lambda_part)) << "segment " << s << " pair " << pair;
          ASSERT_GE(lambda_part, certifier.motion_bound(pair, f->W, f->rates, f->abs_dq))
              << "segment " << s << " pair " << pair;
        }
        ++pairs_compared;
      }
    }
  }
  EXPECT_GT(rows_compared, 500);
  EXPECT_GT(pairs_compared, 500);
}

}  // namespace
}  // namespace attache::motion
