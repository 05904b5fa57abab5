#include "planner/modules/path_recertifier.h"

#include <algorithm>

#include "planner/motion/edge_certifier.h"
#include "planner/motion/motion_bounds.h"
#include "planner/motion/scene_bodies.h"

namespace attache::manipulation {

PathRecertifier::PathRecertifier(std::shared_ptr<const Scene> scene,
                                 std::shared_ptr<const motion::ClearanceWorld> world)
    : scene_(std::move(scene)), world_(std::move(world)) {}

PathRecertifier::Outcome PathRecertifier::certify(
    const std::vector<Eigen::VectorXd>& path, int release_index, const motion::WorldState& world,
    const std::vector<int>& moved, const motion::PlanControl& control,
    std::uint64_t max_configurations, std::uint64_t* configurations) const {
  std::uint64_t spent = 0;
  const auto done = [&](Outcome outcome) {
    if (configurations) *configurations = spent;
    return outcome;
  };
  if (path.empty()) return done(Outcome::Refused);
  if (moved.empty()) return done(Outcome::Certified);
  const std::size_t last = path.size() - 1;
  motion::GeometryState geometry;
  geometry.X_WM = world.X_WM;
  std::vector<motion::BodyPair> robot_pairs;
  for (int k : moved) {
    const auto p = motion::movable_pairs(*scene_, k);
    robot_pairs.insert(robot_pairs.end(), p.begin(), p.end());
  }
  std::size_t carried_end = 0;  // path[0..carried_end] carries the held object
  if (world.held >= 0) {
    carried_end = release_index < 0 ? last : std::min<std::size_t>(release_index, last);
    const MovableObject& held = scene_->movables[world.held];
    const Grasp* grasp = held.find_grasp(world.held_grasp);
    if (grasp == nullptr) return done(Outcome::Refused);
    motion::Attachment att;
    att.movable = world.held;
    att.link = scene_->robot->tool_link();
    att.X_LO = grasp->X_OG.inverse();  // the tool link frame is the grasp frame G
    motion::GeometryState carried = geometry;
    carried.attached = att;
    std::vector<motion::BodyPair> pairs = robot_pairs;
    for (int k : moved) {
      const auto p = motion::attached_movable_pairs(k);
      pairs.insert(pairs.end(), p.begin(), p.end());
    }
    const Outcome held_part =
        certify_range(path, 0, carried_end, pairs, carried, control, max_configurations, spent);
    if (held_part != Outcome::Certified) return done(held_part);
    // After the release the object stands where the original call put it, as then; only the
    // robot's pairs with the moved movables remain.
    if (carried_end == last) return done(Outcome::Certified);
  }
  return done(certify_range(path, carried_end, last, robot_pairs, geometry, control,
                            max_configurations, spent));
}

PathRecertifier::Outcome PathRecertifier::certify_range(const std::vector<Eigen::VectorXd>& path,
                                                        std::size_t begin, std::size_t end,
                                                        std::vector<motion::BodyPair> pairs,
                                                        const motion::GeometryState& geometry,
                                                        const motion::PlanControl& control,
                                                        std::uint64_t max_configurations,
                                                        std::uint64_t& configurations) const {
  if (pairs.empty()) return Outcome::Certified;
  if (control.should_stop()) return Outcome::Stopped;
  const RobotModel& robot = *scene_->robot;
  std::unique_ptr<motion::MotionBounds> bounds;
  if (geometry.attached) {
    bounds = std::make_unique<motion::MotionBounds>(
        robot, geometry.attached, &scene_->movables[geometry.attached->movable].mesh_O);
  } else {
    bounds = std::make_unique<motion::MotionBounds>(robot);
  }
  const std::unique_ptr<motion::ClearanceModel> model =
      world_->make_model(std::move(pairs), geometry);
  const double s = scene_->options.safety_distance;
  const motion::EdgeCertifier certifier(*model, *bounds, s);
  const std::unique_ptr<motion::ClearanceQuery> query = model->new_query();
  motion::CertifierStats stats;
  const auto spent = [&] { return configurations + stats.configurations; };
  const auto finish = [&](Outcome outcome) {
    configurations += stats.configurations;
    return outcome;
  };
  std::vector<double> eta_a, eta_b;
  if (begin == end) {  // a single configuration: its validity
    return finish(certifier.clearance(*query, path[begin], 0.0, eta_a, stats) ? Outcome::Certified
                                                                              : Outcome::Refused);
  }
  for (std::size_t i = begin; i < end; ++i) {
    if (i > begin && control.should_stop()) return finish(Outcome::Stopped);
    if (spent() >= max_configurations) return finish(Outcome::Stopped);
    query->reset_warm_start();
    // EdgeCertifier::certify(query, a, b, stats) with the midpoints bounded by what is left of
    // the work limit: the end clearances resolved up to the largest motion any pair makes.
    const double margin = certifier.max_motion_bound((path[i + 1] - path[i]).cwiseAbs());
    if (!certifier.clearance(*query, path[i], margin, eta_a, stats) ||
        !certifier.clearance(*query, path[i + 1], margin, eta_b, stats))
      return finish(Outcome::Refused);
    const std::uint64_t left = max_configurations - std::min(max_configurations, spent());
    const int limit = static_cast<int>(
        std::min<std::uint64_t>(left, motion::EdgeCertifier::kMaxEvaluationsPerEdge));
    const motion::EdgeStatus status =
        certifier.certify(*query, path[i], path[i + 1], eta_a, eta_b, stats, limit);
    if (status == motion::EdgeStatus::Free) continue;
    // Unproven because the work limit (not the per-edge valve) cut it: nothing is proven.
    if (status == motion::EdgeStatus::Unproven &&
        limit < motion::EdgeCertifier::kMaxEvaluationsPerEdge)
      return finish(Outcome::Stopped);
    return finish(Outcome::Refused);
  }
  return finish(Outcome::Certified);
}

}  // namespace attache::manipulation
