// Motion bounds must bound the path length of every point: a point's trajectory along a straight
// joint-space segment, measured densely, is never longer than w · |Δq| (link), the relative
// distance between points of two links never varies by more than the pair bound, and a held
// object's points obey its own bound.

#include <gtest/gtest.h>

#include <random>

#include "core/kinematics.h"
#include "core/scene_loader.h"
#include "planner/motion/motion_bounds.h"
#include "planner/motion/scene_bodies.h"

namespace attache::motion {
namespace {

constexpr int kSegments = 40;
constexpr int kDenseSteps = 200;
constexpr double kRelativeSlack = 1e-9;
constexpr double kAbsoluteSlack = 1e-12;  ///< [m] rounding of poses that do not move

Scene tables() {
  return load_scene(std::string(ATTACHE_SOURCE_DIR) + "/scenes/tables.yaml");
}

Eigen::VectorXd random_q(const RobotModel& robot, std::mt19937_64& rng) {
  Eigen::VectorXd q(robot.dof());
  for (int j = 0; j < robot.dof(); ++j) {
    q[j] = std::uniform_real_distribution<double>(robot.lower_limits()[j],
                                                  robot.upper_limits()[j])(rng);
  }
  return q;
}

/// Dense path length of point p (in `body_frame(kin)`'s frame) seen from `observer(kin)`.
template <class Pose, class Observer>
double path_length_of(const Scene& scene, const Eigen::VectorXd& q_a, const Eigen::VectorXd& q_b,
                      const Vec3& p, Pose body_frame, Observer observer) {
  KinematicsData kin(*scene.robot);
  double length = 0;
  Vec3 previous = Vec3::Zero();
  for (int k = 0; k <= kDenseSteps; ++k) {
    forward_kinematics(*scene.robot, scene.X_WR, q_a + (q_b - q_a) * k / kDenseSteps, kin);
    const Vec3 current = observer(kin).inverse() * (body_frame(kin) * p);
    if (k > 0) length += (current - previous).norm();
    previous = current;
  }
  return length;
}

TEST(MotionBounds, LinkPointsTravelNoFartherThanTheBound) {
  const Scene scene = tables();
  const RobotModel& robot = *scene.robot;
  const MotionBounds bounds(robot);
  std::mt19937_64 rng(3);
  for (int s = 0; s < kSegments; ++s) {
    const Eigen::VectorXd q_a = random_q(robot, rng), q_b = random_q(robot, rng);
    const Eigen::VectorXd abs_dq = (q_b - q_a).cwiseAbs();
    for (int l : collision_links(robot)) {
      const double lambda = bounds.body_weights({BodyKind::Link, l}).dot(abs_dq);
      const auto& vertices = robot.links()[l].collision_L.vertices();
      const Vec3& p = vertices[rng() % vertices.size()];
      const double travelled = path_length_of(
          scene, q_a, q_b, p, [l](const KinematicsData& k) { return k.X_WL[l]; },
          [](const KinematicsData&) { return Isometry3::Identity(); });
      EXPECT_LE(travelled, lambda * (1 + kRelativeSlack)) << "link " << robot.links()[l].name;
    }
  }
}

TEST(MotionBounds, PairBoundLimitsHowMuchTheirDistanceCanChange) {
  // What certification needs of a pair bound: the distance between any point of A and any point
  // of B varies (total variation along the segment) by at most λ_AB, even with the joints both
  // hang from left out.
  const Scene scene = tables();
  const RobotModel& robot = *scene.robot;
  const MotionBounds bounds(robot);
  const std::vector<int> links = collision_links(robot);
  ASSERT_GE(links.size(), 3u);
  std::mt19937_64 rng(5);
  KinematicsData kin(robot);
  int tight = 0;
  for (int s = 0; s < 4 * kSegments; ++s) {
    const Eigen::VectorXd q_a = random_q(robot, rng), q_b = random_q(robot, rng);
    const int la = links[rng() % links.size()], lb = links[rng() % links.size()];
    if (la == lb) continue;
    const BodyPair pair{{BodyKind::Link, la}, {BodyKind::Link, lb}};
    const double lambda = bounds.pair_weights(pair).dot((q_b - q_a).cwiseAbs());
    const auto& va = robot.links()[la].collision_L.vertices();
    const auto& vb = robot.links()[lb].collision_L.vertices();
    const Vec3 p = va[rng() % va.size()], r = vb[rng() % vb.size()];
    double variation = 0, previous = 0;
    for (int k = 0; k <= kDenseSteps; ++k) {
      forward_kinematics(robot, scene.X_WR, q_a + (q_b - q_a) * k / kDenseSteps, kin);
      const double d = (kin.X_WL[la] * p - kin.X_WL[lb] * r).norm();
      if (k > 0) variation += std::abs(d - previous);
      previous = d;
    }
    EXPECT_LE(variation, lambda * (1 + kRelativeSlack) + kAbsoluteSlack);
    tight += variation > 0.2 * lambda;
  }
  EXPECT_GT(tight, 0) << "bounds are valid but useless if they are never within 5x";
}

TEST(MotionBounds, HeldObjectAndRigidPairs) {
  const Scene scene = tables();
  const RobotModel& robot = *scene.robot;
  ASSERT_FALSE(scene.movables.empty());
  const MovableObject& object = scene.movables.front();
  ASSERT_FALSE(object.grasps.empty());
  Attachment a;
  a.movable = 0;
  a.link = robot.tool_link();
  a.X_LO = object.grasps.front().X_OG.inverse();
  const MotionBounds bounds(robot, a, &object.mesh_O);
  std::mt19937_64 rng(7);
  for (int s = 0; s < kSegments; ++s) {
    const Eigen::VectorXd q_a = random_q(robot, rng), q_b = random_q(robot, rng);
    const double lambda = bounds.body_weights({BodyKind::Attached, 0}).dot((q_b - q_a).cwiseAbs());
    for (const Vec3& v : object.mesh_O.vertices()) {
      const double travelled = path_length_of(
          scene, q_a, q_b, a.X_LO * v, [&a](const KinematicsData& k) { return k.X_WL[a.link]; },
          [](const KinematicsData&) { return Isometry3::Identity(); });
      ASSERT_LE(travelled, lambda * (1 + kRelativeSlack));
    }
  }
  // The held object vs. the tool link it hangs from never moves: zero weights.
  const BodyPair rigid{{BodyKind::Attached, 0}, {BodyKind::Link, a.link}};
  EXPECT_EQ(bounds.pair_weights(rigid).maxCoeff(), 0.0);
  // Statics do not move at all.
  EXPECT_EQ(bounds.body_weights({BodyKind::Static, 0}).maxCoeff(), 0.0);
}

}  // namespace
}  // namespace attache::motion
