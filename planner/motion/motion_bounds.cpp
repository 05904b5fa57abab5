#include "planner/motion/motion_bounds.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace attache::motion {

namespace {

/// Distance of p from the line through the origin with unit direction a.
double axis_distance(const Vec3& p, const Vec3& a) {
  return (p - a * a.dot(p)).norm();
}

}  // namespace

MotionBounds::MotionBounds(const RobotModel& robot, const std::optional<Attachment>& attachment,
                           const TriangleMesh* attached_mesh_O)
    : robot_(robot), attachment_(attachment) {
  const int n_links = static_cast<int>(robot.links().size());
  link_radii_ = Eigen::MatrixXd::Zero(n_links, robot.dof());
  for (int l = 0; l < n_links; ++l) {
    const auto& vertices = robot.links()[l].collision_L.vertices();
    if (!vertices.empty()) link_radii_.row(l) = radii_for(l, vertices).transpose();
  }
  attached_radii_ = Eigen::VectorXd::Zero(robot.dof());
  if (attachment_) {
    assert(attached_mesh_O && attachment_->link >= 0 && attachment_->link < n_links);
    std::vector<Vec3> points_L;
    points_L.reserve(attached_mesh_O->num_vertices());
    for (const Vec3& v : attached_mesh_O->vertices()) points_L.push_back(attachment_->X_LO * v);
    if (!points_L.empty()) attached_radii_ = radii_for(attachment_->link, points_L);
  }
}

Eigen::VectorXd MotionBounds::radii_for(int link, const std::vector<Vec3>& points_L) const {
  // Walk from the link to the root. While only fixed joints were crossed the points are known
  // exactly in the current frame F; past the first actuated joint they are bounded by a ball
  // (centre c fixed in F, radius rho) that contains every position they can take.
  Eigen::VectorXd radii = Eigen::VectorXd::Zero(robot_.dof());
  std::vector<Vec3> points = points_L;
  bool exact = true;
  Vec3 c = Vec3::Zero();
  double rho = 0;
  for (int l = link; robot_.links()[l].parent_joint >= 0;) {
    const Joint& joint = robot_.joints()[robot_.links()[l].parent_joint];
    const Vec3 a = joint.axis_J.normalized();
    if (joint.q_index < 0) {
      if (exact) {
        for (Vec3& p : points) p = joint.X_PJ * p;
      } else {
        c = joint.X_PJ * c;
      }
    } else if (joint.type == JointType::Revolute) {
      // Rotation about the axis through F's origin: a point moves at most its axis distance per
      // radian. The swept set lies in the ball about the axis point nearest the old centre.
      double r = 0;
      Vec3 centre_on_axis;
      if (exact) {
        Aabb box;
        for (const Vec3& p : points) box.extend(p);
        centre_on_axis = a * a.dot(box.center());
        double reach = 0;
        for (const Vec3& p : points) {
          r = std::max(r, axis_distance(p, a));
          reach = std::max(reach, (p - centre_on_axis).norm());
        }
        rho = reach;
        exact = false;
      } else {
        r = axis_distance(c, a) + rho;
        centre_on_axis = a * a.dot(c);
        rho = (c - centre_on_axis).norm() + rho;
      }
      radii[joint.q_index] = r;
      c = joint.X_PJ * centre_on_axis;
    } else {
      // Prismatic: every point translates by |Δq| along a unit axis; the swept set is the ball
      // about the centre of the travel range.
      radii[joint.q_index] = 1.0;
      const double half_range = 0.5 * std::abs(joint.upper - joint.lower);
      const Vec3 shift = a * 0.5 * (joint.lower + joint.upper);
      if (exact) {
        Aabb box;
        for (const Vec3& p : points) box.extend(p);
        const Vec3 m = box.center();
        double reach = 0;
        for (const Vec3& p : points) reach = std::max(reach, (p - m).norm());
        c = m;
        rho = reach;
        exact = false;
      }
      rho += half_range;
      c = joint.X_PJ * (c + shift);
    }
    l = joint.parent_link;
  }
  return radii;
}

std::vector<bool> MotionBounds::chain_mask(const BodyId& body) const {
  std::vector<bool> mask(robot_.dof(), false);
  int link = -1;
  if (body.kind == BodyKind::Link) link = body.index;
  if (body.kind == BodyKind::Attached && attachment_) link = attachment_->link;
  for (int l = link; l >= 0 && robot_.links()[l].parent_joint >= 0;) {
    const Joint& joint = robot_.joints()[robot_.links()[l].parent_joint];
    if (joint.q_index >= 0) mask[joint.q_index] = true;
    l = joint.parent_link;
  }
  return mask;
}

Eigen::VectorXd MotionBounds::body_weights(const BodyId& body) const {
  switch (body.kind) {
    case BodyKind::Link:
      return link_radii_.row(body.index).transpose();
    case BodyKind::Attached:
      assert(attachment_);
      return attached_radii_;
    case BodyKind::Static:
    case BodyKind::Movable:
      break;
  }
  return Eigen::VectorXd::Zero(robot_.dof());
}

Eigen::VectorXd MotionBounds::pair_weights(const BodyPair& pair) const {
  Eigen::VectorXd w = body_weights(pair.a) + body_weights(pair.b);
  const std::vector<bool> mask_a = chain_mask(pair.a), mask_b = chain_mask(pair.b);
  for (int j = 0; j < robot_.dof(); ++j) {
    if (mask_a[j] && mask_b[j]) w[j] = 0;  // moves both bodies rigidly together
  }
  return w;
}

}  // namespace attache::motion
