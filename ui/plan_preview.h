#pragma once
// A plan as the viewer needs it: per symbolic step its joint trajectory and what it does to
// the objects (grasp at the end, release at the end, poses afterwards). Plain data, filled
// from the planner's output, so the viewer depends on no planner type. The preview answers
// "what does the world look like at time t" for the timeline.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/scene.h"
#include "ui/world_state.h"

namespace attache::ui {

struct TimedConfiguration {
  double t = 0;  ///< [s] from the start of the step
  Eigen::VectorXd q;
};

struct PlanStepPreview {
  std::string label;  ///< the symbolic action, e.g. "(pick-up red_box table1_p1 top)"
  /// Arm motion of the step, times non-decreasing from 0. Empty = the arm does not move.
  std::vector<TimedConfiguration> trajectory;
  std::string grasp_at_end;    ///< object the gripper takes during the step ("" = none)
  std::string release_at_end;  ///< object the gripper lets go of during the step
  /// Waypoint at which the grasp or release happens (a put-down releases at the placing
  /// configuration, then retreats); -1 = the last.
  int event_waypoint = -1;
  /// Object poses once the step is done (at least the released object's). Names not listed
  /// keep their pose.
  std::vector<std::pair<std::string, Isometry3>> object_poses_after;
};

/// Immutable after construction; const methods are thread-safe.
class PlanPreview {
 public:
  PlanPreview() = default;
  /// Checks the steps against the scene and precomputes the world at each step boundary.
  /// `source` names the origin in messages. Throws ParseError (unknown object, wrong
  /// configuration size, decreasing times, releasing an object that is not held).
  PlanPreview(std::shared_ptr<const Scene> scene, std::vector<PlanStepPreview> steps,
              const std::string& source = "plan");

  bool empty() const { return steps_.empty(); }
  const std::vector<PlanStepPreview>& steps() const { return steps_; }
  int num_steps() const { return static_cast<int>(steps_.size()); }
  /// Total duration [s]; steps without motion count kMinStepDuration so they can be scrubbed.
  double duration() const { return starts_.empty() ? 0.0 : starts_.back(); }
  double step_start(int k) const { return starts_[k]; }
  double step_duration(int k) const { return starts_[k + 1] - starts_[k]; }
  /// Step containing time t (clamped to the plan).
  int step_at(double t) const;
  /// The world at plan time t (clamped): arm interpolated along the current step, objects
  /// following the gripper while held.
  WorldState state_at(double t) const;
  /// The world when step k starts (k == num_steps(): after the last step).
  const WorldState& state_before(int k) const { return before_[k]; }
  /// Arm configuration at time `local_t` into step k (clamped), given its start state.
  Eigen::VectorXd configuration(int k, double local_t) const;

  static constexpr double kMinStepDuration = 0.5;  // [s]

 private:
  std::shared_ptr<const Scene> scene_;
  std::vector<PlanStepPreview> steps_;
  std::vector<double> starts_;      // size steps + 1
  std::vector<WorldState> before_;  // size steps + 1
};

}  // namespace attache::ui
