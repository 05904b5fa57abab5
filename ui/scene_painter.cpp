#include "ui/scene_painter.h"

#include <algorithm>
#include <cmath>

namespace attache::ui {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kMarkerSegments = 48;
constexpr double kMarkerInnerRatio = 0.78;
constexpr double kMarkerHeight = 0.002;  // [m]
// Lifts markers off the support surface so they never z-fight with it.
constexpr double kMarkerLift = 0.001;  // [m]
// Joint offset used to find the links that move with q.
constexpr double kMoveProbe = 0.05;  // [rad or m]

const Rgba kPlaceColor(0.25f, 0.45f, 0.75f, 0.55f);
const Rgba kHighlightPlaceColor(0.10f, 0.85f, 0.95f, 0.95f);
const Eigen::Vector3f kHighlightGlow(0.18f, 0.16f, 0.05f);
// Label priorities (TextLabel::priority): distance labels (distance_overlay.cpp) come first.
constexpr int kGoalPlaceLabelPriority = 3;
constexpr int kObjectLabelPriority = 2;

// A flat ring (annulus) of the given outer radius lying on z = 0, closed and outward-facing.
TriangleMesh make_ring(double outer, double inner, double height, int segments) {
  std::vector<Vec3> v;
  std::vector<Triangle> t;
  for (int i = 0; i < segments; ++i) {
    const double a = 2 * kPi * i / segments;
    const double c = std::cos(a), s = std::sin(a);
    v.emplace_back(outer * c, outer * s, 0.0);
    v.emplace_back(inner * c, inner * s, 0.0);
    v.emplace_back(outer * c, outer * s, height);
    v.emplace_back(inner * c, inner * s, height);
  }
  auto idx = [&](int i, int k) { return static_cast<std::uint32_t>((i % segments) * 4 + k); };
  for (int i = 0; i < segments; ++i) {
    const int j = i + 1;
    // top (z = height), bottom, outer wall, inner wall
    t.push_back({idx(i, 2), idx(j, 2), idx(j, 3)});
    t.push_back({idx(i, 2), idx(j, 3), idx(i, 3)});
    t.push_back({idx(i, 0), idx(j, 1), idx(j, 0)});
    t.push_back({idx(i, 0), idx(i, 1), idx(j, 1)});
    t.push_back({idx(i, 0), idx(j, 0), idx(j, 2)});
    t.push_back({idx(i, 0), idx(j, 2), idx(i, 2)});
    t.push_back({idx(i, 1), idx(j, 3), idx(j, 1)});
    t.push_back({idx(i, 1), idx(i, 3), idx(j, 3)});
  }
  return TriangleMesh(std::move(v), std::move(t));
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

Vec3 top_center(const Aabb& box) {
  return Vec3(box.center().x(), box.center().y(), box.max.z());
}

}  // namespace

ScenePainter::ScenePainter(std::shared_ptr<const Scene> scene, Renderer& renderer)
    : scene_(std::move(scene)), renderer_(renderer), kin_(*scene_->robot) {
  for (const auto& link : scene_->robot->links())
    link_meshes_.push_back(link.display_L().empty() ? MeshHandle{}
                                                    : renderer_.upload_mesh(link.display_L()));
  for (const auto& s : scene_->statics) static_meshes_.push_back(renderer_.upload_mesh(s.mesh_O));
  double footprint = 0;
  for (const auto& m : scene_->movables) {
    movable_meshes_.push_back(renderer_.upload_mesh(m.mesh_O));
    const Vec3 e = m.mesh_O.aabb().extent();
    footprint = std::max(footprint, 0.5 * std::hypot(e.x(), e.y()));
  }
  place_marker_radius_ = std::clamp(footprint > 0 ? footprint : kPlaceMarkerMinRadius,
                                    kPlaceMarkerMinRadius, kPlaceMarkerMaxRadius);
  place_marker_ = renderer_.upload_mesh(make_ring(place_marker_radius_,
                                                  kMarkerInnerRatio * place_marker_radius_,
                                                  kMarkerHeight, kMarkerSegments));
  // A link moves with q iff its pose changes when every joint moves a little (no joint chain
  // walk needed; a fixed link stays bit-identical).
  const RobotModel& robot = *scene_->robot;
  const Eigen::VectorXd q0 = scene_->q_initial;
  const Eigen::VectorXd q1 = q0 + Eigen::VectorXd::Constant(q0.size(), kMoveProbe);
  KinematicsData k1(robot);
  forward_kinematics(robot, scene_->X_WR, q1, k1);
  const KinematicsData& k0 = kinematics(q0);
  for (std::size_t i = 0; i < robot.links().size(); ++i)
    link_moves_.push_back(!k0.X_WL[i].isApprox(k1.X_WL[i], 1e-12));
}

const KinematicsData& ScenePainter::kinematics(const Eigen::VectorXd& q) {
  forward_kinematics(*scene_->robot, scene_->X_WR, q, kin_);
  return kin_;
}

Isometry3 ScenePainter::tool_pose(const Eigen::VectorXd& q) {
  return kinematics(q).X_WL[scene_->robot->tool_link()];
}

void ScenePainter::paint_robot(const KinematicsData& kin, bool ghost, const Rgba& tint,
                               FrameContent& out) const {
  const auto& links = scene_->robot->links();
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (!link_meshes_[i].valid()) continue;
    // Ghosts of links that never move would tint the real ones (the base) on every pose.
    if (ghost && !link_moves_[i]) continue;
    MeshInstance m;
    m.mesh = link_meshes_[i];
    m.X_WM = kin.X_WL[i];
    m.rgba = ghost ? tint : links[i].rgba;
    m.ghost = ghost;
    out.meshes.push_back(m);
  }
}

void ScenePainter::paint(const WorldState& state, const SceneStyle& style, FrameContent& out) {
  const Scene& s = *scene_;
  const KinematicsData& kin = kinematics(state.q);
  for (std::size_t i = 0; i < s.statics.size(); ++i) {
    MeshInstance m;
    m.mesh = static_meshes_[i];
    m.X_WM = s.statics[i].X_WO;
    m.rgba = s.statics[i].rgba;
    if (style.xray_statics) {
      m.rgba.w() = std::min(m.rgba.w(), style.xray_alpha);
      m.casts_shadow = false;
    }
    out.meshes.push_back(m);
  }
  paint_robot(kin, false, Rgba::Zero(), out);
  for (std::size_t i = 0; i < s.movables.size(); ++i) {
    MeshInstance m;
    m.mesh = movable_meshes_[i];
    m.X_WM = object_pose(s, state, kin, static_cast<int>(i));
    m.rgba = s.movables[i].rgba;
    if (contains(style.highlighted_objects, s.movables[i].name)) m.emissive = kHighlightGlow;
    out.meshes.push_back(m);
    if (style.object_labels) {
      TextLabel label;
      label.anchor_W = top_center(s.movables[i].mesh_O.aabb().transformed(m.X_WM));
      label.text = s.movables[i].name;
      label.priority = kObjectLabelPriority;
      out.labels.push_back(label);
    }
  }
  for (const auto& place : s.places) {
    const bool highlighted = contains(style.highlighted_places, place.name);
    if (!highlighted && !style.place_markers) continue;
    MeshInstance m;
    m.mesh = place_marker_;
    m.X_WM = place.X_WP * Eigen::Translation3d(0, 0, kMarkerLift);
    m.rgba = highlighted ? kHighlightPlaceColor : kPlaceColor;
    m.casts_shadow = false;
    if (highlighted) m.emissive = Eigen::Vector3f(0.05f, 0.25f, 0.3f);
    out.meshes.push_back(m);
    if (style.place_labels || highlighted) {
      TextLabel label;
      label.anchor_W = place.X_WP.translation();
      label.text = place.name;
      label.text_rgba = highlighted ? Rgba(0.6f, 1.0f, 1.0f, 1.0f) : Rgba(0.85f, 0.9f, 1.0f, 1.0f);
      // Goal places matter most; of the others, names that find no free spot are left out.
      label.priority = highlighted ? kGoalPlaceLabelPriority : 0;
      label.optional = !highlighted;
      out.labels.push_back(label);
    }
  }
}

void ScenePainter::paint_ghost(const WorldState& state, const Rgba& tint, FrameContent& out) {
  const KinematicsData& kin = kinematics(state.q);
  paint_robot(kin, true, tint, out);
  if (state.holding()) {
    MeshInstance m;
    m.mesh = movable_meshes_[state.held];
    m.X_WM = object_pose(*scene_, state, kin, state.held);
    m.rgba = scene_->movables[state.held].rgba;
    m.rgba.w() = tint.w();
    m.ghost = true;
    out.meshes.push_back(m);
  }
}

Aabb ScenePainter::bounds(const WorldState& state) {
  const Scene& s = *scene_;
  const KinematicsData& kin = kinematics(state.q);
  Aabb b;
  for (const auto& o : s.statics) b.extend(o.mesh_O.aabb().transformed(o.X_WO));
  for (std::size_t i = 0; i < s.movables.size(); ++i)
    b.extend(s.movables[i].mesh_O.aabb().transformed(object_pose(s, state, kin, int(i))));
  const auto& links = s.robot->links();
  for (std::size_t i = 0; i < links.size(); ++i)
    if (!links[i].display_L().empty())
      b.extend(links[i].display_L().aabb().transformed(kin.X_WL[i]));
  return b;
}

Aabb ScenePainter::focus_bounds(const WorldState& state) {
  const Scene& s = *scene_;
  const Aabb all = bounds(state);
  if (all.empty()) return all;
  const double bottom_z = all.min.z();
  Aabb b;
  for (const auto& o : s.statics) {
    const Aabb box = o.mesh_O.aabb().transformed(o.X_WO);
    const bool ground = box.extent().z() < kGroundSlabMaxThickness &&
                        box.max.z() < bottom_z + kGroundSlabMaxThickness;
    if (!ground) b.extend(box);
  }
  const KinematicsData& kin = kinematics(state.q);
  for (std::size_t i = 0; i < s.movables.size(); ++i)
    b.extend(s.movables[i].mesh_O.aabb().transformed(object_pose(s, state, kin, int(i))));
  const auto& links = s.robot->links();
  for (std::size_t i = 0; i < links.size(); ++i)
    if (!links[i].display_L().empty())
      b.extend(links[i].display_L().aabb().transformed(kin.X_WL[i]));
  return b.empty() ? all : b;
}

}  // namespace attache::ui
