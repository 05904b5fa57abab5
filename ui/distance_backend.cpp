// The distance backend of this build: the proximity engine's scene-level queries
// (proximity/distance_engine.h, our engine), reduced to what an operator can read — for each
// robot-side body its closest other body within reach, plus the overall minimum.

#include "ui/distance_backend.h"

#include <exception>
#include <limits>
#include <map>

#include "core/kinematics.h"
#include "proximity/distance_engine.h"

namespace attache::ui {

namespace {

/// Robot-environment pairs farther apart than this get no line; the minimum is still reported.
constexpr double kMaxLineDistance = 0.30;  // [m]

// Joint offset used to find the links that move with q.
constexpr double kMoveProbe = 0.05;  // [rad or m]

proximity::SceneState to_scene_state(const WorldState& state) {
  proximity::SceneState s;
  s.q = state.q;
  s.X_WO = state.X_WO;
  s.attached = state.held;
  s.X_TO = state.X_GO;  // both in the robot's tool link frame
  return s;
}

class EngineDistances final : public DistanceBackend {
 public:
  explicit EngineDistances(std::shared_ptr<const Scene> scene)
      : engine_(proximity::make_distance_engine(proximity::EngineKind::Ours, scene)) {
    // Links fixed to the base (the base itself) keep the same clearance to the fixed world
    // whatever the arm does; their lines (base to floor) would hide the arm's real minimum.
    const RobotModel& robot = *scene->robot;
    KinematicsData k0(robot), k1(robot);
    forward_kinematics(robot, scene->X_WR, scene->q_initial, k0);
    forward_kinematics(robot, scene->X_WR,
                       scene->q_initial + Eigen::VectorXd::Constant(robot.dof(), kMoveProbe), k1);
    for (const auto& b : engine_->bodies()) {
      const bool fixed = b.kind == proximity::BodyKind::RobotLink &&
                         k0.X_WL[b.index].isApprox(k1.X_WL[b.index], 1e-12);
      fixed_.push_back(fixed);
      static_.push_back(b.kind == proximity::BodyKind::Static);
    }
  }

  bool available() const override { return true; }
  std::string unavailable_reason() const override { return {}; }

  std::vector<DistanceSegment> distances(const WorldState& state) const override {
    const proximity::SceneState s = to_scene_state(state);
    const auto& bodies = engine_->bodies();
    // Lines go from each robot-side body to its nearest environment body: all pairs would be
    // a thicket, and the arm's links are always close to their neighbours.
    std::vector<proximity::PairDistance> pairs =
        engine_->all_distances(s, proximity::PairSet::RobotEnvironment, kMaxLineDistance);
    std::map<int, proximity::PairDistance> nearest;
    for (const auto& p : pairs) {
      if (ignored(p.body_a, p.body_b)) continue;
      auto it = nearest.find(p.body_a);
      if (it == nearest.end() || p.distance < it->second.distance) nearest[p.body_a] = p;
    }
    std::vector<DistanceSegment> out;
    out.reserve(nearest.size() + 1);
    for (const auto& [a, p] : nearest)
      out.push_back({bodies[p.body_a].name, bodies[p.body_b].name, p.p_W, p.q_W, p.distance});
    // The overall minimum (self pairs included) always has a line, wherever it is.
    const proximity::MinimumDistance m =
        engine_->minimum_distance(s, proximity::PairSet::Robot, proximity::QueryRequest::exact());
    if (m.body_a >= 0 && !ignored(m.body_a, m.body_b) && m.result.has_points &&
        m.result.distance < min_distance(out))
      out.push_back({bodies[m.body_a].name, bodies[m.body_b].name, m.result.p_W, m.result.q_W,
                     m.result.distance});
    return out;
  }

 private:
  bool ignored(int a, int b) const { return fixed_[a] && static_[b]; }

  std::unique_ptr<proximity::DistanceEngine> engine_;
  std::vector<bool> fixed_, static_;  // per engine body
};

class UnavailableDistances final : public DistanceBackend {
 public:
  explicit UnavailableDistances(std::string why) : why_(std::move(why)) {}
  bool available() const override { return false; }
  std::string unavailable_reason() const override { return why_; }
  std::vector<DistanceSegment> distances(const WorldState&) const override { return {}; }

 private:
  std::string why_;
};

}  // namespace

std::unique_ptr<DistanceBackend> make_distance_backend(std::shared_ptr<const Scene> scene) {
  if (!scene || !scene->robot)
    return std::make_unique<UnavailableDistances>("the scene has no robot");
  try {
    return std::make_unique<EngineDistances>(std::move(scene));
  } catch (const std::exception& e) {
    return std::make_unique<UnavailableDistances>(std::string("distance engine: ") + e.what());
  }
}

}  // namespace attache::ui
