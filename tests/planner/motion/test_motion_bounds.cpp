// Motion bounds must bound the path length of every point: a point's trajectory along a straight
// joint-space segment, measured densely, is never longer than w · |Δq| (link), the relative
// distance between points of two links never varies by more than the pair bound, and a held
// object's points obey its own bound. The configuration-dependent bounds (radii at a segment's
// ends, MotionBounds::segment_weights) are checked the same way, step by step: what the
// certifier needs is a uniform rate (no point moves more than λ dt in any part dt of the
// segment), and a bound without the growth term of motion_bounds.h must fail the same check.
// The halves of the certifier's bisection (MotionBounds::bisect) are checked the same way.

#include <gtest/gtest.h>

#include <array>
#include <random>

#include "core/kinematics.h"
#include "core/scene_loader.h"
#include "planner/motion/edge_certifier.h"
#include "planner/motion/motion_bounds.h"
#include "planner/motion/scene_bodies.h"
#include "tests/planner/motion/support/fcl_clearance_world.h"

namespace attache::motion {
namespace {

constexpr int kSegments = 40;
constexpr int kDenseSteps = 200;
constexpr double kRelativeSlack = 1e-9;
constexpr double kAbsoluteSlack = 1e-12;  ///< [m] rounding of poses that do not move

Scene tables() {
  return load_scene(std::string(ATTACHE_SOURCE_DIR) + "/scenes/tables.yaml");
}

bool has_grasped_object(const Scene& scene) {
  return !scene.movables.empty() && !scene.movables.front().grasps.empty();
}

/// The scene's first movable held by the tool link in its first grasp (the held-object cases).
/// Precondition: has_grasped_object(scene).
Attachment first_object_in_first_grasp(const Scene& scene) {
  Attachment a;
  a.movable = 0;
  a.link = scene.robot->tool_link();
  a.X_LO = scene.movables.front().grasps.front().X_OG.inverse();
  return a;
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
  ASSERT_TRUE(has_grasped_object(scene));
  const MovableObject& object = scene.movables.front();
  const Attachment a = first_object_in_first_grasp(scene);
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

/// A random segment: full-range ends, or a random direction of random length from a random start
/// (short segments are what trees and bisection certify).
void random_segment(const RobotModel& robot, std::mt19937_64& rng, int s, Eigen::VectorXd& q_a,
                    Eigen::VectorXd& q_b) {
  constexpr double kLengths[] = {0.05, 0.3, 1.0, 3.0};  // [rad], then full range
  q_a = random_q(robot, rng);
  const int kind = s % 5;
  if (kind == 4) {
    q_b = random_q(robot, rng);
    return;
  }
  Eigen::VectorXd u(robot.dof());
  for (int j = 0; j < robot.dof(); ++j) u[j] = std::normal_distribution<double>()(rng);
  q_b = (q_a + kLengths[kind] * u.normalized())
            .cwiseMax(robot.lower_limits())
            .cwiseMin(robot.upper_limits());
}

/// Every vertex of every moving body (link or held object), with the link it is fixed in.
struct BodyPoints {
  int slot;
  int link;
  std::vector<Vec3> points_L;
};

std::vector<BodyPoints> moving_bodies(const RobotModel& robot, const MotionBounds& bounds,
                                      const std::optional<Attachment>& held,
                                      const TriangleMesh* held_mesh) {
  std::vector<BodyPoints> bodies;
  for (int l : collision_links(robot)) {
    bodies.push_back(
        {bounds.slot({BodyKind::Link, l}), l, robot.links()[l].collision_L.vertices()});
  }
  if (held) {
    BodyPoints b{bounds.slot({BodyKind::Attached, 0}), held->link, {}};
    for (const Vec3& v : held_mesh->vertices()) b.points_L.push_back(held->X_LO * v);
    bodies.push_back(std::move(b));
  }
  return bodies;
}

/// Per body, the largest displacement of any of its vertices in one of kDenseSteps equal steps
/// of the segment (the densely sampled true motion).
std::vector<double> largest_steps(const Scene& scene, const std::vector<BodyPoints>& bodies,
                                  const Eigen::VectorXd& q_a, const Eigen::VectorXd& q_b) {
  KinematicsData kin(*scene.robot);
  std::vector<std::vector<Vec3>> previous(bodies.size());
  std::vector<double> largest(bodies.size(), 0.0);
  for (int k = 0; k <= kDenseSteps; ++k) {
    forward_kinematics(*scene.robot, scene.X_WR, q_a + (q_b - q_a) * k / kDenseSteps, kin);
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      std::vector<Vec3> now;
      for (const Vec3& p : bodies[b].points_L) now.push_back(kin.X_WL[bodies[b].link] * p);
      if (k > 0) {
        for (std::size_t i = 0; i < now.size(); ++i)
          largest[b] = std::max(largest[b], (now[i] - previous[b][i]).norm());
      }
      previous[b] = std::move(now);
    }
  }
  return largest;
}

/// Largest ratio, over bodies, of their largest step to the share of λ_B a step may use
/// (λ_B / kDenseSteps); <= 1 means the bound holds at a uniform rate.
double worst_rate(const std::vector<BodyPoints>& bodies, const std::vector<double>& largest,
                  const Eigen::VectorXd& lambda) {
  double worst = 0;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    // Rounding of the poses (~1e-16 m) matters where a body barely moves.
    const double step = largest[b] - kAbsoluteSlack;
    const double share = lambda[bodies[b].slot] / kDenseSteps;
    if (step > 0) worst = std::max(worst, step / (share * (1 + kRelativeSlack)));
  }
  return worst;
}

/// λ_B for every slot from body weights.
Eigen::VectorXd body_lambdas(const RadiusTable& W, const Eigen::VectorXd& abs_dq) {
  return W * abs_dq;
}

TEST(MotionBounds, SegmentWeightsBoundEveryPointAtAUniformRate) {
  const Scene scene = tables();
  const RobotModel& robot = *scene.robot;
  ASSERT_TRUE(has_grasped_object(scene));
  const MovableObject& object = scene.movables.front();
  const Attachment a = first_object_in_first_grasp(scene);
  const MotionBounds bounds(robot, a, &object.mesh_O);
  const std::vector<BodyPoints> bodies = moving_bodies(robot, bounds, a, &object.mesh_O);
  std::mt19937_64 rng(11);
  KinematicsData kin(robot);
  RadiusTable R_a, R_b, W, W_one_end, no_growth;
  Eigen::VectorXd V_a, V_b, rates;
  int without_growth_fails = 0, speeds_without_growth_fail = 0;
  double ratio_sum = 0, rate_ratio_sum = 0;
  int ratio_count = 0;
  for (int s = 0; s < 2 * kSegments; ++s) {
    Eigen::VectorXd q_a, q_b;
    random_segment(robot, rng, s, q_a, q_b);
    const Eigen::VectorXd abs_dq = (q_b - q_a).cwiseAbs();
    bounds.radii_at(q_a, kin, R_a);
    bounds.speeds_at(kin, q_b - q_a, V_a);
    bounds.radii_at(q_b, kin, R_b);
    bounds.speeds_at(kin, q_b - q_a, V_b);
    bounds.segment_weights(R_a, &R_b, abs_dq, W);
    bounds.segment_weights(R_a, nullptr, abs_dq, W_one_end);
    bounds.segment_rates(W, abs_dq, V_a, &V_b, rates);
    // Never above the whole-range weights; the one-end weights (clearance_for_motion's) never
    // below the two-end ones (certify()'s).
    EXPECT_TRUE((W.array() <= bounds.range_weights().array()).all());
    EXPECT_TRUE((W.array() <= W_one_end.array()).all()) << "segment " << s;
    const Eigen::VectorXd lambda = body_lambdas(W, abs_dq);
    const std::vector<double> steps = largest_steps(scene, bodies, q_a, q_b);
    EXPECT_LE(worst_rate(bodies, steps, lambda), 1.0) << "segment " << s;
    EXPECT_LE(worst_rate(bodies, steps, body_lambdas(W_one_end, abs_dq)), 1.0);
    // The speed bounds (exact speeds at the ends plus how much they can change).
    EXPECT_TRUE((rates.array() <= lambda.array() * (1 + kRelativeSlack) + kAbsoluteSlack).all());
    EXPECT_LE(worst_rate(bodies, steps, rates), 1.0) << "segment " << s;
    // The larger end speed alone is not a bound: the speed between the ends can be higher.
    speeds_without_growth_fail += worst_rate(bodies, steps, V_a.cwiseMax(V_b)) > 1;
    // The radii at q_a alone (no growth term S) are not a bound: the distal joints move the
    // points away from the proximal axes along the way.
    no_growth = R_a.cwiseMin(bounds.range_weights());
    without_growth_fails += worst_rate(bodies, steps, body_lambdas(no_growth, abs_dq)) > 1;
    const Eigen::VectorXd range_lambda = body_lambdas(bounds.range_weights(), abs_dq);
    for (const BodyPoints& b : bodies) {
      if (s % 5 < 2 && range_lambda[b.slot] > 0) {  // short segments
        ratio_sum += lambda[b.slot] / range_lambda[b.slot];
        rate_ratio_sum += rates[b.slot] / range_lambda[b.slot];
        ++ratio_count;
      }
    }
  }
  EXPECT_GT(without_growth_fails, 0) << "the dense check must see what the growth term is for";
  EXPECT_GT(speeds_without_growth_fail, 0) << "... and what the speed growth G is for";
  ASSERT_GT(ratio_count, 0);
  const double mean_ratio = ratio_sum / ratio_count;
  std::printf(
      "short segments: configuration-dependent λ / whole-range λ = %.2f on average, with the "
      "speed bounds %.2f\n",
      mean_ratio, rate_ratio_sum / ratio_count);
  EXPECT_LT(mean_ratio, 0.9) << "valid but no tighter than the whole-range bound";
}

TEST(MotionBounds, BisectionHalvesBoundEveryPointAtAUniformRate) {
  // What certify() uses for each half of a bisection (MotionBounds::edge_point at the ends and
  // midpoints of the edge, MotionBounds::bisect): along a random path down the bisection tree
  // of random edges, every vertex of every moving body moves at most λ_B dt in every part dt of
  // either half, with and without a held object. The speed term must win on some halves (it is
  // what an unsound share scaling of the end speeds would break), and each half must be bounded
  // from its own two ends.
  constexpr int kBisectionDepth = 5;
  const Scene scene = tables();
  const RobotModel& robot = *scene.robot;
  ASSERT_TRUE(has_grasped_object(scene));
  const MovableObject& object = scene.movables.front();
  const Attachment a = first_object_in_first_grasp(scene);
  KinematicsData kin(robot);
  int halves = 0, speed_wins = 0;
  double worst_seen = 0;
  for (const bool held : {false, true}) {
    const std::optional<Attachment> attachment = held ? std::optional<Attachment>(a) : std::nullopt;
    const TriangleMesh* mesh = held ? &object.mesh_O : nullptr;
    const MotionBounds bounds(robot, attachment, mesh);
    const std::vector<BodyPoints> bodies = moving_bodies(robot, bounds, attachment, mesh);
    std::mt19937_64 rng(held ? 29 : 23);
    for (int s = 0; s < kSegments; ++s) {
      Eigen::VectorXd q_a, q_b;
      random_segment(robot, rng, s, q_a, q_b);
      const Eigen::VectorXd dq = q_b - q_a;
      const Eigen::VectorXd abs_dq = dq.cwiseAbs();
      EdgePointBounds at_t0, at_t1, at_mid;
      bounds.edge_point(q_a, dq, kin, at_t0);
      bounds.edge_point(q_b, dq, kin, at_t1);
      double t0 = 0, t1 = 1;
      for (int depth = 1; depth <= kBisectionDepth; ++depth) {
        const double t_m = 0.5 * (t0 + t1);
        bounds.edge_point(q_a + t_m * dq, dq, kin, at_mid);
        SubSegmentBounds left, right;
        bounds.bisect(at_t0, at_mid, at_t1, abs_dq, t0, t1, left, right);
        for (const bool is_left : {true, false}) {
          const SubSegmentBounds& half = is_left ? left : right;
          const double h0 = is_left ? t0 : t_m, h1 = is_left ? t_m : t1;
          const std::vector<double> steps =
              largest_steps(scene, bodies, q_a + h0 * dq, q_a + h1 * dq);
          const double worst = worst_rate(bodies, steps, half.rates);
          worst_seen = std::max(worst_seen, worst);
          EXPECT_LE(worst, 1.0) << (held ? "held, " : "empty hand, ") << "segment " << s
                                << ", depth " << depth << (is_left ? ", left" : ", right");
          // Each half's bounds are those of its own two ends. The dense check alone cannot see a
          // half bounded from its neighbour's ends: that bound differs from the half's own by
          // less than the slack of the growth terms on all of these halves.
          EdgePointBounds at_h0, at_h1;
          bounds.edge_point(q_a + h0 * dq, dq, kin, at_h0);
          bounds.edge_point(q_a + h1 * dq, dq, kin, at_h1);
          SubSegmentBounds own;
          bounds.sub_segment(at_h0, at_h1, abs_dq, h1 - h0, own);
          EXPECT_TRUE(((half.rates - own.rates).array().abs() <=
                       kRelativeSlack * own.rates.array().abs() + kAbsoluteSlack)
                          .all())
              << "depth " << depth << (is_left ? ", left" : ", right") << " is not bounded from "
              << "its own ends";
          const Eigen::VectorXd weight_lambda = body_lambdas(half.W, half.abs_dq);
          EXPECT_LE(worst_rate(bodies, steps, weight_lambda), 1.0);
          for (const BodyPoints& b : bodies)
            speed_wins += half.rates[b.slot] < 0.5 * weight_lambda[b.slot];
          ++halves;
        }
        // Down one random half, as the bisection goes where a pair is still open.
        if (rng() & 1) {
          t1 = t_m;
          std::swap(at_t1, at_mid);
        } else {
          t0 = t_m;
          std::swap(at_t0, at_mid);
        }
      }
    }
  }
  std::printf(
      "%d bisection halves: worst point step / λ step = %.3f, speed bound at most half the "
      "weight bound for %d bodies\n",
      halves, worst_seen, speed_wins);
  EXPECT_GT(speed_wins, 0) << "the speed term must matter on the halves";
  EXPECT_GT(worst_seen, 0.25) << "the dense check must come near the bounds";
}

TEST(MotionBounds, SegmentPairBoundLimitsHowFastTheirDistanceCanChange) {
  // The certifier's pair λ (EdgeCertifier::motion_bound with segment weights): the distance
  // between any point of A and any point of B changes by at most λ_AB dt in every part dt.
  const Scene scene = tables();
  const RobotModel& robot = *scene.robot;
  const MotionBounds bounds(robot);
  const testing::FclClearanceWorld world(scene);
  const std::vector<int> links = collision_links(robot);
  std::vector<BodyPair> pairs;
  for (int la : links) {
    for (int lb : links) {
      if (la < lb && !robot.adjacent(la, lb))
        pairs.push_back({{BodyKind::Link, la}, {BodyKind::Link, lb}});
    }
  }
  for (std::size_t st = 0; st < scene.statics.size(); ++st) {
    pairs.push_back({{BodyKind::Link, links.back()}, {BodyKind::Static, static_cast<int>(st)}});
  }
  const std::unique_ptr<ClearanceModel> model = world.make_model(pairs, initial_geometry(scene));
  const EdgeCertifier certifier(*model, bounds, scene.options.safety_distance);
  std::mt19937_64 rng(13);
  KinematicsData kin(robot), dense(robot);
  RadiusTable R_a, R_b, W;
  Eigen::VectorXd V_a, V_b, rates;
  for (int s = 0; s < 4 * kSegments; ++s) {
    Eigen::VectorXd q_a, q_b;
    random_segment(robot, rng, s, q_a, q_b);
    const Eigen::VectorXd abs_dq = (q_b - q_a).cwiseAbs();
    bounds.radii_at(q_a, kin, R_a);
    bounds.speeds_at(kin, q_b - q_a, V_a);
    bounds.radii_at(q_b, kin, R_b);
    bounds.speeds_at(kin, q_b - q_a, V_b);
    bounds.segment_weights(R_a, &R_b, abs_dq, W);
    bounds.segment_rates(W, abs_dq, V_a, &V_b, rates);
    const std::size_t p = rng() % pairs.size();
    const double lambda = certifier.motion_bound(p, W, rates, abs_dq);
    EXPECT_LE(lambda, certifier.motion_bound(p, abs_dq) * (1 + kRelativeSlack));
    const BodyPair& pair = pairs[p];
    const auto& va = robot.links()[pair.a.index].collision_L.vertices();
    const TriangleMesh& mesh_b = body_mesh(scene, initial_geometry(scene), pair.b);
    const Vec3 pa = va[rng() % va.size()], pb = mesh_b.vertices()[rng() % mesh_b.num_vertices()];
    double previous = 0;
    for (int k = 0; k <= kDenseSteps; ++k) {
      forward_kinematics(robot, scene.X_WR, q_a + (q_b - q_a) * k / kDenseSteps, dense);
      const Vec3 xb = body_pose(scene, initial_geometry(scene), dense, pair.b) * pb;
      const double d = (dense.X_WL[pair.a.index] * pa - xb).norm();
      if (k > 0) {
        EXPECT_LE(std::abs(d - previous),
                  lambda / kDenseSteps * (1 + kRelativeSlack) + kAbsoluteSlack)
            << "segment " << s << " step " << k;
      }
      previous = d;
    }
  }
}

TEST(MotionBounds, RowsOfASlotSubsetAreTheRowsOfAllSlots) {
  // EdgeCertifier::certify computes radii, speeds, weights and rates only for the bodies of the
  // pairs still open; that is exact only if every row is computed from its own body alone. Rows
  // of a subset must equal the full tables' rows bit for bit, with and without a held object.
  const Scene scene = tables();
  const RobotModel& robot = *scene.robot;
  ASSERT_TRUE(has_grasped_object(scene));
  const Attachment a = first_object_in_first_grasp(scene);
  KinematicsData kin(robot);
  int rows_compared = 0;
  for (const bool held : {false, true}) {
    const std::optional<Attachment> attachment = held ? std::optional<Attachment>(a) : std::nullopt;
    const MotionBounds bounds(robot, attachment, held ? &scene.movables.front().mesh_O : nullptr);
    std::vector<int> all(bounds.num_slots());
    for (int b = 0; b < bounds.num_slots(); ++b) all[b] = b;
    std::mt19937_64 rng(held ? 43 : 41);
    for (int s = 0; s < kSegments; ++s) {
      Eigen::VectorXd q_a, q_b;
      random_segment(robot, rng, s, q_a, q_b);
      const Eigen::VectorXd dq = q_b - q_a;
      const Eigen::VectorXd abs_dq = dq.cwiseAbs();
      // A random subset in random order, as certify() collects it from its open pairs.
      std::vector<int> subset;
      for (int b = 0; b < bounds.num_slots(); ++b)
        if (rng() % 3 == 0) subset.insert(subset.begin() + rng() % (subset.size() + 1), b);
      if (subset.empty()) subset.push_back(bounds.num_slots() - 1);
      EdgePointBounds full[3], part[3];
      for (int k = 0; k < 3; ++k) {
        const Eigen::VectorXd q = q_a + (0.5 * k) * dq;
        bounds.edge_point(q, dq, kin, full[k], &all);
        bounds.edge_point(q, dq, kin, part[k], &subset);
      }
      SubSegmentBounds whole_full, whole_part, left_full, right_full, left_part, right_part;
      bounds.sub_segment(full[0], full[2], abs_dq, 1.0, whole_full, &all);
      bounds.sub_segment(part[0], part[2], abs_dq, 1.0, whole_part, &subset);
      bounds.bisect(full[0], full[1], full[2], abs_dq, 0.0, 1.0, left_full, right_full, &all);
      bounds.bisect(part[0], part[1], part[2], abs_dq, 0.0, 1.0, left_part, right_part, &subset);
      for (int b : subset) {
        for (int k = 0; k < 3; ++k) {
          ASSERT_TRUE(full[k].R.row(b) == part[k].R.row(b)) << "segment " << s << " slot " << b;
          ASSERT_EQ(full[k].V[b], part[k].V[b]) << "segment " << s << " slot " << b;
        }
        for (const auto& [f, p] :
             {std::pair(&whole_full, &whole_part), std::pair(&left_full, &left_part),
              std::pair(&right_full, &right_part)}) {
          ASSERT_TRUE(f->W.row(b) == p->W.row(b)) << "segment " << s << " slot " << b;
          ASSERT_EQ(f->rates[b], p->rates[b]) << "segment " << s << " slot " << b;
        }
        ++rows_compared;
      }
    }
  }
  EXPECT_GT(rows_compared, kSegments);
}

TEST(MotionBounds, RecentRowsAreTheRowsComputedAfresh) {
  // radii_at and edge_point take rows computed at the same configuration (and, for speeds, the
  // same dq) from a per-thread memo of recent points: the groups of a query certify the same
  // segments in turn. Every result of a long-used MotionBounds — subsets in random order,
  // configurations revisited after more than the memo holds, one configuration with several
  // dq — must equal, bit for bit, the result of a MotionBounds that never saw a configuration.
  const Scene scene = tables();
  const RobotModel& robot = *scene.robot;
  const Attachment a = first_object_in_first_grasp(scene);
  const MotionBounds warm(robot, a, &scene.movables.front().mesh_O);
  KinematicsData kin(robot);
  std::mt19937_64 rng(47);
  std::vector<Eigen::VectorXd> seen;
  int compared = 0;
  for (int s = 0; s < 3 * kSegments; ++s) {
    Eigen::VectorXd q, q_b;
    random_segment(robot, rng, s, q, q_b);
    // Every third point an earlier one, mostly evicted from the memo by then.
    if (s % 3 == 2) q = seen[rng() % seen.size()];
    // Every fifth point a hair from the previous one: a different key, different rows.
    if (s % 5 == 4) {
      q = seen.back();
      q[s % q.size()] += 1e-7;
    }
    seen.push_back(q);
    std::vector<int> subset;
    for (int b = 0; b < warm.num_slots(); ++b)
      if (rng() % 2 == 0) subset.insert(subset.begin() + rng() % (subset.size() + 1), b);
    const MotionBounds cold(robot, a, &scene.movables.front().mesh_O);
    for (const Eigen::VectorXd& dq : {Eigen::VectorXd(q_b - q), Eigen::VectorXd(q - q_b).eval(),
                                      Eigen::VectorXd(0.5 * (q_b - q))}) {
      for (const std::vector<int>* slots :
           std::array<const std::vector<int>*, 2>{&subset, nullptr}) {
        EdgePointBounds w, c;
        warm.edge_point(q, dq, kin, w, slots);
        const MotionBounds fresh(robot, a, &scene.movables.front().mesh_O);
        fresh.edge_point(q, dq, kin, c, slots);
        ASSERT_TRUE(w.R == c.R) << "point " << s;
        ASSERT_TRUE(w.V == c.V) << "point " << s;
        RadiusTable R_w, R_c;
        warm.radii_at(q, kin, R_w, slots);
        cold.radii_at(q, kin, R_c, slots);
        ASSERT_TRUE(R_w == R_c) << "point " << s;
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 3 * kSegments * 3 * 2);
}

}  // namespace
}  // namespace attache::motion
