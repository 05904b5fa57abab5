#include "ui/trajectory_overlay.h"

#include <algorithm>
#include <cassert>

namespace attache::ui {

void add_trajectory_overlay(ScenePainter& painter, const PlanPreview& preview, int k,
                            const TrajectoryStyle& style, FrameContent& out) {
  assert(k >= 0 && k < preview.num_steps());
  const double t0 = preview.step_start(k);
  const double span = preview.step_duration(k);
  const int samples = std::max(style.trace_samples, 2);
  Vec3 previous = Vec3::Zero();
  for (int i = 0; i < samples; ++i) {
    const double u = double(i) / (samples - 1);
    const Vec3 p = painter.tool_pose(preview.configuration(k, u * span)).translation();
    if (i > 0) {
      LineSegment seg;
      seg.a_W = previous;
      seg.b_W = p;
      seg.rgba = style.trace_start + (style.trace_end - style.trace_start) * float(u);
      seg.width_px = style.trace_width_px;
      out.lines.push_back(seg);
    }
    previous = p;
  }
  // A ghost pose must show the world as it is then (e.g. the carried object), so each is a
  // state of the preview, not just a configuration.
  const int ghosts = std::max(style.ghosts, 0);
  for (int g = 1; g <= ghosts; ++g) {
    const double t = t0 + span * double(g) / ghosts;
    // Just before the step ends, so a grasp or release at the end is not applied yet.
    const double before_end = std::min(t, t0 + span * (1.0 - 1e-9));
    painter.paint_ghost(preview.state_at(before_end), style.ghost_tint, out);
  }
}

}  // namespace attache::ui
