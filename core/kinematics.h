#pragma once
// Forward kinematics and Jacobians (Model/Data split: RobotModel is shared, KinematicsData is
// per-thread scratch that is allocated once and reused).

#include <Eigen/Core>
#include <vector>

#include "core/robot_model.h"

namespace attache {

/// Per-thread results of forward kinematics. Create one per thread from the model.
struct KinematicsData {
  explicit KinematicsData(const RobotModel& model);
  /// X_WL[i]: pose of link i in world, valid after forward_kinematics().
  std::vector<Isometry3> X_WL;
};

/// Computes every link pose for configuration q with the robot root at X_WR.
/// Preconditions: q.size() == model.dof(), data made from `model`. Allocation-free.
void forward_kinematics(const RobotModel& model, const Isometry3& X_WR, const Eigen::VectorXd& q,
                        KinematicsData& data);

/// Geometric Jacobian (rows: linear velocity of point p_LQ fixed in `link`, then angular velocity,
/// both in world) at the configuration last passed to forward_kinematics(data).
/// Output is 6 x dof; columns of joints not on the root→link chain are zero. Allocation-free when
/// J is pre-sized.
void link_jacobian(const RobotModel& model, const KinematicsData& data, int link, const Vec3& p_LQ,
                   Eigen::Matrix<double, 6, Eigen::Dynamic>& J);

}  // namespace attache
