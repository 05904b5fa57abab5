#pragma once
// A plan step's motion drawn into the scene: the end-effector trace and ghosted robot poses
// along it (with the object it carries).

#include "ui/frame_content.h"
#include "ui/plan_preview.h"
#include "ui/scene_painter.h"

namespace attache::ui {

struct TrajectoryStyle {
  int ghosts = 4;           ///< evenly spaced in time, the end pose included, the start not
  int trace_samples = 120;  ///< tool positions along the step for the trace
  float trace_width_px = 3.0f;
  Rgba trace_start = Rgba(0.20f, 0.55f, 1.00f, 1.0f);
  Rgba trace_end = Rgba(1.00f, 0.55f, 0.15f, 1.0f);
  Rgba ghost_tint = Rgba(0.55f, 0.75f, 1.00f, 0.45f);
};

/// Adds step k's trace and ghosts. Precondition: 0 <= k < preview.num_steps(); the painter
/// shows the preview's scene.
void add_trajectory_overlay(ScenePainter& painter, const PlanPreview& preview, int k,
                            const TrajectoryStyle& style, FrameContent& out);

}  // namespace attache::ui
