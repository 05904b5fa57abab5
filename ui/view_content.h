#pragma once
// What a view shows, independent of the host: the world state, style, distance lines and a
// previewed plan step. compose_frame() turns it into frame content, the same way for the Qt
// view, `attache-cli render` and the screenshot tests.

#include <memory>
#include <vector>

#include "ui/distance_overlay.h"
#include "ui/frame_content.h"
#include "ui/plan_preview.h"
#include "ui/scene_painter.h"
#include "ui/trajectory_overlay.h"

namespace attache::ui {

struct ViewContent {
  WorldState state;
  SceneStyle scene_style;
  bool show_distances = false;
  std::vector<DistanceSegment> distances;
  DistanceStyle distance_style;
  /// Plan whose step `trajectory_step` is drawn as trace + ghosts (-1 or no plan: none).
  std::shared_ptr<const PlanPreview> plan;
  int trajectory_step = -1;
  TrajectoryStyle trajectory_style;
};

/// Paints the scene in content.state, then the overlays, into `out` (appends).
void compose_frame(ScenePainter& painter, const ViewContent& content, FrameContent& out);

/// Render options suited to a scene: floor at the lowest point of `bounds` (or z = 0).
RenderOptions render_options_for(const Aabb& bounds);

}  // namespace attache::ui
