#pragma once
// Shared inputs of the ui tests: bundled scenes and a deterministic plan preview (a joint-space
// motion with known waypoints), so renders and GUI states are reproducible without a planner.

#include <memory>
#include <string>

#include "core/scene.h"
#include "ui/plan_preview.h"

namespace attache::ui::testing {

/// scenes/<file> of the source tree, loaded.
std::shared_ptr<const Scene> load_bundled_scene(const std::string& file);

/// Two steps on `scene`'s robot: "(demo-reach)" from q_initial to a reaching pose over the
/// front table in kDemoStepSeconds (five waypoints), then "(demo-return)" back. Joint values
/// are fixed offsets clamped to the limits, so the preview is the same on every machine.
std::shared_ptr<const PlanPreview> demo_preview(std::shared_ptr<const Scene> scene);

inline constexpr double kDemoStepSeconds = 2.0;

}  // namespace attache::ui::testing
