#include "planner/integrated/geometric_validator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/kinematics.h"
#include "planner/motion/scene_bodies.h"
#include "proximity/distance_engine.h"

namespace attache::integrated {
namespace {

using Clock = std::chrono::steady_clock;
using proximity::Body;
using proximity::BodyKind;

std::string mm(double metres) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f mm", metres * 1000.0);
  return buf;
}

std::string step_label(std::size_t k, const StepGeometry& s) {
  std::string label = "step " + std::to_string(k + 1) + " (" + s.action;
  for (const std::string& a : s.args) label += " " + a;
  return label + ")";
}

}  // namespace

GeometricValidator::GeometricValidator(std::shared_ptr<const Scene> scene)
    : scene_(std::move(scene)),
      encoding_(*scene_),
      engine_(proximity::make_distance_engine(proximity::EngineKind::Fcl, scene_)),
      gripper_links_(motion::gripper_links(*scene_->robot)) {}

GeometricValidator::~GeometricValidator() = default;

GeometricValidation GeometricValidator::validate(const PlanGeometry& plan) const {
  const auto t0 = Clock::now();
  GeometricValidation out;
  const Scene& scene = *scene_;
  const double safety = scene.options.safety_distance;
  const std::vector<Body>& bodies = engine_->bodies();
  auto ws = engine_->make_workspace();
  std::vector<proximity::PairDistance> pairs;

  std::vector<Isometry3> world = plan.X_WM_initial;
  std::vector<int> last_place(scene.movables.size(), -1);
  for (std::size_t m = 0; m < scene.movables.size(); ++m)
    last_place[m] = encoding_.initial_place(static_cast<int>(m));
  std::string held_grasp;
  KinematicsData kin(*scene.robot);

  const auto is_gripper = [&](const Body& b) {
    return b.kind == BodyKind::RobotLink &&
           std::find(gripper_links_.begin(), gripper_links_.end(), b.index) != gripper_links_.end();
  };
  const auto fail = [&](std::size_t k, const StepGeometry& s, double t, const std::string& why) {
    out.valid = false;
    out.failed_step = static_cast<int>(k);
    char buf[48];
    std::snprintf(buf, sizeof buf, " t=%.3f s: ", t);
    out.reason = step_label(k, s) + buf + why;
  };

  for (std::size_t k = 0; k < plan.steps.size() && out.valid; ++k) {
    const StepGeometry& s = plan.steps[k];
    if (s.args.size() != 3) {
      fail(k, s, 0, "malformed step");
      break;
    }
    const int m = encoding_.find_movable(s.args[0]);
    const int place = encoding_.find_place(s.args[1]);
    if (m < 0 || place < 0) {
      fail(k, s, 0, "names an object the scene does not have");
      break;
    }
    if (s.status != "success" || s.q.empty()) {
      fail(k, s, 0, "has no trajectory (" + s.status + ": " + s.message + ")");
      break;
    }
    const bool transfer = s.action == "put-down";
    const int release =
        transfer ? (s.release_index >= 0 ? s.release_index : static_cast<int>(s.q.size()) - 1)
                 : static_cast<int>(s.q.size());
    Isometry3 X_TO = Isometry3::Identity();
    if (transfer) {
      const Grasp* g = scene.movables[m].find_grasp(held_grasp);
      if (g == nullptr) {
        fail(k, s, 0, "puts down '" + s.args[0] + "' but the hand does not hold it");
        break;
      }
      X_TO = g->X_OG.inverse();
    }
    const Vec3 p_start = world[m].translation();
    const Vec3 p_goal =
        s.X_WM_after.size() > static_cast<std::size_t>(m) ? s.X_WM_after[m].translation() : p_start;
    const int support_from = encoding_.places()[last_place[m]].support;
    const int support_to = encoding_.places()[place].support;

    proximity::SceneState state;
    state.X_WO = world;
    const auto check_sample = [&](const Eigen::VectorXd& q, bool attached, double t) -> bool {
      state.q = q;
      state.attached = attached ? m : -1;
      state.X_TO = X_TO;
      if (attached) {
        forward_kinematics(*scene.robot, scene.X_WR, q, kin);
        state.X_WO[m] = kin.X_WL[scene.robot->tool_link()] * X_TO;
      } else {
        state.X_WO[m] = transfer ? s.X_WM_after[m] : world[m];
      }
      engine_->all_distances(state, proximity::PairSet::Robot, safety + kClearanceRange, *ws,
                             pairs);
      ++out.samples;
      out.pair_distances += static_cast<long>(pairs.size());
      for (const proximity::PairDistance& d : pairs) {
        const Body& a = bodies[d.body_a];
        const Body& b = bodies[d.body_b];
        const bool b_is_target = b.kind == BodyKind::Movable && b.index == m;
        const bool a_is_target = a.kind == BodyKind::Movable && a.index == m;
        if (!attached && is_gripper(a) && b_is_target) {
          if (d.intersecting) {
            fail(k, s, t, a.name + " touches " + b.name + " it grasps or released");
            return false;
          }
          continue;
        }
        if (attached && (a_is_target || b_is_target)) {
          const Body& other = a_is_target ? b : a;
          if (other.kind == BodyKind::Static &&
              (other.index == support_from || other.index == support_to)) {
            const Vec3 p = state.X_WO[m].translation();
            if ((p - p_start).norm() <= kContactZone || (p - p_goal).norm() <= kContactZone)
              continue;
          }
        }
        out.min_clearance = std::min(out.min_clearance, d.distance);
        if (d.intersecting || d.distance < safety - kTolerance) {
          fail(k, s, t,
               a.name + " and " + b.name +
                   (d.intersecting ? " collide" : " are " + mm(d.distance) + " apart") +
                   " (safety distance " + mm(safety) + ")");
          return false;
        }
      }
      return true;
    };

    bool ok = check_sample(s.q[0], transfer && 0 < release + 1, s.t.empty() ? 0 : s.t[0]);
    for (std::size_t i = 0; ok && i + 1 < s.q.size(); ++i) {
      const Eigen::VectorXd& a = s.q[i];
      const Eigen::VectorXd& b = s.q[i + 1];
      const double delta = (b - a).cwiseAbs().maxCoeff();
      const int n = std::max(1, static_cast<int>(std::ceil(delta / kMaxJointStep)));
      const bool attached = transfer && static_cast<int>(i) < release;
      const double ta = i < s.t.size() ? s.t[i] : 0, tb = i + 1 < s.t.size() ? s.t[i + 1] : ta;
      for (int j = 1; ok && j <= n; ++j) {
        const double f = static_cast<double>(j) / n;
        ok = check_sample(a + f * (b - a), attached, ta + f * (tb - ta));
      }
    }
    if (!ok) break;

    // The world as this step leaves it.
    if (s.X_WM_after.size() == world.size()) world = s.X_WM_after;
    held_grasp = s.held_grasp_after;
    if (transfer) last_place[m] = place;
  }
  out.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return out;
}

}  // namespace attache::integrated
