// Screenshot regression through the off-screen (OSMesa) renderer: each case renders a fixed
// view and compares it with tests/ui/golden/<case>.png within a small per-pixel tolerance. On a
// mismatch the actual image and a diff (differences in red) are written next to the build's
// tests/ui/screenshots/ and named in the failure message.
//
// Regenerate the goldens after an intended visual change (then look at them!):
//   ATTACHE_UPDATE_GOLDENS=1 ctest --test-dir build -R ScreenshotTest

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "tests/ui/screenshot_fixtures.h"
#include "ui/camera.h"
#include "ui/distance_backend.h"
#include "ui/image.h"
#include "ui/offscreen_renderer.h"
#include "ui/plan_file.h"
#include "ui/view_content.h"

namespace attache::ui {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 480, kHeight = 360;  // [px]
// llvmpipe is deterministic on one machine; Mesa versions differ in rasterisation details at
// edges, so a channel may move by this much and this share of pixels may move further.
constexpr int kChannelTolerance = 24;
constexpr double kMaxDifferingFraction = 0.004;

bool updating_goldens() {
  const char* v = std::getenv("ATTACHE_UPDATE_GOLDENS");
  return v && *v && std::string(v) != "0";
}

class ScreenshotTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { offscreen_ = std::make_unique<OffscreenRenderer>(); }
  static void TearDownTestSuite() { offscreen_.reset(); }

  /// Renders `view` of the painter's scene through camera preset `camera`.
  Image render(ScenePainter& painter, const ViewContent& view, const std::string& camera) {
    const Camera cam = camera_preset(camera, painter.scene(), painter.focus_bounds(view.state),
                                     double(kWidth) / kHeight);
    FrameContent frame;
    compose_frame(painter, view, frame);
    return offscreen_->render(frame, cam, kWidth, kHeight,
                              render_options_for(painter.bounds(view.state)));
  }

  void expect_matches_golden(const Image& actual, const std::string& name) {
    const fs::path golden = fs::path(ATTACHE_GOLDEN_DIR) / (name + ".png");
    if (updating_goldens()) {
      write_png(actual, golden.string());
      std::cout << "updated " << golden << "\n";
      return;
    }
    ASSERT_TRUE(fs::exists(golden)) << golden << " is missing; regenerate with "
                                    << "ATTACHE_UPDATE_GOLDENS=1 ctest -R ScreenshotTest";
    const Image expected = read_png(golden.string());
    const ImageComparison cmp = compare_images(actual, expected, kChannelTolerance);
    const bool ok = cmp.same_size && cmp.differing_fraction <= kMaxDifferingFraction;
    if (!ok) {
      fs::create_directories(ATTACHE_SCREENSHOT_OUT);
      const fs::path out = fs::path(ATTACHE_SCREENSHOT_OUT) / (name + "_actual.png");
      write_png(actual, out.string());
      std::string diff_note;
      if (!cmp.diff.empty()) {
        const fs::path diff = fs::path(ATTACHE_SCREENSHOT_OUT) / (name + "_diff.png");
        write_png(cmp.diff, diff.string());
        diff_note = ", diff " + diff.string();
      }
      ADD_FAILURE() << name << ": " << cmp.differing_pixels << " pixels ("
                    << 100.0 * cmp.differing_fraction << " %) differ by more than "
                    << kChannelTolerance << " (max " << cmp.max_channel_difference << "); actual "
                    << out.string() << diff_note << ", golden " << golden;
    }
  }

  static std::unique_ptr<OffscreenRenderer> offscreen_;
};

std::unique_ptr<OffscreenRenderer> ScreenshotTest::offscreen_;

TEST_F(ScreenshotTest, TablesDefaultView) {
  auto scene = testing::load_bundled_scene("tables.yaml");
  ScenePainter painter(scene, offscreen_->renderer());
  ViewContent view;
  view.state = initial_world_state(*scene);
  expect_matches_golden(render(painter, view, "default"), "tables_default");
}

TEST_F(ScreenshotTest, DexterityBoardWithDistanceLines) {
  auto scene = testing::load_bundled_scene("dexterity_board.yaml");
  const auto distances = make_distance_backend(scene);
  ASSERT_TRUE(distances->available()) << distances->unavailable_reason();
  ScenePainter painter(scene, offscreen_->renderer());
  ViewContent view;
  view.state = initial_world_state(*scene);
  view.show_distances = true;
  view.distances = distances->distances(view.state);
  ASSERT_FALSE(view.distances.empty());
  view.distance_style.safety_distance = scene->options.safety_distance;
  view.distance_style.labels = true;
  view.scene_style.xray_statics = true;
  expect_matches_golden(render(painter, view, "overview"), "dexterity_board_distances");
}

// A plan.json the integrated planner wrote (attache-cli plan --scene scenes/tables.yaml --goal
// "(on red_box table2_p1)" --seed 1 --threads 1 --out ...): the middle of the put-down, the box
// in the gripper, with the step's trace and ghosts.
TEST_F(ScreenshotTest, MidTrajectoryOfAPlanStep) {
  auto scene = testing::load_bundled_scene("tables.yaml");
  auto plan = read_plan_file(
      std::string(ATTACHE_SOURCE_DIR) + "/tests/ui/data/tables_red_box_plan.json", scene);
  ASSERT_EQ(plan->num_steps(), 2);
  ScenePainter painter(scene, offscreen_->renderer());
  ViewContent view;
  const double t = plan->step_start(1) + 0.5 * plan->step_duration(1);
  view.state = plan->state_at(t);
  EXPECT_EQ(view.state.held, movable_index(*scene, "red_box"));
  view.plan = plan;
  view.trajectory_step = plan->step_at(t);
  ASSERT_EQ(view.trajectory_step, 1);
  expect_matches_golden(render(painter, view, "default"), "tables_mid_trajectory");
}

// The comparison itself must be able to fail: a frame with the arm elsewhere is not the golden.
TEST_F(ScreenshotTest, ComparisonDetectsAMovedArm) {
  if (updating_goldens()) GTEST_SKIP() << "updating goldens";
  auto scene = testing::load_bundled_scene("tables.yaml");
  auto plan = testing::demo_preview(scene);
  ScenePainter painter(scene, offscreen_->renderer());
  ViewContent view;
  view.state = plan->state_at(plan->step_start(1));  // arm at the reach pose
  const Image moved = render(painter, view, "default");
  const Image golden = read_png(std::string(ATTACHE_GOLDEN_DIR) + "/tables_default.png");
  const ImageComparison cmp = compare_images(moved, golden, kChannelTolerance);
  EXPECT_GT(cmp.differing_fraction, kMaxDifferingFraction);
}

}  // namespace
}  // namespace attache::ui
