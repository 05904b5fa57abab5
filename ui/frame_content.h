#pragma once
// Everything one frame shows, as plain data. Builders (scene_painter.h, distance_overlay.h,
// trajectory_overlay.h) fill it from core types; the Renderer draws it. Keeping this layer
// free of proximity and planner types lets either host draw any mix of overlays.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/mesh.h"

namespace attache::ui {

/// A mesh uploaded with Renderer::upload_mesh(); valid until Renderer::release_meshes().
struct MeshHandle {
  int id = -1;
  bool valid() const { return id >= 0; }
};

using Rgba = Eigen::Vector4f;

/// One posed mesh. Alpha < 1 or `ghost` makes it translucent (drawn after opaque geometry).
struct MeshInstance {
  MeshHandle mesh;
  Isometry3 X_WM = Isometry3::Identity();
  Rgba rgba = Rgba(0.7f, 0.7f, 0.7f, 1.0f);
  /// Added to the lit colour (highlights, selection).
  Eigen::Vector3f emissive = Eigen::Vector3f::Zero();
  /// Preview pose: translucent with a bright rim, casts no shadow.
  bool ghost = false;
  bool casts_shadow = true;
};

/// A world-space segment drawn `width_px` wide with round caps; a = b draws a dot.
struct LineSegment {
  Vec3 a_W = Vec3::Zero();
  Vec3 b_W = Vec3::Zero();
  Rgba rgba = Rgba(1, 1, 1, 1);
  float width_px = 2.0f;
  /// Occluded parts stay visible, dimmed (distance lines, traces); otherwise depth-tested only.
  bool show_occluded = true;
};

/// Screen-aligned text anchored at a world point; offset in pixels (x right, y up).
struct TextLabel {
  Vec3 anchor_W = Vec3::Zero();
  std::string text;
  Rgba text_rgba = Rgba(1, 1, 1, 1);
  Rgba background_rgba = Rgba(0.08f, 0.09f, 0.11f, 0.75f);
  Eigen::Vector2f offset_px = Eigen::Vector2f::Zero();
  /// Labels are placed in decreasing priority (equal: in order); a label that would cover one
  /// placed before moves a few rows up or down or to the side.
  int priority = 0;
  /// Left out, instead of drawn on top of another label, when no nearby spot is free.
  bool optional = false;
};

struct FrameContent {
  std::vector<MeshInstance> meshes;
  std::vector<LineSegment> lines;
  std::vector<TextLabel> labels;
  /// World box of what matters for shadows and the floor grid; the renderer derives it from
  /// the meshes when left empty.
  Aabb bounds;
};

/// How the renderer draws a frame, independent of its content.
struct RenderOptions {
  bool floor_grid = true;
  double floor_z = 0.0;     ///< [m] floor height
  double grid_minor = 0.1;  ///< [m]
  double grid_major = 1.0;  ///< [m]
  bool shadows = true;
  int label_scale = 2;  ///< screen pixels per font pixel
  Rgba background_top = Rgba(0.80f, 0.84f, 0.89f, 1.0f);
  Rgba background_bottom = Rgba(0.55f, 0.59f, 0.64f, 1.0f);
  /// Direction towards the key light (normalized by the renderer).
  Vec3 key_light_dir_W = Vec3(0.45, 0.30, 1.0);
};

}  // namespace attache::ui
