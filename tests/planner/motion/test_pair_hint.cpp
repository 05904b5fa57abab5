// Quick rejection by recently failing pairs (planner/motion/pair_hint.h): the proximity
// adapter's closer_than() proves what it says (checked against FCL's exact distance), and a
// validity check with a hint gives exactly the verdicts and work counts of the full check (and,
// with warm starts reset per configuration, its η) while asking far fewer pairs where
// configurations keep failing on the same pair.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/scene_loader.h"
#include "planner/motion/pair_hint.h"
#include "planner/motion/proximity_clearance_world.h"
#include "planner/motion/scene_bodies.h"
#include "tests/planner/motion/support/fcl_clearance_world.h"
#include "tests/planner/motion/support/static_certifier.h"

namespace attache::motion {
namespace {

Scene dexterity_board() {
  return load_scene(std::string(ATTACHE_SOURCE_DIR) + "/scenes/dexterity_board.yaml");
}

Eigen::VectorXd random_configuration(const RobotModel& robot, std::mt19937_64& rng) {
  Eigen::VectorXd q(robot.dof());
  for (int j = 0; j < robot.dof(); ++j) {
    std::uniform_real_distribution<double> u(robot.lower_limits()[j], robot.upper_limits()[j]);
    q[j] = u(rng);
  }
  return q;
}

TEST(PairHint, KeepsTheMostRecentFailuresFirstWithoutDuplicates) {
  PairHint hint;
  EXPECT_TRUE(hint.empty());
  hint.note(5);
  hint.note(7);
  ASSERT_EQ(hint.size(), 2);
  EXPECT_EQ(hint[0], 7u);
  EXPECT_EQ(hint[1], 5u);
  hint.note(5);  // moves to the front, no second entry
  ASSERT_EQ(hint.size(), 2);
  EXPECT_EQ(hint[0], 5u);
  EXPECT_EQ(hint[1], 7u);
  // Past the capacity the oldest goes.
  for (int i = 0; i < PairHint::kCapacity; ++i) hint.note(100 + i);
  ASSERT_EQ(hint.size(), PairHint::kCapacity);
  EXPECT_EQ(hint[0], static_cast<std::uint32_t>(100 + PairHint::kCapacity - 1));
  for (int i = 0; i < hint.size(); ++i) EXPECT_NE(hint[i], 7u);

  // A failed full check stops at the first pair not above s; later entries are left at 0.
  PairHint from_eta;
  from_eta.note_failure({0.30, 0.021, 0.02, 0.0, 0.0}, 0.02);
  ASSERT_EQ(from_eta.size(), 1);
  EXPECT_EQ(from_eta[0], 2u);
  from_eta.note_failure({0.30, 0.50}, 0.02);  // nothing failed: unchanged
  EXPECT_EQ(from_eta.size(), 1);
}

TEST(PairHint, CloserThanIsAProofAndCatchesEveryPairClearlyTooClose) {
  const Scene scene = dexterity_board();
  const double s = scene.options.safety_distance;
  const MotionBounds bounds(*scene.robot);
  const std::vector<BodyPair> pairs = moving_pairs(static_pairs(scene), bounds);
  const ProximityClearanceWorld ours(scene);
  testing::FclClearanceWorld fcl(scene);
  const auto ours_model = ours.make_model(pairs, initial_geometry(scene));
  const auto fcl_model = fcl.make_model(pairs, initial_geometry(scene));
  const auto ours_query = ours_model->new_query();
  const auto fcl_query = fcl_model->new_query();
  // FCL's bound below this is its exact distance (minus its rounding slack).
  constexpr double kNear = 0.01;
  // Our bounded answers are exact; FCL's are exact up to its slack.
  constexpr double kAgreement = 1e-6;
  std::mt19937_64 rng(7);
  int proven = 0, clearly_close = 0;
  for (int k = 0; k < 60; ++k) {
    const Eigen::VectorXd q = random_configuration(*scene.robot, rng);
    ours_query->set_configuration(q);
    fcl_query->set_configuration(q);
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      const bool closer = ours_query->closer_than(i, s);
      const double d = fcl_query->lower_bound(i, s + kNear);
      if (closer) {
        ++proven;
        EXPECT_LT(d, s + kAgreement) << "configuration " << k << " pair " << i;
      }
      if (d < s - kAgreement) {
        ++clearly_close;
        EXPECT_TRUE(closer) << "configuration " << k << " pair " << i << " FCL " << d;
      }
    }
  }
  // Random arm configurations in this scene hit the board and the arm itself often.
  EXPECT_GT(clearly_close, 20);
  EXPECT_GE(proven, clearly_close);
}

TEST(PairHint, SameVerdictsAndWorkAsTheFullCheckWithFewerPairQueries) {
  const testing::StaticCertifierScene setup(dexterity_board());
  const Scene& scene = setup.scene;
  const EdgeCertifier& certifier = setup.static_certifier.certifier();
  const auto hinted = setup.static_certifier.model().new_query();
  const auto plain = setup.static_certifier.model().new_query();
  PairHint hint;
  CertifierStats with_hint, without;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> jitter(0.0, 0.02);
  const Eigen::VectorXd step = Eigen::VectorXd::Constant(scene.robot->dof(), 0.1);
  int invalid = 0, valid = 0, eta_differs = 0;
  // η of the hinted and the plain check may differ only by rounding.
  constexpr double kSameBound = 1e-12;
  std::vector<double> eta_hinted, eta_plain;
  // Clusters of nearby configurations, as tree steps into one obstacle produce them.
  for (int cluster = 0; cluster < 30; ++cluster) {
    const Eigen::VectorXd centre = random_configuration(*scene.robot, rng);
    for (int k = 0; k < 6; ++k) {
      Eigen::VectorXd q = centre;
      for (int j = 0; j < q.size(); ++j) q[j] += k == 0 ? 0.0 : jitter(rng);
      hinted->reset_warm_start();
      plain->reset_warm_start();
      const bool a = check_with_hint(
          certifier, *hinted, q, hint, eta_hinted, with_hint, [&](std::vector<double>& eta) {
            return certifier.clearance_for_motion(*hinted, q, step, eta, with_hint);
          });
      const bool b = certifier.clearance_for_motion(*plain, q, step, eta_plain, without);
      ASSERT_EQ(a, b) << "cluster " << cluster << " member " << k;
      if (b) {
        ++valid;
        ASSERT_EQ(eta_hinted.size(), eta_plain.size());
        // With warm starts reset per configuration the hint's probes must leave the full
        // check's bounds untouched: the same η as without a hint.
        bool differs = false;
        for (std::size_t p = 0; p < eta_plain.size(); ++p) {
          EXPECT_GT(eta_hinted[p], certifier.safety_distance());
          differs = differs || std::abs(eta_hinted[p] - eta_plain[p]) > kSameBound;
          EXPECT_NEAR(eta_hinted[p], eta_plain[p], kSameBound)
              << "cluster " << cluster << " member " << k << " pair " << p;
        }
        if (differs) ++eta_differs;
      } else {
        ++invalid;
      }
      // Exactly one configuration evaluation per check either way (work budgets unchanged).
      ASSERT_EQ(with_hint.configurations, without.configurations);
    }
  }
  EXPECT_GT(invalid, 30);
  EXPECT_GT(valid, 5);
  EXPECT_EQ(eta_differs, 0) << "of " << valid << " valid configurations";
  // The hint must actually have rejected configurations early.
  EXPECT_LT(with_hint.pair_queries, without.pair_queries);
}

}  // namespace
}  // namespace attache::motion
