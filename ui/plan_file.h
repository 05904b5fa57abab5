#pragma once
// Reads the integrated planner's plan.json (docs/integration.md) into a PlanPreview for the
// viewer: per step its trajectory, grasp/release and the object poses after it.

#include <memory>
#include <string>

#include "core/scene.h"
#include "ui/plan_preview.h"

namespace attache::ui {

/// Throws FileNotFoundError for a missing file and ParseError (with the file name and, for
/// JSON syntax errors, the byte position) for anything that is not a plan.json of `scene`:
/// wrong format tag, unknown objects, configurations of the wrong size, decreasing times.
std::shared_ptr<const PlanPreview> read_plan_file(const std::string& path,
                                                  std::shared_ptr<const Scene> scene);

/// The same from text; `source` names it in messages.
std::shared_ptr<const PlanPreview> parse_plan_json(const std::string& text,
                                                   std::shared_ptr<const Scene> scene,
                                                   const std::string& source);

}  // namespace attache::ui
