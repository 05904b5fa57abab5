// Certified shortcutting (planner/motion/path_shortcutter.h) on paths in free space of the tables
// scene near its initial configuration: a kinked two-segment path gets shorter when its corner
// is sharp, and a shortcut that would save less than ShortcutOptions::min_relative_gain of the
// stretch it replaces is not even certified.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/scene_loader.h"
#include "planner/motion/path_checker.h"
#include "planner/motion/path_shortcutter.h"
#include "planner/motion/proximity_clearance_world.h"
#include "planner/motion/roadmap.h"

namespace attache::motion {
namespace {

Scene tables() {
  return load_scene(std::string(ATTACHE_SOURCE_DIR) + "/scenes/tables.yaml");
}

/// [q_a, corner, q_b]: the straight segment from q_initial along joint 1 (length `length`),
/// bent at its middle by moving the corner along joint 2 until any chord across the corner
/// saves at most `max_gain` of the stretch it replaces. With an interior angle θ at the corner,
/// a chord between points a and b away from it saves (a + b - c) / (a + b) <= 1 - sin(θ / 2),
/// the most for a = b.
std::vector<Eigen::VectorXd> kinked(const Scene& scene, double length, double max_gain) {
  const Eigen::VectorXd q_a = scene.q_initial;
  Eigen::VectorXd q_b = q_a;
  q_b[0] += length;
  const double half_angle = std::asin(1.0 - max_gain);  // θ / 2
  Eigen::VectorXd corner = 0.5 * (q_a + q_b);
  corner[1] += 0.5 * length / std::tan(half_angle);
  return {q_a, corner, q_b};
}

TEST(PathShortcutter, SharpCornerIsCutAndASmallGainIsNotCertified) {
  constexpr double kLength = 0.3;  // [rad]
  const Scene scene = tables();
  const ProximityClearanceWorld world(scene);
  Roadmap roadmap(scene, world, RoadmapOptions{});
  ShortcutOptions options;
  ASSERT_GT(options.min_relative_gain, 0.005);

  // Any chord across this corner saves at most half the minimum: none may be certified.
  std::vector<Eigen::VectorXd> flat = kinked(scene, kLength, 0.5 * options.min_relative_gain);
  PathChecker flat_checker(roadmap, {});
  ASSERT_TRUE(flat_checker.certify_path(flat)) << "the test path must be free";
  const std::uint64_t checked_before = flat_checker.segments_checked();
  const std::vector<Eigen::VectorXd> flat_before = flat;
  const ShortcutStats flat_stats = shortcut_path(flat, flat_checker, options, PlanControl{});
  EXPECT_EQ(flat_stats.attempts, options.max_failures_in_row);
  EXPECT_EQ(flat_stats.accepted, 0);
  EXPECT_EQ(flat_checker.segments_checked(), checked_before) << "a small gain was certified";
  ASSERT_EQ(flat.size(), flat_before.size());
  for (std::size_t i = 0; i < flat.size(); ++i) EXPECT_EQ(flat[i], flat_before[i]);

  // A right angle at the corner: chords save up to 29 %, well above the minimum.
  std::vector<Eigen::VectorXd> sharp = kinked(scene, kLength, 1.0 - std::sin(EIGEN_PI / 4));
  PathChecker sharp_checker(roadmap, {});
  ASSERT_TRUE(sharp_checker.certify_path(sharp)) << "the test path must be free";
  const double length_before = path_length(sharp);
  const ShortcutStats sharp_stats = shortcut_path(sharp, sharp_checker, options, PlanControl{});
  EXPECT_GT(sharp_stats.accepted, 0);
  // Every accepted shortcut saves at least min_relative_gain of the stretch it replaces, which
  // bounds no fraction of the whole path: the path is only known to be shorter.
  EXPECT_LT(path_length(sharp), length_before);
  EXPECT_EQ(sharp.front(), scene.q_initial);
  EXPECT_DOUBLE_EQ(sharp.back()[0], scene.q_initial[0] + kLength);
  EXPECT_TRUE(PathChecker(roadmap, {}).certify_path(sharp));
}

}  // namespace
}  // namespace attache::motion
