// Time parameterisation: the trajectory starts and ends at rest on the path's ends, passes
// through every waypoint, follows the straight segments exactly, and no joint exceeds its
// velocity limit (checked by finite differences of position(), not just by the class's own
// max_velocity_ratio()).

#include <gtest/gtest.h>

#include <random>

#include "planner/motion/trajectory.h"

namespace attache::motion {
namespace {

constexpr double kDt = 1e-3;
constexpr double kTolerance = 1e-6;

TimingLimits limits3() {
  Eigen::VectorXd v(3);
  v << 1.0, 0.5, 2.0;
  return timing_limits(v, 1.0, 2.0);
}

std::vector<Eigen::VectorXd> random_path(std::mt19937_64& rng, int n) {
  std::vector<Eigen::VectorXd> path;
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd q(3);
    for (int j = 0; j < 3; ++j) q[j] = std::uniform_real_distribution<double>(-2, 2)(rng);
    path.push_back(q);
  }
  return path;
}

TEST(Trajectory, RespectsVelocityLimitsByFiniteDifferences) {
  std::mt19937_64 rng(11);
  const TimingLimits limits = limits3();
  for (int trial = 0; trial < 20; ++trial) {
    const auto path = random_path(rng, 2 + trial % 5);
    const Trajectory traj = Trajectory::from_path(path, limits);
    ASSERT_FALSE(traj.empty());
    EXPECT_LE(traj.max_velocity_ratio(limits.velocity), 1 + kTolerance);
    for (double t = 0; t + kDt <= traj.duration(); t += kDt) {
      const Eigen::VectorXd v = (traj.position(t + kDt) - traj.position(t)) / kDt;
      for (int j = 0; j < 3; ++j) ASSERT_LE(std::abs(v[j]), limits.velocity[j] * (1 + 1e-3));
    }
  }
}

TEST(Trajectory, PassesThroughWaypointsAtRestAndStaysOnSegments) {
  std::mt19937_64 rng(13);
  const auto path = random_path(rng, 4);
  const Trajectory traj = Trajectory::from_path(path, limits3());
  ASSERT_EQ(traj.waypoints().size(), path.size());
  for (std::size_t i = 0; i < path.size(); ++i) {
    EXPECT_LE((traj.waypoints()[i].q - path[i]).norm(), kTolerance);
    EXPECT_LE((traj.position(traj.waypoints()[i].t) - path[i]).norm(), kTolerance);
    EXPECT_LE(traj.velocity(traj.waypoints()[i].t).norm(), kTolerance);  // rest-to-rest
  }
  // Between waypoints the configuration lies on the straight segment.
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double t0 = traj.waypoints()[i].t, t1 = traj.waypoints()[i + 1].t;
    const Eigen::VectorXd d = path[i + 1] - path[i];
    const Eigen::VectorXd q = traj.position(0.37 * t0 + 0.63 * t1) - path[i];
    const double s = q.dot(d) / d.squaredNorm();
    EXPECT_GT(s, 0);
    EXPECT_LT(s, 1);
    EXPECT_LE((q - s * d).norm(), kTolerance);
  }
  EXPECT_NEAR(traj.length(),
              (path[1] - path[0]).norm() + (path[2] - path[1]).norm() + (path[3] - path[2]).norm(),
              kTolerance);
}

TEST(Trajectory, SegmentTimeIsAtLeastTheSlowestJointAtFullSpeed) {
  std::vector<Eigen::VectorXd> path(2, Eigen::VectorXd::Zero(3));
  path[1] << 1.0, 1.0, 1.0;  // joint 1 (0.5 rad/s) dominates: >= 2 s
  const Trajectory traj = Trajectory::from_path(path, limits3());
  EXPECT_GE(traj.duration(), 2.0 - kTolerance);
  EXPECT_LE(traj.duration(), 2.0 + 0.5 / (2 * 0.5) + kTolerance);  // + one accel/decel ramp
}

TEST(Trajectory, DropsZeroLengthSegmentsAndHandlesASinglePoint) {
  std::vector<Eigen::VectorXd> path(3, Eigen::VectorXd::Zero(3));
  path[2] << 0.1, 0, 0;
  const Trajectory traj = Trajectory::from_path(path, limits3());
  EXPECT_EQ(traj.waypoints().size(), 2u);
  const Trajectory point = Trajectory::from_path({path[0]}, limits3());
  EXPECT_EQ(point.waypoints().size(), 1u);
  EXPECT_EQ(point.duration(), 0.0);
}

}  // namespace
}  // namespace attache::motion
