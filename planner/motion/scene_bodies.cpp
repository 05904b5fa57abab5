#include "planner/motion/scene_bodies.h"

#include <algorithm>
#include <cassert>

namespace attache::motion {

namespace {

bool contains(const std::vector<int>& v, int x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

}  // namespace

std::vector<int> gripper_links(const RobotModel& robot) {
  const int tool = robot.tool_link();
  if (tool < 0) return {};
  // Climb fixed joints to the root of the tool's rigid group (e.g. tool0 -> hand), then take that
  // root and everything below it.
  int root = tool;
  while (robot.links()[root].parent_joint >= 0) {
    const Joint& j = robot.joints()[robot.links()[root].parent_joint];
    if (j.type != JointType::Fixed) break;
    root = j.parent_link;
  }
  std::vector<int> result{root};
  // Links are stored parents-before-children, so one forward sweep collects the subtree.
  for (int l = root + 1; l < static_cast<int>(robot.links().size()); ++l) {
    const int pj = robot.links()[l].parent_joint;
    if (pj >= 0 && contains(result, robot.joints()[pj].parent_link)) result.push_back(l);
  }
  return result;
}

std::vector<int> finger_links(const RobotModel& robot) {
  const std::vector<int> hand = gripper_links(robot);
  std::vector<int> has_child(robot.links().size(), 0);
  for (const Joint& j : robot.joints()) has_child[j.parent_link] = 1;
  std::vector<int> fingers, with_geometry;
  for (int l : hand) {
    if (robot.links()[l].collision_L.empty()) continue;
    with_geometry.push_back(l);
    if (!has_child[l] && l != robot.tool_link()) fingers.push_back(l);
  }
  return fingers.empty() ? with_geometry : fingers;
}

std::vector<BodyPair> moving_pairs(const std::vector<BodyPair>& pairs, const MotionBounds& bounds) {
  std::vector<BodyPair> result;
  for (const BodyPair& p : pairs) {
    if (bounds.pair_weights(p).maxCoeff() > 0) result.push_back(p);
  }
  return result;
}

std::vector<int> collision_links(const RobotModel& robot) {
  std::vector<int> result;
  for (int l = 0; l < static_cast<int>(robot.links().size()); ++l) {
    if (!robot.links()[l].collision_L.empty()) result.push_back(l);
  }
  return result;
}

std::vector<BodyPair> static_pairs(const Scene& scene) {
  const RobotModel& robot = *scene.robot;
  const std::vector<int> links = collision_links(robot);
  std::vector<BodyPair> pairs;
  for (int l : links) {
    for (int s = 0; s < static_cast<int>(scene.statics.size()); ++s) {
      if (scene.statics[s].mesh_O.empty()) continue;
      pairs.push_back({{BodyKind::Link, l}, {BodyKind::Static, s}});
    }
  }
  for (std::size_t i = 0; i < links.size(); ++i) {
    for (std::size_t k = i + 1; k < links.size(); ++k) {
      if (robot.adjacent(links[i], links[k])) continue;
      pairs.push_back({{BodyKind::Link, links[i]}, {BodyKind::Link, links[k]}});
    }
  }
  return pairs;
}

std::vector<BodyPair> movable_pairs(const Scene& scene, int m,
                                    const std::vector<int>& exempt_links) {
  std::vector<BodyPair> pairs;
  if (scene.movables[m].mesh_O.empty()) return pairs;
  for (int l : collision_links(*scene.robot)) {
    if (contains(exempt_links, l)) continue;
    pairs.push_back({{BodyKind::Link, l}, {BodyKind::Movable, m}});
  }
  return pairs;
}

std::vector<BodyPair> attached_pairs(const Scene& scene, const std::vector<int>& exempt_statics) {
  std::vector<BodyPair> pairs;
  const BodyId held{BodyKind::Attached, 0};
  for (int s = 0; s < static_cast<int>(scene.statics.size()); ++s) {
    if (contains(exempt_statics, s) || scene.statics[s].mesh_O.empty()) continue;
    pairs.push_back({held, {BodyKind::Static, s}});
  }
  const std::vector<int> hand = gripper_links(*scene.robot);
  for (int l : collision_links(*scene.robot)) {
    if (contains(hand, l)) continue;
    pairs.push_back({held, {BodyKind::Link, l}});
  }
  return pairs;
}

std::vector<BodyPair> attached_movable_pairs(int m) {
  return {{{BodyKind::Attached, 0}, {BodyKind::Movable, m}}};
}

Isometry3 body_pose(const Scene& scene, const GeometryState& state, const KinematicsData& kin,
                    const BodyId& body) {
  switch (body.kind) {
    case BodyKind::Link:
      return kin.X_WL[body.index];
    case BodyKind::Static:
      return scene.statics[body.index].X_WO;
    case BodyKind::Movable:
      return state.X_WM[body.index];
    case BodyKind::Attached:
      assert(state.attached);
      return kin.X_WL[state.attached->link] * state.attached->X_LO;
  }
  return Isometry3::Identity();
}

const TriangleMesh& body_mesh(const Scene& scene, const GeometryState& state, const BodyId& body) {
  switch (body.kind) {
    case BodyKind::Link:
      return scene.robot->links()[body.index].collision_L;
    case BodyKind::Static:
      return scene.statics[body.index].mesh_O;
    case BodyKind::Movable:
      return scene.movables[body.index].mesh_O;
    case BodyKind::Attached:
      break;
  }
  assert(state.attached);
  return scene.movables[state.attached->movable].mesh_O;
}

GeometryState initial_geometry(const Scene& scene) {
  GeometryState state;
  for (const MovableObject& m : scene.movables) state.X_WM.push_back(m.X_WO);
  return state;
}

}  // namespace attache::motion
