#pragma once
// Orbit camera around a target point, z up (the world frame of every scene). Value type; the
// Qt view mutates it from mouse input, the CLI builds one from flags or presets.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/mesh.h"

namespace attache {
class Scene;
}

namespace attache::ui {

class Camera {
 public:
  static constexpr double kDefaultFovYDeg = 40.0;
  /// Elevation stays inside ±kMaxElevationDeg so the view never flips over the pole.
  static constexpr double kMaxElevationDeg = 89.0;
  static constexpr double kMinDistance = 0.05;   // [m]
  static constexpr double kMaxDistance = 500.0;  // [m]

  Vec3 target_W = Vec3::Zero();
  double distance = 4.0;        ///< [m] eye to target
  double azimuth_deg = -140.0;  ///< eye direction around +z, measured from +x
  double elevation_deg = 30.0;  ///< eye height angle above the target's xy plane
  double fov_y_deg = kDefaultFovYDeg;

  /// Camera at `eye_W` looking at `target_W`. Precondition: eye != target.
  static Camera look_at(const Vec3& eye_W, const Vec3& target_W,
                        double fov_y_deg = kDefaultFovYDeg);

  Vec3 eye_W() const;
  /// Unit vectors of the view frame in world: forward (eye to target), right, up.
  Vec3 forward_W() const;
  Vec3 right_W() const;
  Vec3 up_W() const;

  /// World to view (OpenGL convention: looking down -z).
  Eigen::Matrix4f view_matrix() const;
  /// Perspective projection; aspect = width / height.
  Eigen::Matrix4f projection_matrix(double aspect, double near_m, double far_m) const;
  /// Near/far clip distances that enclose `bounds` (and never put near at or behind the eye).
  void clip_range(const Aabb& bounds, double& near_m, double& far_m) const;

  /// Rotates the eye around the target.
  void orbit(double d_azimuth_deg, double d_elevation_deg);
  /// Moves target and eye in the view plane by a screen drag of (dx, dy) pixels so that points
  /// at the target's depth follow the cursor. viewport_height_px > 0.
  void pan(double dx_px, double dy_px, int viewport_height_px);
  /// Multiplies the eye distance by `factor` (> 0), clamped to [kMinDistance, kMaxDistance].
  void dolly(double factor);
  /// Keeps the view direction; centres `bounds` and moves back until its bounding sphere fits
  /// the narrower field of view. Empty bounds leave the camera unchanged.
  void fit(const Aabb& bounds, double aspect);
};

/// Names of the built-in presets: "default" (three-quarter view), "front", "back", "left",
/// "right", "top".
const std::vector<std::string>& builtin_camera_presets();

/// A named camera: the scene's own cameras first, then the built-ins, fitted to `bounds`.
/// Throws UsageError listing the valid names for an unknown one.
Camera camera_preset(const std::string& name, const Scene& scene, const Aabb& bounds,
                     double aspect);

/// The scene's preset and built-in names in the order camera_preset() looks them up.
std::vector<std::string> camera_preset_names(const Scene& scene);

}  // namespace attache::ui
