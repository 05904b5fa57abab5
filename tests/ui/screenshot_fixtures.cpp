#include "tests/ui/screenshot_fixtures.h"

#include <algorithm>
#include <vector>

#include "core/robot_model.h"
#include "core/scene_loader.h"

namespace attache::ui::testing {

namespace {
constexpr int kWaypoints = 5;
// Reach forward and down towards the front table: shoulder and elbow open, wrist turned.
const double kReachOffset[] = {0.35, 0.75, 0.2, -0.55, 0.3, 0.4, 0.8};
}  // namespace

std::shared_ptr<const Scene> load_bundled_scene(const std::string& file) {
  return std::make_shared<const Scene>(
      load_scene(std::string(ATTACHE_SOURCE_DIR) + "/scenes/" + file));
}

std::shared_ptr<const PlanPreview> demo_preview(std::shared_ptr<const Scene> scene) {
  const RobotModel& robot = *scene->robot;
  const Eigen::VectorXd q0 = scene->q_initial;
  Eigen::VectorXd q1 = q0;
  for (int i = 0; i < robot.dof(); ++i) {
    const double offset = i < int(std::size(kReachOffset)) ? kReachOffset[i] : 0.0;
    q1[i] = std::clamp(q0[i] + offset, robot.lower_limits()[i], robot.upper_limits()[i]);
  }
  auto motion = [](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    std::vector<TimedConfiguration> out;
    for (int k = 0; k < kWaypoints; ++k) {
      const double s = double(k) / (kWaypoints - 1);
      out.push_back({s * kDemoStepSeconds, a + s * (b - a)});
    }
    return out;
  };
  std::vector<PlanStepPreview> steps(2);
  steps[0].label = "(demo-reach)";
  steps[0].trajectory = motion(q0, q1);
  steps[1].label = "(demo-return)";
  steps[1].trajectory = motion(q1, q0);
  return std::make_shared<const PlanPreview>(scene, std::move(steps), "demo preview");
}

}  // namespace attache::ui::testing
