#pragma once
// Kinematic tree and collision geometry of a robot, read from URDF (urdfdom stays in the .cpp).

#include <Eigen/Core>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/mesh.h"

namespace attache {

enum class JointType { Fixed, Revolute, Prismatic };

struct Joint {
  std::string name;
  JointType type = JointType::Fixed;
  int parent_link = -1;
  int child_link = -1;
  /// Pose of the joint frame J in the parent link frame P at q = 0 (URDF <origin>).
  Isometry3 X_PJ = Isometry3::Identity();
  /// Unit motion axis in J (revolute: rotation axis, prismatic: translation direction).
  Vec3 axis_J = Vec3::UnitZ();
  double lower = 0, upper = 0;  ///< position limits [rad or m]
  double velocity_limit = 0;    ///< [rad/s or m/s]; 0 = unlimited/unknown
  /// Index into the configuration vector q, or -1 for fixed joints.
  int q_index = -1;
};

struct Link {
  std::string name;
  /// Joint whose child this link is; -1 for the root.
  int parent_joint = -1;
  /// All collision elements of the link merged into one mesh, in the link frame L.
  TriangleMesh collision_L;
  /// All visual elements merged, in L, for display only; empty when the link has none.
  TriangleMesh visual_L;
  /// What a view draws: the visual mesh, or the collision mesh of a link without visuals.
  const TriangleMesh& display_L() const { return visual_L.empty() ? collision_L : visual_L; }
  /// Display colour (URDF material of the first visual, else grey), RGBA in [0,1].
  Eigen::Vector4f rgba = Eigen::Vector4f(0.7f, 0.7f, 0.7f, 1.0f);
};

/// Immutable robot description; share it as `std::shared_ptr<const RobotModel>`. All methods are
/// const and thread-safe. Links are stored parents-before-children (link 0 is the root).
class RobotModel {
 public:
  /// Reads a URDF file; mesh filenames resolve relative to the URDF's folder ("package://" and
  /// "file://" prefixes are accepted). Throws FileNotFoundError / ParseError on bad input.
  /// `tool_link`: the end-effector frame for IK; empty = the URDF's link named "tool0", else the
  /// last link of the longest actuated chain.
  static std::shared_ptr<const RobotModel> from_urdf_file(const std::string& path,
                                                          const std::string& tool_link = "");
  /// Same from a URDF string; `base_dir` resolves relative mesh paths, `source` names it in errors.
  static std::shared_ptr<const RobotModel> from_urdf_string(const std::string& xml,
                                                            const std::string& base_dir,
                                                            const std::string& source,
                                                            const std::string& tool_link = "");

  const std::string& name() const { return name_; }
  const std::vector<Link>& links() const { return links_; }
  const std::vector<Joint>& joints() const { return joints_; }
  /// Number of actuated (non-fixed) joints = size of q. q lists them in the URDF's joint order.
  int dof() const { return static_cast<int>(q_joints_.size()); }
  /// Joint index of configuration coordinate i.
  int joint_of_q(int i) const { return q_joints_[i]; }
  /// Link index by name, or -1.
  int link_index(const std::string& name) const;
  int tool_link() const { return tool_link_; }

  const Eigen::VectorXd& lower_limits() const { return lower_; }
  const Eigen::VectorXd& upper_limits() const { return upper_; }
  const Eigen::VectorXd& velocity_limits() const { return velocity_; }
  bool within_limits(const Eigen::VectorXd& q, double tolerance = 0) const;

  /// Link pairs (i < j) that never need a self-collision check: directly connected links, and
  /// links connected only through fixed joints (they cannot move relative to each other).
  const std::vector<std::pair<int, int>>& adjacent_pairs() const { return adjacent_pairs_; }
  bool adjacent(int a, int b) const;

  std::size_t total_triangles() const;

 private:
  friend class RobotModelBuilder;
  std::string name_;
  std::vector<Link> links_;
  std::vector<Joint> joints_;
  std::vector<int> q_joints_;
  int tool_link_ = -1;
  Eigen::VectorXd lower_, upper_, velocity_;
  std::vector<std::pair<int, int>> adjacent_pairs_;
};

}  // namespace attache
