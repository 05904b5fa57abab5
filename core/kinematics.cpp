#include "core/kinematics.h"

#include <cassert>

namespace attache {

KinematicsData::KinematicsData(const RobotModel& model)
    : X_WL(model.links().size(), Isometry3::Identity()) {}

namespace {

/// Pose of the child link C in the joint frame J for joint coordinate `q`.
Isometry3 joint_motion(const Joint& joint, double q) {
  Isometry3 X_JC = Isometry3::Identity();
  switch (joint.type) {
    case JointType::Revolute:
      X_JC.linear() = Eigen::AngleAxisd(q, joint.axis_J).toRotationMatrix();
      break;
    case JointType::Prismatic:
      X_JC.translation() = q * joint.axis_J;
      break;
    case JointType::Fixed:
      break;
  }
  return X_JC;
}

}  // namespace

void forward_kinematics(const RobotModel& model, const Isometry3& X_WR, const Eigen::VectorXd& q,
                        KinematicsData& data) {
  assert(q.size() == model.dof());
  assert(data.X_WL.size() == model.links().size());
  const std::vector<Link>& links = model.links();
  const std::vector<Joint>& joints = model.joints();
  data.X_WL[0] = X_WR;
  // Links are stored parents first, so one forward sweep sees every parent pose before its child.
  for (std::size_t l = 1; l < links.size(); ++l) {
    const Joint& joint = joints[links[l].parent_joint];
    const Isometry3& X_WP = data.X_WL[joint.parent_link];
    if (joint.type == JointType::Fixed)
      data.X_WL[l] = X_WP * joint.X_PJ;
    else
      data.X_WL[l] = X_WP * joint.X_PJ * joint_motion(joint, q[joint.q_index]);
  }
}

void link_jacobian(const RobotModel& model, const KinematicsData& data, int link, const Vec3& p_LQ,
                   Eigen::Matrix<double, 6, Eigen::Dynamic>& J) {
  assert(link >= 0 && link < static_cast<int>(model.links().size()));
  J.setZero(6, model.dof());
  const Vec3 p_WQ = data.X_WL[link] * p_LQ;
  const std::vector<Link>& links = model.links();
  const std::vector<Joint>& joints = model.joints();
  for (int l = link; links[l].parent_joint >= 0;) {
    const Joint& joint = joints[links[l].parent_joint];
    if (joint.type != JointType::Fixed) {
      // The child frame coincides with the joint frame J rotated about (or slid along) the axis,
      // so the axis has the same coordinates in both.
      const Isometry3& X_WC = data.X_WL[l];
      const Vec3 axis_W = X_WC.linear() * joint.axis_J;
      if (joint.type == JointType::Revolute) {
        J.col(joint.q_index).head<3>() = axis_W.cross(p_WQ - X_WC.translation());
        J.col(joint.q_index).tail<3>() = axis_W;
      } else {
        J.col(joint.q_index).head<3>() = axis_W;
      }
    }
    l = joint.parent_link;
  }
}

}  // namespace attache
