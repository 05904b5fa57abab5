#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>

#include "core/kinematics.h"
#include "core/robot_model.h"

// Counts heap allocations so the test can prove the hot path allocation-free.
namespace {
std::atomic<long> g_allocations{0};
}
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  return operator new(n);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
// The nothrow forms too (std::stable_sort's temporary buffer uses them): otherwise ASan's own
// nothrow new allocates and the replaced delete above frees, an alloc-dealloc mismatch.
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  ++g_allocations;
  return std::malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t& tag) noexcept {
  return operator new(n, tag);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}

namespace attache {
namespace {

constexpr double kPi = 3.14159265358979323846;
const std::string kRobotUrdf =
    std::string(ATTACHE_SOURCE_DIR) + "/resources/robot/attache_arm.urdf";

// Hand-computed layout of the bundled robot (base frame at the floor, x forward, z up):
constexpr double kArmX = 0.20;       // arm mounted 0.2 m in front of the base centre
constexpr double kShoulderZ = 0.80;  // base 0.40 + pedestal 0.06 + iiwa 0.34
constexpr double kUpperArm = 0.40, kForearm = 0.40;
constexpr double kWristToTool = 0.126 + 0.125;  // J6 -> flange (iiwa) + flange -> tool0 (gripper)

class BundledRobotFk : public ::testing::Test {
 protected:
  void SetUp() override {
    robot_ = RobotModel::from_urdf_file(kRobotUrdf);
    tool_ = robot_->tool_link();
  }
  /// Tool pose for q given as {joint index, angle in degrees} pairs, all others 0.
  Isometry3 tool_pose(std::initializer_list<std::pair<int, double>> joints,
                      const Isometry3& X_WR = Isometry3::Identity()) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(robot_->dof());
    for (auto [i, deg] : joints) q[i] = deg * kPi / 180.0;
    KinematicsData data(*robot_);
    forward_kinematics(*robot_, X_WR, q, data);
    return data.X_WL[tool_];
  }
  std::shared_ptr<const RobotModel> robot_;
  int tool_ = -1;
};

void expect_pose(const Isometry3& X, const Vec3& p, const Eigen::Matrix3d& R) {
  EXPECT_TRUE(X.translation().isApprox(p, 1e-9))
      << X.translation().transpose() << " vs " << p.transpose();
  EXPECT_TRUE(X.linear().isApprox(R, 1e-9)) << X.linear() << "\nvs\n" << R;
}

Eigen::Matrix3d rot(const Vec3& axis, double deg) {
  return Eigen::AngleAxisd(deg * kPi / 180.0, axis.normalized()).toRotationMatrix();
}

TEST_F(BundledRobotFk, ZeroConfigurationIsStraightUp) {
  const double top = kShoulderZ + kUpperArm + kForearm + kWristToTool;
  expect_pose(tool_pose({}), Vec3(kArmX, 0, top), Eigen::Matrix3d::Identity());
  KinematicsData data(*robot_);
  forward_kinematics(*robot_, Isometry3::Identity(), Eigen::VectorXd::Zero(7), data);
  EXPECT_NEAR(data.X_WL[robot_->link_index("link_2")].translation().z(), kShoulderZ, 1e-12);
  EXPECT_NEAR(data.X_WL[robot_->link_index("link_4")].translation().z(), kShoulderZ + kUpperArm,
              1e-12);
  EXPECT_NEAR(data.X_WL[robot_->link_index("link_6")].translation().z(),
              kShoulderZ + kUpperArm + kForearm, 1e-12);
}

TEST_F(BundledRobotFk, SingleJointsAtNinetyDegrees) {
  const double reach = kUpperArm + kForearm + kWristToTool;
  // Shoulder (+y): +90 swings the arm forward (+x) at shoulder height.
  expect_pose(tool_pose({{1, 90}}), Vec3(kArmX + reach, 0, kShoulderZ), rot(Vec3::UnitY(), 90));
  expect_pose(tool_pose({{1, -90}}), Vec3(kArmX - reach, 0, kShoulderZ), rot(Vec3::UnitY(), -90));
  // Elbow axis is -y: +90 bends the forearm backwards (-x).
  const double elbow_z = kShoulderZ + kUpperArm;
  expect_pose(tool_pose({{3, 90}}), Vec3(kArmX - kForearm - kWristToTool, 0, elbow_z),
              rot(-Vec3::UnitY(), 90));
  expect_pose(tool_pose({{3, -90}}), Vec3(kArmX + kForearm + kWristToTool, 0, elbow_z),
              rot(-Vec3::UnitY(), -90));
  // Wrist (+y).
  const double wrist_z = elbow_z + kForearm;
  expect_pose(tool_pose({{5, 90}}), Vec3(kArmX + kWristToTool, 0, wrist_z), rot(Vec3::UnitY(), 90));
  // z joints only turn the tool about the vertical.
  const double top = wrist_z + kWristToTool;
  for (int j : {0, 2, 4, 6})
    expect_pose(tool_pose({{j, 90}}), Vec3(kArmX, 0, top), rot(Vec3::UnitZ(), 90));
  expect_pose(tool_pose({{0, -170}, {6, 175}}), Vec3(kArmX, 0, top), rot(Vec3::UnitZ(), 5));
}

TEST_F(BundledRobotFk, CombinedJointsAndBasePose) {
  const double reach = kUpperArm + kForearm + kWristToTool;
  // Base turn 90 then shoulder 90: arm along +y.
  expect_pose(tool_pose({{0, 90}, {1, 90}}), Vec3(kArmX, reach, kShoulderZ),
              rot(Vec3::UnitZ(), 90) * rot(Vec3::UnitY(), 90));
  // Shoulder 90 and elbow -90 (more forward): upper arm forward, forearm down.
  expect_pose(tool_pose({{1, 90}, {3, -90}}),
              Vec3(kArmX + kUpperArm, 0, kShoulderZ - kForearm - kWristToTool),
              rot(Vec3::UnitY(), 180));
  // A moved base moves everything rigidly.
  Isometry3 X_WR = Isometry3::Identity();
  X_WR.translation() = Vec3(1, 2, 0);
  X_WR.linear() = rot(Vec3::UnitZ(), -90);
  const Isometry3 X = tool_pose({{1, 90}}, X_WR);
  expect_pose(X, Vec3(1, 2 - kArmX - reach, kShoulderZ), X_WR.linear() * rot(Vec3::UnitY(), 90));
}

/// Finite-difference check of the geometric Jacobian at random configurations.
void check_jacobian(const RobotModel& robot, int link, const Vec3& p_LQ, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  KinematicsData data(robot), probe(robot);
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, robot.dof());
  Isometry3 X_WR = Isometry3::Identity();
  X_WR.translation() = Vec3(0.3, -0.2, 0.1);
  X_WR.linear() = rot(Vec3(1, 1, 0), 30);
  constexpr double h = 1e-6;
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q(robot.dof());
    for (int i = 0; i < robot.dof(); ++i)
      q[i] = std::uniform_real_distribution<double>(robot.lower_limits()[i],
                                                    robot.upper_limits()[i])(rng);
    forward_kinematics(robot, X_WR, q, data);
    link_jacobian(robot, data, link, p_LQ, J);
    for (int i = 0; i < robot.dof(); ++i) {
      Eigen::VectorXd qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      forward_kinematics(robot, X_WR, qp, probe);
      const Isometry3 Xp = probe.X_WL[link];
      forward_kinematics(robot, X_WR, qm, probe);
      const Isometry3 Xm = probe.X_WL[link];
      const Vec3 v = (Xp * p_LQ - Xm * p_LQ) / (2 * h);
      const Eigen::AngleAxisd dR(Xp.linear() * Xm.linear().transpose());
      const Vec3 w = dR.angle() * dR.axis() / (2 * h);
      EXPECT_TRUE(J.col(i).head<3>().isApprox(v, 1e-6) || (J.col(i).head<3>() - v).norm() < 1e-8)
          << "linear, joint " << i << ": " << J.col(i).head<3>().transpose() << " vs "
          << v.transpose();
      EXPECT_LT((J.col(i).tail<3>() - w).norm(), 1e-8)
          << "angular, joint " << i << ": " << J.col(i).tail<3>().transpose() << " vs "
          << w.transpose();
    }
  }
}

TEST_F(BundledRobotFk, JacobianMatchesFiniteDifferences) {
  check_jacobian(*robot_, tool_, Vec3::Zero(), 1);
  check_jacobian(*robot_, tool_, Vec3(0.02, -0.03, 0.05), 2);
  check_jacobian(*robot_, robot_->link_index("link_4"), Vec3(0.1, 0, 0.1), 3);
  check_jacobian(*robot_, robot_->link_index("gripper_finger_left"), Vec3(0, 0.01, 0.06), 4);
}

TEST_F(BundledRobotFk, JacobianColumnsBeyondTheLinkAreZero) {
  KinematicsData data(*robot_);
  Eigen::VectorXd q = Eigen::VectorXd::Constant(7, 0.3);
  forward_kinematics(*robot_, Isometry3::Identity(), q, data);
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, 7);
  link_jacobian(*robot_, data, robot_->link_index("link_3"), Vec3(0, 0, 0.1), J);
  EXPECT_GT(J.leftCols(3).norm(), 0.1);
  EXPECT_EQ(J.rightCols(4).norm(), 0.0);
  link_jacobian(*robot_, data, 0, Vec3(0, 0, 0.1), J);
  EXPECT_EQ(J.norm(), 0.0);
}

TEST_F(BundledRobotFk, HotPathDoesNotAllocate) {
  const long at_start = g_allocations.load();
  KinematicsData data(*robot_);
  Eigen::VectorXd q = Eigen::VectorXd::Constant(7, 0.2);
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, 7);
  const long before = g_allocations.load();
  ASSERT_GT(before, at_start) << "the allocation counter is not live";
  for (int i = 0; i < 100; ++i) {
    q[i % 7] += 0.01;
    forward_kinematics(*robot_, Isometry3::Identity(), q, data);
    link_jacobian(*robot_, data, tool_, Vec3(0, 0, 0.01), J);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
}

// A tree with a prismatic joint and a side branch.
const char* kTreeRobot = R"(<robot name="tree">
  <link name="base"/><link name="arm"/><link name="slider"/><link name="side"/>
  <joint name="spin" type="revolute"><parent link="base"/><child link="arm"/>
    <origin xyz="0 0 0.1" rpy="0.3 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" velocity="1" effort="1"/></joint>
  <joint name="side_spin" type="revolute"><parent link="base"/><child link="side"/>
    <origin xyz="0.3 0 0"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
  <joint name="slide" type="prismatic"><parent link="arm"/><child link="slider"/>
    <origin xyz="0 0 0.5" rpy="0 0.4 0.2"/><axis xyz="1 1 0"/>
    <limit lower="-0.1" upper="0.2" velocity="0.5" effort="10"/></joint>
</robot>)";

TEST(TreeFk, PrismaticAndBranches) {
  const auto robot = RobotModel::from_urdf_string(kTreeRobot, "", "tree.urdf", "slider");
  ASSERT_EQ(robot->dof(), 3);
  KinematicsData data(*robot);
  Eigen::VectorXd q(3);
  q << 0.0, 0.5, 0.1;  // spin, side_spin, slide (file order)
  forward_kinematics(*robot, Isometry3::Identity(), q, data);
  const int slider = robot->link_index("slider");
  // Hand-computed: base -> (0,0,0.1) rolled 0.3 -> (0,0,0.5) in that frame, then slide 0.1 along
  // the normalised (1,1,0) axis expressed after rpy (0, 0.4, 0.2).
  const Eigen::Matrix3d R1 = rot(Vec3::UnitX(), 0.3 * 180 / kPi);
  const Eigen::Matrix3d R2 =
      rot(Vec3::UnitZ(), 0.2 * 180 / kPi) * rot(Vec3::UnitY(), 0.4 * 180 / kPi);
  const Vec3 expected =
      Vec3(0, 0, 0.1) + R1 * (Vec3(0, 0, 0.5) + R2 * Vec3(1, 1, 0).normalized() * 0.1);
  EXPECT_TRUE(data.X_WL[slider].translation().isApprox(expected, 1e-12));
  EXPECT_TRUE(data.X_WL[slider].linear().isApprox(R1 * R2, 1e-12));
  check_jacobian(*robot, slider, Vec3(0.05, 0, 0), 5);
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, 3);
  link_jacobian(*robot, data, slider, Vec3::Zero(), J);
  EXPECT_EQ(J.col(1).norm(), 0.0);            // the side branch does not move the slider
  EXPECT_EQ(J.col(2).tail<3>().norm(), 0.0);  // prismatic: no rotation
  EXPECT_NEAR(J.col(2).head<3>().norm(), 1.0, 1e-12);
}

}  // namespace
}  // namespace attache
