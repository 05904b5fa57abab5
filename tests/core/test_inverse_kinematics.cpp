#include <gtest/gtest.h>

#include <chrono>
#include <random>

#include "core/inverse_kinematics.h"
#include "core/kinematics.h"

namespace attache {
namespace {

const std::string kRobotUrdf =
    std::string(ATTACHE_SOURCE_DIR) + "/resources/robot/attache_arm.urdf";

/// The accuracy issue 2 asks for.
constexpr double kPositionTolerance = 1e-6;     // [m]
constexpr double kOrientationTolerance = 1e-6;  // [rad]

class IkTest : public ::testing::Test {
 protected:
  void SetUp() override { robot_ = RobotModel::from_urdf_file(kRobotUrdf); }

  Eigen::VectorXd random_q(std::mt19937_64& rng) const {
    Eigen::VectorXd q(robot_->dof());
    for (int i = 0; i < robot_->dof(); ++i)
      q[i] = std::uniform_real_distribution<double>(robot_->lower_limits()[i],
                                                    robot_->upper_limits()[i])(rng);
    return q;
  }
  Isometry3 fk(const Eigen::VectorXd& q, const Isometry3& X_WR = Isometry3::Identity(),
               const Isometry3& X_LT = Isometry3::Identity()) const {
    KinematicsData data(*robot_);
    forward_kinematics(*robot_, X_WR, q, data);
    return data.X_WL[robot_->tool_link()] * X_LT;
  }
  /// True iff q is within limits and reaches X_WT to the required accuracy.
  ::testing::AssertionResult reaches(const Eigen::VectorXd& q, const Isometry3& X_WT,
                                     const Isometry3& X_WR = Isometry3::Identity(),
                                     const Isometry3& X_LT = Isometry3::Identity()) const {
    if (!robot_->within_limits(q)) return ::testing::AssertionFailure() << "outside limits";
    const Isometry3 X = fk(q, X_WR, X_LT);
    const double dp = (X.translation() - X_WT.translation()).norm();
    const double dr = Eigen::AngleAxisd(X.linear().transpose() * X_WT.linear()).angle();
    if (dp < kPositionTolerance && dr < kOrientationTolerance) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "position error " << dp << " m, orientation " << dr;
  }

  std::shared_ptr<const RobotModel> robot_;
};

TEST_F(IkTest, SolvesThousandRandomReachablePoses) {
  constexpr int kPoses = 1000;
  constexpr double kRequiredRate = 0.99;
  std::mt19937_64 rng(20240601);
  int solved = 0;
  double seconds = 0;
  for (int k = 0; k < kPoses; ++k) {
    const Eigen::VectorXd q_true = random_q(rng);
    const Eigen::VectorXd q_seed = random_q(rng);  // unrelated seed: the hard case
    const Isometry3 X_WT = fk(q_true);
    IkOptions options;
    options.seed = static_cast<std::uint64_t>(k);
    const auto start = std::chrono::steady_clock::now();
    const auto solutions = solve_ik(*robot_, Isometry3::Identity(), X_WT, q_seed, options);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!solutions.empty() && reaches(solutions.front(), X_WT)) ++solved;
  }
  // Informational only: timing targets are checked by the benchmark, not by unit tests.
  std::printf("IK: %d/%d solved, %.3f ms per solve\n", solved, kPoses, 1e3 * seconds / kPoses);
  RecordProperty("ik_success_rate", std::to_string(static_cast<double>(solved) / kPoses));
  EXPECT_GE(solved, static_cast<int>(kRequiredRate * kPoses));
}

TEST_F(IkTest, SeedNearASolutionStaysNearIt) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.02);
  for (int k = 0; k < 50; ++k) {
    Eigen::VectorXd q_true = random_q(rng);
    // Keep a margin to the limits so the perturbed seed stays inside them.
    q_true = q_true.array().max(robot_->lower_limits().array() + 0.1).matrix();
    q_true = q_true.array().min(robot_->upper_limits().array() - 0.1).matrix();
    Eigen::VectorXd seed = q_true;
    for (int i = 0; i < seed.size(); ++i) seed[i] += noise(rng);
    const auto solutions = solve_ik(*robot_, Isometry3::Identity(), fk(q_true), seed);
    ASSERT_FALSE(solutions.empty());
    EXPECT_TRUE(reaches(solutions[0], fk(q_true)));
    EXPECT_LT((solutions[0] - seed).norm(), 0.3) << "wandered off to another branch";
  }
  // The seed itself solving the target comes back unchanged (up to the tolerance).
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(7, 0.4);
  const auto exact = solve_ik(*robot_, Isometry3::Identity(), fk(q), q);
  ASSERT_EQ(exact.size(), 1u);
  EXPECT_LT((exact[0] - q).norm(), 1e-9);
}

TEST_F(IkTest, SeveralDistinctSolutionsNearestToSeedFirst) {
  std::mt19937_64 rng(11);
  for (int k = 0; k < 20; ++k) {
    const Isometry3 X_WT = fk(random_q(rng));
    const Eigen::VectorXd seed = random_q(rng);
    IkOptions options;
    options.max_solutions = 6;
    options.seed = 100 + k;
    const auto solutions = solve_ik(*robot_, Isometry3::Identity(), X_WT, seed, options);
    // A redundant 7-DOF arm has a self-motion manifold: several solutions are always there.
    ASSERT_GE(solutions.size(), 2u);
    EXPECT_LE(solutions.size(), 6u);
    for (std::size_t i = 0; i < solutions.size(); ++i) {
      EXPECT_TRUE(reaches(solutions[i], X_WT)) << i;
      for (std::size_t j = 0; j < i; ++j)
        EXPECT_GE((solutions[i] - solutions[j]).lpNorm<Eigen::Infinity>(),
                  options.distinct_threshold);
      if (i > 0) EXPECT_LE((solutions[i - 1] - seed).norm(), (solutions[i] - seed).norm());
    }
  }
}

TEST_F(IkTest, DeterministicForAGivenSeed) {
  std::mt19937_64 rng(3);
  const Isometry3 X_WT = fk(random_q(rng));
  const Eigen::VectorXd seed = random_q(rng);
  IkOptions options;
  options.max_solutions = 3;
  options.seed = 42;
  const auto a = solve_ik(*robot_, Isometry3::Identity(), X_WT, seed, options);
  const auto b = solve_ik(*robot_, Isometry3::Identity(), X_WT, seed, options);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]);
}

TEST_F(IkTest, BasePoseAndToolOffset) {
  std::mt19937_64 rng(5);
  Isometry3 X_WR = Isometry3::Identity();
  X_WR.translation() = Vec3(2.0, -1.0, 0.0);
  X_WR.linear() = Eigen::AngleAxisd(2.0, Vec3::UnitZ()).toRotationMatrix();
  Isometry3 X_LT = Isometry3::Identity();
  X_LT.translation() = Vec3(0.0, 0.0, 0.05);
  X_LT.linear() = Eigen::AngleAxisd(0.5, Vec3::UnitX()).toRotationMatrix();
  for (int k = 0; k < 20; ++k) {
    const Isometry3 X_WT = fk(random_q(rng), X_WR, X_LT);
    IkOptions options;
    options.seed = k;
    const auto solutions = solve_ik(*robot_, X_WR, X_WT, random_q(rng), options, X_LT);
    ASSERT_FALSE(solutions.empty());
    EXPECT_TRUE(reaches(solutions[0], X_WT, X_WR, X_LT));
  }
}

TEST_F(IkTest, UnreachableTargetsGiveNoSolution) {
  const Eigen::VectorXd seed = Eigen::VectorXd::Zero(7);
  Isometry3 far = Isometry3::Identity();
  far.translation() = Vec3(3.0, 0.0, 0.8);  // beyond the 1.05 m reach
  IkOptions options;
  options.max_attempts = 16;
  EXPECT_TRUE(solve_ik(*robot_, Isometry3::Identity(), far, seed, options).empty());
  // Inside the reach sphere but only reachable with the shoulder beyond its 120 degree limit:
  // straight down below the shoulder, pointing up.
  Isometry3 behind = Isometry3::Identity();
  behind.translation() = Vec3(0.2, 0.0, 0.05);
  behind.linear() = Eigen::AngleAxisd(3.14159265358979323846, Vec3::UnitX()).toRotationMatrix();
  for (const auto& q : solve_ik(*robot_, Isometry3::Identity(), behind, seed, options))
    EXPECT_TRUE(reaches(q, behind)) << "a returned solution must be a real one";
}

TEST_F(IkTest, StopIsPolledBeforeEachAttemptAndKeepsWhatWasFound) {
  // The "behind the shoulder" pose of the test above: every attempt runs, none succeeds.
  const Eigen::VectorXd seed = Eigen::VectorXd::Zero(7);
  Isometry3 behind = Isometry3::Identity();
  behind.translation() = Vec3(0.2, 0.0, 0.05);
  behind.linear() = Eigen::AngleAxisd(3.14159265358979323846, Vec3::UnitX()).toRotationMatrix();
  constexpr int kAttemptsBeforeStop = 3;
  IkOptions options;
  options.max_attempts = 16;
  options.max_solutions = options.max_attempts;  // never ends early by finding enough
  int polls = 0;
  options.stop = [&polls] { return ++polls > kAttemptsBeforeStop; };
  for (const auto& q : solve_ik(*robot_, Isometry3::Identity(), behind, seed, options))
    EXPECT_TRUE(reaches(q, behind));
  EXPECT_EQ(polls, kAttemptsBeforeStop + 1) << "polled once per attempt, none after the stop";

  // A stop that never fires changes nothing (same solutions, same order).
  std::mt19937_64 rng(17);
  const Isometry3 X_WT = fk(random_q(rng));
  const Eigen::VectorXd start = random_q(rng);
  IkOptions plain;
  plain.max_solutions = 3;
  plain.seed = 5;
  const auto reference = solve_ik(*robot_, Isometry3::Identity(), X_WT, start, plain);
  ASSERT_FALSE(reference.empty());
  IkOptions never = plain;
  never.stop = [] { return false; };
  EXPECT_EQ(solve_ik(*robot_, Isometry3::Identity(), X_WT, start, never), reference);
}

const char* kTreeRobot = R"(<robot name="tree">
  <link name="base"/><link name="l1"/><link name="l2"/><link name="l3"/><link name="tip"/>
  <link name="side"/>
  <joint name="side_spin" type="revolute"><parent link="base"/><child link="side"/>
    <axis xyz="0 1 0"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" velocity="1" effort="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" velocity="1" effort="1"/></joint>
  <joint name="j3" type="prismatic"><parent link="l2"/><child link="l3"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 0 1"/><limit lower="0" upper="0.3" velocity="1" effort="1"/></joint>
  <joint name="tip_mount" type="fixed"><parent link="l3"/><child link="tip"/><origin xyz="0.1 0 0"/></joint>
</robot>)";

TEST(IkTree, OnlyTheToolChainMovesAndPositionOnlyTargetsOfLowDofArmsFail) {
  const auto robot = RobotModel::from_urdf_string(kTreeRobot, "", "tree.urdf", "tip");
  ASSERT_EQ(robot->dof(), 4);
  Eigen::VectorXd q_true(4);
  q_true << 0.0, 0.7, -0.4, 0.12;  // side_spin, j1, j2, j3
  KinematicsData data(*robot);
  forward_kinematics(*robot, Isometry3::Identity(), q_true, data);
  const Isometry3 X_WT = data.X_WL[robot->tool_link()];
  Eigen::VectorXd seed(4);
  seed << 0.9, 0.0, 0.1, 0.0;
  const auto solutions = solve_ik(*robot, Isometry3::Identity(), X_WT, seed);
  ASSERT_FALSE(solutions.empty());
  EXPECT_EQ(solutions[0][0], 0.9);  // side branch kept from the seed
  forward_kinematics(*robot, Isometry3::Identity(), solutions[0], data);
  EXPECT_TRUE(data.X_WL[robot->tool_link()].isApprox(X_WT, 1e-8));
  // A 3-DOF chain cannot reach an arbitrary 6-D pose.
  Isometry3 twisted = X_WT;
  twisted.linear() = Eigen::AngleAxisd(0.5, Vec3::UnitX()).toRotationMatrix();
  EXPECT_TRUE(solve_ik(*robot, Isometry3::Identity(), twisted, seed).empty());
}

}  // namespace
}  // namespace attache
