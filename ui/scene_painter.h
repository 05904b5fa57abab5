#pragma once
// Turns a scene and a world state into frame content: static objects, the robot posed by
// forward kinematics, movable objects (the held one riding in the gripper), place markers.

#include <memory>
#include <string>
#include <vector>

#include "core/kinematics.h"
#include "core/scene.h"
#include "ui/frame_content.h"
#include "ui/renderer.h"
#include "ui/world_state.h"

namespace attache::ui {

struct SceneStyle {
  /// Static objects translucent, so what happens inside the dexterity cubes stays visible
  /// (the paper's Fig. 3 renders walls and ceilings that way).
  bool xray_statics = false;
  float xray_alpha = 0.3f;
  /// Subtle markers on every place; highlighted places are always drawn, brightly.
  bool place_markers = true;
  std::vector<std::string> highlighted_places;
  std::vector<std::string> highlighted_objects;
  bool object_labels = false;
  bool place_labels = false;
};

/// Owns the GPU meshes of one scene in one Renderer and per-painter FK scratch, so it is not
/// thread-safe; use it on the renderer's thread. The scene must not change while painted.
class ScenePainter {
 public:
  static constexpr double kPlaceMarkerMinRadius = 0.03;  // [m]
  static constexpr double kPlaceMarkerMaxRadius = 0.12;  // [m]

  /// Uploads every link, static and movable mesh (GL context current).
  ScenePainter(std::shared_ptr<const Scene> scene, Renderer& renderer);

  const Scene& scene() const { return *scene_; }
  const std::shared_ptr<const Scene>& scene_ptr() const { return scene_; }

  /// Everything of the scene in `state`.
  void paint(const WorldState& state, const SceneStyle& style, FrameContent& out);
  /// Only the moving part of the robot (and what it holds) at `state`, as a translucent ghost
  /// tinted `tint`; links fixed to the base are left out.
  void paint_ghost(const WorldState& state, const Rgba& tint, FrameContent& out);

  /// Forward kinematics of q (valid until the next call on this painter).
  const KinematicsData& kinematics(const Eigen::VectorXd& q);
  /// Tool frame G in world at q.
  Isometry3 tool_pose(const Eigen::VectorXd& q);
  /// World box of statics, movables in `state` and the robot at state.q.
  Aabb bounds(const WorldState& state);
  /// bounds() without ground slabs (thin statics at the bottom of the scene): what a camera
  /// should frame, so a large floor does not shrink the robot and tables to a corner.
  Aabb focus_bounds(const WorldState& state);

  /// Statics thinner than this whose top lies this close to the scene's bottom are ground.
  static constexpr double kGroundSlabMaxThickness = 0.05;  // [m]

 private:
  void paint_robot(const KinematicsData& kin, bool ghost, const Rgba& tint,
                   FrameContent& out) const;

  std::shared_ptr<const Scene> scene_;
  Renderer& renderer_;
  KinematicsData kin_;
  std::vector<MeshHandle> link_meshes_;     // per robot link (invalid for empty links)
  std::vector<bool> link_moves_;            // per robot link: does q move it
  std::vector<MeshHandle> static_meshes_;   // per static object
  std::vector<MeshHandle> movable_meshes_;  // per movable object
  MeshHandle place_marker_;
  double place_marker_radius_ = kPlaceMarkerMinRadius;
};

}  // namespace attache::ui
