#include "planner/motion/cartesian_path.h"

#include <algorithm>
#include <cmath>

#include "core/inverse_kinematics.h"
#include "core/kinematics.h"

namespace attache::motion {

Isometry3 tool_pose(const RobotModel& robot, const Isometry3& X_WR, const Eigen::VectorXd& q) {
  KinematicsData data(robot);
  forward_kinematics(robot, X_WR, q, data);
  return data.X_WL[robot.tool_link()];
}

std::optional<std::vector<Eigen::VectorXd>> cartesian_path(const RobotModel& robot,
                                                           const Isometry3& X_WR,
                                                           const Eigen::VectorXd& q_from,
                                                           const Isometry3& X_WG_to,
                                                           const CartesianPathOptions& options) {
  const Isometry3 X_WG_from = tool_pose(robot, X_WR, q_from);
  const Eigen::Quaterniond r_from(X_WG_from.linear()), r_to(X_WG_to.linear());
  const double distance = (X_WG_to.translation() - X_WG_from.translation()).norm();
  const double angle = r_from.angularDistance(r_to);
  const int steps = std::max(1, static_cast<int>(std::ceil(std::max(
                                    distance / options.step, angle / options.max_rotation_step))));
  IkOptions ik;
  ik.max_attempts = 1;  // no random restarts: stay on the branch of the previous waypoint
  ik.max_solutions = 1;
  ik.position_tolerance = options.position_tolerance;
  ik.orientation_tolerance = options.orientation_tolerance;

  std::vector<Eigen::VectorXd> path{q_from};
  for (int k = 1; k <= steps; ++k) {
    const double f = static_cast<double>(k) / steps;
    Isometry3 X_WG = Isometry3::Identity();
    X_WG.linear() = r_from.slerp(f, r_to).toRotationMatrix();
    X_WG.translation() = (1 - f) * X_WG_from.translation() + f * X_WG_to.translation();
    const auto solutions = solve_ik(robot, X_WR, X_WG, path.back(), ik);
    if (solutions.empty()) return std::nullopt;
    if ((solutions.front() - path.back()).lpNorm<Eigen::Infinity>() > options.max_joint_step) {
      return std::nullopt;
    }
    path.push_back(solutions.front());
  }
  return path;
}

}  // namespace attache::motion
