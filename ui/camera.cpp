#include "ui/camera.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "core/error.h"
#include "core/scene.h"

namespace attache::ui {

namespace {

constexpr double kPi = 3.14159265358979323846;
double rad(double deg) {
  return deg * kPi / 180.0;
}
double deg(double rad) {
  return rad * 180.0 / kPi;
}

// Share of the far distance used as the nearest near plane, bounding depth precision loss.
constexpr double kNearFarRatio = 1e-4;
// Margin around the scene's bounding sphere so it does not touch the clip planes.
constexpr double kClipMargin = 1.05;
// Fitting leaves this much space around the bounding sphere.
constexpr double kFitMargin = 1.02;

struct BuiltinPreset {
  const char* name;
  double azimuth_deg;
  double elevation_deg;
};
constexpr BuiltinPreset kBuiltins[] = {
    {"default", -140.0, 32.0}, {"front", 180.0, 12.0}, {"back", 0.0, 12.0},
    {"left", 90.0, 12.0},      {"right", -90.0, 12.0}, {"top", -90.0, Camera::kMaxElevationDeg},
};

}  // namespace

Camera Camera::look_at(const Vec3& eye_W, const Vec3& target_W, double fov_y_deg) {
  const Vec3 d = eye_W - target_W;
  assert(d.norm() > 0);
  Camera c;
  c.target_W = target_W;
  c.distance = std::clamp(d.norm(), kMinDistance, kMaxDistance);
  c.azimuth_deg = deg(std::atan2(d.y(), d.x()));
  c.elevation_deg = std::clamp(deg(std::asin(std::clamp(d.z() / d.norm(), -1.0, 1.0))),
                               -kMaxElevationDeg, kMaxElevationDeg);
  c.fov_y_deg = fov_y_deg;
  return c;
}

Vec3 Camera::eye_W() const {
  const double az = rad(azimuth_deg), el = rad(elevation_deg);
  return target_W +
         distance * Vec3(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
}

Vec3 Camera::forward_W() const {
  return (target_W - eye_W()).normalized();
}

Vec3 Camera::right_W() const {
  const double az = rad(azimuth_deg);
  // forward x up, from the azimuth alone: well defined even looking straight down.
  return Vec3(-std::sin(az), std::cos(az), 0.0);
}

Vec3 Camera::up_W() const {
  return right_W().cross(forward_W()).normalized();
}

Eigen::Matrix4f Camera::view_matrix() const {
  const Vec3 f = forward_W(), r = right_W(), u = up_W(), e = eye_W();
  Eigen::Matrix4d V = Eigen::Matrix4d::Identity();
  V.row(0).head<3>() = r.transpose();
  V.row(1).head<3>() = u.transpose();
  V.row(2).head<3>() = -f.transpose();
  V(0, 3) = -r.dot(e);
  V(1, 3) = -u.dot(e);
  V(2, 3) = f.dot(e);
  return V.cast<float>();
}

Eigen::Matrix4f Camera::projection_matrix(double aspect, double near_m, double far_m) const {
  assert(aspect > 0 && near_m > 0 && far_m > near_m);
  const double t = 1.0 / std::tan(rad(fov_y_deg) / 2.0);
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = t / aspect;
  P(1, 1) = t;
  P(2, 2) = (far_m + near_m) / (near_m - far_m);
  P(2, 3) = 2.0 * far_m * near_m / (near_m - far_m);
  P(3, 2) = -1.0;
  return P.cast<float>();
}

void Camera::clip_range(const Aabb& bounds, double& near_m, double& far_m) const {
  Aabb b = bounds;
  b.extend(target_W);
  const double radius = 0.5 * b.extent().norm() * kClipMargin + kMinDistance;
  const double depth = (b.center() - eye_W()).dot(forward_W());
  far_m = std::max(depth + radius, 10.0 * kMinDistance);
  near_m = std::max(depth - radius, far_m * kNearFarRatio);
  near_m = std::min(near_m, distance * 0.5);  // the target itself is always visible
}

void Camera::orbit(double d_azimuth_deg, double d_elevation_deg) {
  azimuth_deg = std::remainder(azimuth_deg + d_azimuth_deg, 360.0);
  elevation_deg = std::clamp(elevation_deg + d_elevation_deg, -kMaxElevationDeg, kMaxElevationDeg);
}

void Camera::pan(double dx_px, double dy_px, int viewport_height_px) {
  assert(viewport_height_px > 0);
  const double metres_per_px = 2.0 * distance * std::tan(rad(fov_y_deg) / 2.0) / viewport_height_px;
  target_W += (-dx_px * right_W() + dy_px * up_W()) * metres_per_px;
}

void Camera::dolly(double factor) {
  assert(factor > 0);
  distance = std::clamp(distance * factor, kMinDistance, kMaxDistance);
}

void Camera::fit(const Aabb& bounds, double aspect) {
  if (bounds.empty()) return;
  target_W = bounds.center();
  const double radius = std::max(0.5 * bounds.extent().norm(), kMinDistance);
  const double half_y = rad(fov_y_deg) / 2.0;
  const double half_x = std::atan(std::tan(half_y) * aspect);
  const double half = std::min(half_x, half_y);
  distance = std::clamp(radius * kFitMargin / std::sin(half), kMinDistance, kMaxDistance);
}

const std::vector<std::string>& builtin_camera_presets() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& p : kBuiltins) n.emplace_back(p.name);
    return n;
  }();
  return names;
}

std::vector<std::string> camera_preset_names(const Scene& scene) {
  std::vector<std::string> names;
  for (const auto& c : scene.cameras) names.push_back(c.name);
  for (const auto& n : builtin_camera_presets())
    if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
  return names;
}

Camera camera_preset(const std::string& name, const Scene& scene, const Aabb& bounds,
                     double aspect) {
  for (const auto& c : scene.cameras) {
    if (c.name == name) return Camera::look_at(c.eye_W, c.target_W, c.fov_y_deg);
  }
  for (const auto& p : kBuiltins) {
    if (name == p.name) {
      Camera c;
      c.azimuth_deg = p.azimuth_deg;
      c.elevation_deg = p.elevation_deg;
      c.fit(bounds, aspect);
      return c;
    }
  }
  std::string valid;
  for (const auto& n : camera_preset_names(scene)) valid += (valid.empty() ? "" : ", ") + n;
  throw UsageError("unknown camera '" + name + "' (valid: " + valid + ")");
}

}  // namespace attache::ui
