#include "ui/plan_preview.h"

#include <algorithm>
#include <cassert>

#include "core/error.h"
#include "core/kinematics.h"

namespace attache::ui {

namespace {

[[noreturn]] void fail(const std::string& source, int step, const std::string& message) {
  throw ParseError(SourceLocation{source, 0, 0},
                   "step " + std::to_string(step + 1) + ": " + message);
}

int event_index(const PlanStepPreview& step) {
  return step.event_waypoint >= 0 ? step.event_waypoint
                                  : static_cast<int>(step.trajectory.size()) - 1;
}

}  // namespace

PlanPreview::PlanPreview(std::shared_ptr<const Scene> scene, std::vector<PlanStepPreview> steps,
                         const std::string& source)
    : scene_(std::move(scene)), steps_(std::move(steps)) {
  assert(scene_ && scene_->robot);
  const Scene& s = *scene_;
  const int dof = s.robot->dof();
  KinematicsData kin(*s.robot);
  WorldState state = initial_world_state(s);
  starts_.push_back(0.0);
  before_.push_back(state);
  for (int k = 0; k < num_steps(); ++k) {
    const PlanStepPreview& step = steps_[k];
    double previous_t = 0;
    for (const auto& w : step.trajectory) {
      if (w.q.size() != dof) {
        fail(source, k,
             "configuration has " + std::to_string(w.q.size()) + " values, the robot " +
                 std::to_string(dof) + " joints");
      }
      if (w.t < previous_t) fail(source, k, "trajectory times decrease");
      previous_t = w.t;
    }
    const double motion = step.trajectory.empty() ? 0.0 : step.trajectory.back().t;
    starts_.push_back(starts_.back() + std::max(motion, kMinStepDuration));

    // The world after the step: release and grasp where they happen, poses, then the arm
    // where the motion ended.
    if (step.event_waypoint >= static_cast<int>(step.trajectory.size()))
      fail(source, k, "grasp/release waypoint beyond the trajectory");
    if (!step.trajectory.empty()) state.q = step.trajectory[event_index(step)].q;
    forward_kinematics(*s.robot, s.X_WR, state.q, kin);
    if (!step.release_at_end.empty()) {
      const int i = movable_index(s, step.release_at_end);
      if (i < 0) fail(source, k, "unknown object '" + step.release_at_end + "'");
      if (state.held != i)
        fail(source, k, "releases '" + step.release_at_end + "', which is not held");
      release_object(s, state, kin);
    }
    for (const auto& [name, X_WO] : step.object_poses_after) {
      const int i = movable_index(s, name);
      if (i < 0) fail(source, k, "unknown object '" + name + "'");
      if (i == state.held) continue;  // a held object's pose follows the gripper
      state.X_WO[i] = X_WO;
    }
    if (!step.grasp_at_end.empty()) {
      const int i = movable_index(s, step.grasp_at_end);
      if (i < 0) fail(source, k, "unknown object '" + step.grasp_at_end + "'");
      if (state.holding() && state.held != i) {
        fail(source, k,
             "grasps '" + step.grasp_at_end + "' while holding '" + s.movables[state.held].name +
                 "'");
      }
      grasp_object(s, state, kin, i);
    }
    if (!step.trajectory.empty()) state.q = step.trajectory.back().q;
    before_.push_back(state);
  }
}

int PlanPreview::step_at(double t) const {
  if (steps_.empty()) return -1;
  // Last step whose start is <= t.
  const auto it = std::upper_bound(starts_.begin(), starts_.end() - 1, t);
  return std::clamp(static_cast<int>(it - starts_.begin()) - 1, 0, num_steps() - 1);
}

Eigen::VectorXd PlanPreview::configuration(int k, double local_t) const {
  assert(k >= 0 && k < num_steps());
  const auto& traj = steps_[k].trajectory;
  if (traj.empty()) return before_[k].q;
  if (local_t <= traj.front().t) return traj.front().q;
  if (local_t >= traj.back().t) return traj.back().q;
  const auto it = std::upper_bound(traj.begin(), traj.end(), local_t,
                                   [](double t, const TimedConfiguration& w) { return t < w.t; });
  const TimedConfiguration& b = *it;
  const TimedConfiguration& a = *(it - 1);
  const double span = b.t - a.t;
  const double u = span > 0 ? (local_t - a.t) / span : 1.0;
  return a.q + u * (b.q - a.q);
}

WorldState PlanPreview::state_at(double t) const {
  if (steps_.empty()) return scene_ ? initial_world_state(*scene_) : WorldState{};
  if (t >= duration()) return before_.back();
  const int k = step_at(t);
  const PlanStepPreview& step = steps_[k];
  const bool changes_hand = !step.grasp_at_end.empty() || !step.release_at_end.empty();
  // After the grasp/release waypoint the hand (and object poses) are as after the step.
  const bool after_event = changes_hand && !step.trajectory.empty() &&
                           t - starts_[k] >= step.trajectory[event_index(step)].t;
  WorldState state = after_event ? before_[k + 1] : before_[k];
  state.q = configuration(k, t - starts_[k]);
  return state;
}

}  // namespace attache::ui
