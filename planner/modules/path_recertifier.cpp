#include "planner/modules/path_recertifier.h"

#include <algorithm>

#include "planner/motion/edge_certifier.h"
#include "planner/motion/motion_bounds.h"
#include "planner/motion/scene_bodies.h"

namespace attache::manipulation {

PathRecertifier::PathRecertifier(std::shared_ptr<const Scene> scene,
                                 std::shared_ptr<const motion::ClearanceWorld> world)
    : scene_(std::move(scene)), world_(std::move(world)) {}

bool PathRecertifier::certify(const std::vector<Eigen::VectorXd>& path, int release_index,
                              const motion::WorldState& world, const std::vector<int>& moved,
                              std::uint64_t* configurations) const {
  std::uint64_t spent = 0;
  const auto done = [&](bool ok) {
    if (configurations) *configurations = spent;
    return ok;
  };
  if (path.empty()) return done(false);
  if (moved.empty()) return done(true);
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
    if (grasp == nullptr) return done(false);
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
    if (!certify_range(path, 0, carried_end, pairs, carried, spent)) return done(false);
    // After the release the object stands where the original call put it, as then; only the
    // robot's pairs with the moved movables remain.
    if (carried_end == last) return done(true);
  }
  return done(certify_range(path, carried_end, last, robot_pairs, geometry, spent));
}

bool PathRecertifier::certify_range(const std::vector<Eigen::VectorXd>& path, std::size_t begin,
                                    std::size_t end, std::vector<motion::BodyPair> pairs,
                                    const motion::GeometryState& geometry,
                                    std::uint64_t& configurations) const {
  if (pairs.empty()) return true;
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
  bool ok = true;
  if (begin == end) {  // a single configuration: its validity
    std::vector<double> eta;
    ok = certifier.clearance(*query, path[begin], 0.0, eta, stats);
  }
  for (std::size_t i = begin; ok && i < end; ++i) {
    query->reset_warm_start();
    ok = certifier.certify(*query, path[i], path[i + 1], stats) == motion::EdgeStatus::Free;
  }
  configurations += stats.configurations;
  return ok;
}

}  // namespace attache::manipulation
