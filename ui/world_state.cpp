#include "ui/world_state.h"

#include <cassert>

namespace attache::ui {

WorldState initial_world_state(const Scene& scene) {
  WorldState s;
  s.q = scene.q_initial;
  s.X_WO.reserve(scene.movables.size());
  for (const auto& m : scene.movables) s.X_WO.push_back(m.X_WO);
  return s;
}

Isometry3 object_pose(const Scene& scene, const WorldState& state, const KinematicsData& kin,
                      int i) {
  assert(i >= 0 && i < static_cast<int>(state.X_WO.size()));
  if (i != state.held) return state.X_WO[i];
  return kin.X_WL[scene.robot->tool_link()] * state.X_GO;
}

void grasp_object(const Scene& scene, WorldState& state, const KinematicsData& kin, int i) {
  assert(i >= 0 && i < static_cast<int>(state.X_WO.size()));
  release_object(scene, state, kin);
  const Isometry3& X_WG = kin.X_WL[scene.robot->tool_link()];
  state.X_GO = X_WG.inverse() * state.X_WO[i];
  state.held = i;
}

void release_object(const Scene& scene, WorldState& state, const KinematicsData& kin) {
  if (!state.holding()) return;
  state.X_WO[state.held] = object_pose(scene, state, kin, state.held);
  state.held = -1;
  state.X_GO = Isometry3::Identity();
}

int movable_index(const Scene& scene, const std::string& name) {
  for (std::size_t i = 0; i < scene.movables.size(); ++i)
    if (scene.movables[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace attache::ui
