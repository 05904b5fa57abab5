#pragma once
// A planning scene: robot, static environment, movable objects with grasps, named places.
// Loaded from YAML by core/scene_loader.h; the same Scene serves GUI, CLI, planners and tests.

#include <Eigen/Core>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/mesh.h"
#include "core/robot_model.h"

namespace attache {

/// A way to hold a movable object. G is the gripper's tool frame.
struct Grasp {
  std::string name;
  /// Pose of the tool frame G in the object frame O when grasped.
  Isometry3 X_OG = Isometry3::Identity();
  /// Pre-grasp: the tool backs off by `approach_distance` along -approach_G before closing in.
  Vec3 approach_G = Vec3::UnitZ();
  double approach_distance = 0.08;  // [m]
};

/// A rigid body with geometry in its own frame O. For movable objects O's origin is the centre
/// of the face the object stands on, so that placing O at place P means X_WO = X_WP.
struct SceneObject {
  std::string name;
  TriangleMesh mesh_O;
  Isometry3 X_WO = Isometry3::Identity();
  Eigen::Vector4f rgba = Eigen::Vector4f(0.6f, 0.6f, 0.6f, 1.0f);
};

struct MovableObject : SceneObject {
  std::vector<Grasp> grasps;
  /// Place the object initially stands on ("" if it starts at an explicit pose elsewhere).
  std::string initial_place;
  const Grasp* find_grasp(const std::string& name) const;
};

/// Where a movable object can stand: X_WP is the pose its frame O takes when placed there.
struct Place {
  std::string name;
  std::string support;  ///< name of the static object it lies on
  Isometry3 X_WP = Isometry3::Identity();
};

/// A named viewpoint for rendering.
struct CameraPreset {
  std::string name;
  Vec3 eye_W, target_W, up_W = Vec3::UnitZ();
  double fov_y_deg = 45;
};

struct SceneOptions {
  double safety_distance = 0.01;  ///< [m] minimum clearance every valid configuration keeps
  std::string default_goal;       ///< PDDL goal formula the main job plans for, may be empty
};

class Scene {
 public:
  std::string name;
  std::string source_path;  ///< file it was loaded from ("" if built in code)
  std::shared_ptr<const RobotModel> robot;
  std::string robot_urdf_path;
  Isometry3 X_WR = Isometry3::Identity();  ///< robot root (mobile base) in world
  Eigen::VectorXd q_initial;               ///< initial arm configuration, size robot->dof()
  std::vector<SceneObject> statics;
  std::vector<MovableObject> movables;
  std::vector<Place> places;
  std::vector<CameraPreset> cameras;
  SceneOptions options;

  const SceneObject* find_static(const std::string& name) const;
  const MovableObject* find_movable(const std::string& name) const;
  MovableObject* find_movable(const std::string& name);
  const Place* find_place(const std::string& name) const;

  std::size_t static_triangles() const;
  std::size_t movable_triangles() const;
  /// Static + movable triangles (the paper's "environment" count).
  std::size_t environment_triangles() const { return static_triangles() + movable_triangles(); }
};

}  // namespace attache
