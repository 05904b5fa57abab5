#pragma once
// Straight tool motions (approach, lift, retreat) as joint-space waypoints: the tool frame moves
// along the straight line between two poses (orientation slerped), each waypoint solved by IK
// seeded with the previous one. The joint-space segments between waypoints are what the planner
// certifies and executes, so the tool's deviation from the ideal line between waypoints is
// covered by the certificate, not assumed away.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/robot_model.h"

namespace attache::motion {

struct CartesianPathOptions {
  double step = 0.01;              ///< max tool translation between waypoints [m]
  double max_rotation_step = 0.1;  ///< max tool rotation between waypoints [rad]
  /// Largest joint change allowed between consecutive waypoints [rad]; larger means the IK
  /// jumped branches or passed near a singularity, and the straight motion is rejected.
  double max_joint_step = 0.25;
  double position_tolerance = 1e-7;     ///< IK tolerance at each waypoint [m]
  double orientation_tolerance = 1e-6;  ///< [rad]
};

/// Tool pose (tool link frame) at q.
Isometry3 tool_pose(const RobotModel& robot, const Isometry3& X_WR, const Eigen::VectorXd& q);

/// Waypoints from q_from (first element, unchanged) to a configuration whose tool pose is
/// X_WG_to (last element). nullopt if IK fails or a joint jumps. Deterministic.
std::optional<std::vector<Eigen::VectorXd>> cartesian_path(
    const RobotModel& robot, const Isometry3& X_WR, const Eigen::VectorXd& q_from,
    const Isometry3& X_WG_to, const CartesianPathOptions& options = {});

}  // namespace attache::motion
