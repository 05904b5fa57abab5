#pragma once
// Which body pairs of a scene decide validity, and where each body is. Shared by the planner
// (to build pair sets per geometry group) and by ClearanceWorld implementations (to place
// bodies), so every backend agrees on what a pair means.

#include <vector>

#include "core/kinematics.h"
#include "core/scene.h"
#include "planner/motion/clearance_model.h"
#include "planner/motion/motion_bounds.h"

namespace attache::motion {

/// Links of the gripper: the tool link, every link below it, and links welded to it by fixed
/// joints. They may touch a grasped object (fingers close on it); no other link may.
std::vector<int> gripper_links(const RobotModel& robot);

/// The fingers: gripper links with geometry that are leaves of the gripper's link tree (other
/// than the tool frame), or every gripper link with geometry if the gripper has no such leaves.
/// They alone may touch the object being grasped during the final approach.
std::vector<int> finger_links(const RobotModel& robot);

/// Links that carry collision geometry.
std::vector<int> collision_links(const RobotModel& robot);

/// The pairs of the static roadmap: every collision link vs. every static object, and every
/// non-adjacent pair of collision links. These never change for a scene.
std::vector<BodyPair> static_pairs(const Scene& scene);

/// Every collision link vs. movable `m`, except links in `exempt_links`.
std::vector<BodyPair> movable_pairs(const Scene& scene, int m,
                                    const std::vector<int>& exempt_links = {});

/// The attached object vs. the statics (except `exempt_statics`, e.g. the support it is lifted
/// from or lowered onto) and vs. collision links that are not gripper links.
std::vector<BodyPair> attached_pairs(const Scene& scene,
                                     const std::vector<int>& exempt_statics = {});

/// The pairs whose bodies can move relative to each other (non-zero motion weights). Pairs of
/// bodies that are rigidly fixed to each other (e.g. the robot base vs. the floor it stands on)
/// cannot be changed by any motion and are left out of planning.
std::vector<BodyPair> moving_pairs(const std::vector<BodyPair>& pairs, const MotionBounds& bounds);

/// The attached object vs. movable `m`.
std::vector<BodyPair> attached_movable_pairs(int m);

/// World pose of a body. Links read `kin` (forward_kinematics done); Attached uses
/// state.attached and the attachment link's pose; Movable reads state.X_WM.
Isometry3 body_pose(const Scene& scene, const GeometryState& state, const KinematicsData& kin,
                    const BodyId& body);

/// The body's mesh in its own frame (link frame for links, object frame otherwise).
const TriangleMesh& body_mesh(const Scene& scene, const GeometryState& state, const BodyId& body);

/// GeometryState of a scene as loaded: every movable at its initial pose, nothing attached.
GeometryState initial_geometry(const Scene& scene);

}  // namespace attache::motion
