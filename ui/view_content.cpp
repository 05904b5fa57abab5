#include "ui/view_content.h"

#include <algorithm>

namespace attache::ui {

namespace {
// The floor sits this far below the lowest geometry so that it never z-fights with the
// bottom faces of bases and table legs standing on it.
constexpr double kFloorDrop = 5e-4;  // [m]
}  // namespace

void compose_frame(ScenePainter& painter, const ViewContent& content, FrameContent& out) {
  painter.paint(content.state, content.scene_style, out);
  if (content.plan && content.trajectory_step >= 0 &&
      content.trajectory_step < content.plan->num_steps()) {
    add_trajectory_overlay(painter, *content.plan, content.trajectory_step,
                           content.trajectory_style, out);
  }
  if (content.show_distances) add_distance_overlay(content.distances, content.distance_style, out);
}

RenderOptions render_options_for(const Aabb& bounds) {
  RenderOptions options;
  options.floor_z = (bounds.empty() ? 0.0 : std::min(0.0, bounds.min.z())) - kFloorDrop;
  return options;
}

}  // namespace attache::ui
