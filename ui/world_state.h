#pragma once
// The part of a scene that changes while a plan runs or the operator moves the arm: the arm's
// configuration, where each movable object is, and which one (if any) the gripper holds.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/kinematics.h"
#include "core/scene.h"

namespace attache::ui {

struct WorldState {
  Eigen::VectorXd q;            ///< arm configuration, size robot dof
  std::vector<Isometry3> X_WO;  ///< per movable object, index-aligned with Scene::movables
  int held = -1;                ///< index of the object in the gripper, -1 = none
  Isometry3 X_GO = Isometry3::Identity();  ///< held object in the tool frame G

  bool holding() const { return held >= 0; }
};

/// The scene as loaded: q_initial, every movable at its file pose, hand empty.
WorldState initial_world_state(const Scene& scene);

/// World pose of movable `i` in `state`: its stored pose, or following the tool when held.
/// `kin` must hold forward kinematics of state.q (forward_kinematics was called with it).
Isometry3 object_pose(const Scene& scene, const WorldState& state, const KinematicsData& kin,
                      int i);

/// Makes the gripper hold movable `i` rigidly from now on, keeping its current world pose
/// (computes X_GO from the tool pose in `kin`).
void grasp_object(const Scene& scene, WorldState& state, const KinematicsData& kin, int i);

/// Releases the held object where it currently is (no-op with an empty hand).
void release_object(const Scene& scene, WorldState& state, const KinematicsData& kin);

/// Index of the movable named `name`, -1 if there is none.
int movable_index(const Scene& scene, const std::string& name);

}  // namespace attache::ui
