#pragma once
// Upper bounds on how far any point of a body can travel along a straight joint-space segment
// (Schwarzer, Saha & Latombe 2005): λ(q_a, q_b) = Σ_j w_j |q_b,j - q_a,j|, where w_j bounds the
// distance of the body's points from the axis of joint j over the whole joint range (revolute) or
// is 1 (prismatic). For a pair of bodies the weights are those of the *relative* motion: joints
// both bodies hang from move them rigidly together and contribute nothing.

#include <Eigen/Core>
#include <vector>

#include "core/robot_model.h"
#include "planner/motion/clearance_model.h"

namespace attache::motion {

/// Per-body motion radii of one robot, optionally with an attached object. Immutable,
/// thread-safe.
class MotionBounds {
 public:
  /// Precondition: attachment (if any) refers to a link of `robot`; `attached_mesh_O` is the
  /// attached object's mesh in its own frame O.
  MotionBounds(const RobotModel& robot, const std::optional<Attachment>& attachment = std::nullopt,
               const TriangleMesh* attached_mesh_O = nullptr);

  /// Weights w (size dof) for a body: λ = w · |Δq|. Static and movable bodies have w = 0.
  Eigen::VectorXd body_weights(const BodyId& body) const;

  /// Weights of the pair's relative motion (see file comment).
  Eigen::VectorXd pair_weights(const BodyPair& pair) const;

  /// Robot link radii: row = link index, column = configuration coordinate.
  const Eigen::MatrixXd& link_radii() const { return link_radii_; }

 private:
  /// Radii of a point set rigidly fixed in `link`'s frame, given as the maximum distance of the
  /// points from the link origin (`reach`) and the points themselves (for the exact case).
  Eigen::VectorXd radii_for(int link, const std::vector<Vec3>& points_L) const;
  /// Configuration coordinates on the root→link chain.
  std::vector<bool> chain_mask(const BodyId& body) const;

  const RobotModel& robot_;
  std::optional<Attachment> attachment_;
  Eigen::MatrixXd link_radii_;
  Eigen::VectorXd attached_radii_;
};

}  // namespace attache::motion
