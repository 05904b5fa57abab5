// RecentKinematics (planner/motion/recent_kinematics.h): the memo must return exactly what
// forward_kinematics() computes, for repeated, interleaved and evicted configurations, never an
// entry of another owner (a different root pose at the same q), and per thread.

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <thread>
#include <vector>

#include "core/kinematics.h"
#include "core/scene_loader.h"
#include "planner/motion/recent_kinematics.h"

namespace attache::motion {
namespace {

Scene tables() {
  return load_scene(std::string(ATTACHE_SOURCE_DIR) + "/scenes/tables.yaml");
}

std::vector<Eigen::VectorXd> random_configurations(const RobotModel& robot, int n,
                                                   std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Eigen::VectorXd> qs;
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd q(robot.dof());
    for (int j = 0; j < robot.dof(); ++j) {
      q[j] = std::uniform_real_distribution<double>(robot.lower_limits()[j],
                                                    robot.upper_limits()[j])(rng);
    }
    qs.push_back(q);
  }
  return qs;
}

/// Asks the memo for configurations in an order that hits, misses and evicts entries, under two
/// owners with different root poses; every answer must be the link poses forward_kinematics()
/// gives, bit for bit. Returns the number of answers checked.
int check_against_forward_kinematics(const RobotModel& robot, std::uint64_t seed) {
  const std::uint64_t world = RecentKinematics::new_owner();
  const std::uint64_t identity = RecentKinematics::new_owner();
  Isometry3 X_WR = Isometry3::Identity();
  X_WR.translation() = Vec3(0.3, -0.2, 0.7);
  X_WR.linear() = Eigen::AngleAxisd(0.4, Vec3::UnitZ()).toRotationMatrix();
  const std::vector<Eigen::VectorXd> qs =
      random_configurations(robot, 3 * RecentKinematics::kEntries, seed);
  std::mt19937_64 rng(seed + 1);
  KinematicsData expected(robot);
  int checked = 0;
  for (int k = 0; k < 2000; ++k) {
    // Mostly among a few recent configurations, sometimes any of them (evictions).
    const std::size_t i = (rng() % 4 == 0) ? rng() % qs.size() : rng() % 4;
    const bool in_world = rng() % 2 == 0;
    const Isometry3& root = in_world ? X_WR : Isometry3::Identity();
    const KinematicsData& got =
        RecentKinematics::get(in_world ? world : identity, robot, root, qs[i]);
    forward_kinematics(robot, root, qs[i], expected);
    for (std::size_t l = 0; l < expected.X_WL.size(); ++l) {
      if (!(got.X_WL[l].matrix().array() == expected.X_WL[l].matrix().array()).all()) {
        ADD_FAILURE() << "configuration " << i << " link " << l << " differs";
        return checked;
      }
    }
    ++checked;
  }
  return checked;
}

TEST(RecentKinematics, IsForwardKinematicsBitForBitPerOwnerAndThread) {
  const Scene scene = tables();
  const RobotModel& robot = *scene.robot;
  EXPECT_EQ(check_against_forward_kinematics(robot, 3), 2000);
  // Each thread has its own entries; both ask for the same owners' configurations at once.
  int checked[2] = {0, 0};
  std::thread a([&] { checked[0] = check_against_forward_kinematics(robot, 5); });
  std::thread b([&] { checked[1] = check_against_forward_kinematics(robot, 5); });
  a.join();
  b.join();
  EXPECT_EQ(checked[0], 2000);
  EXPECT_EQ(checked[1], 2000);
}

TEST(RecentKinematics, OwnersAreNeverReused) {
  const std::uint64_t first = RecentKinematics::new_owner();
  const std::uint64_t second = RecentKinematics::new_owner();
  EXPECT_NE(first, 0u);
  EXPECT_GT(second, first);
}

}  // namespace
}  // namespace attache::motion
