#pragma once
// `attache-cli scene-info SCENE [--json]`: what a scene file contains. The summary functions are
// shared with the `default` command.

#include <iosfwd>
#include <nlohmann/json_fwd.hpp>

#include "core/scene.h"

namespace attache::cli {

/// Human-readable summary: robot, objects with triangle counts, places, grasps, options.
void print_scene_summary(const Scene& scene, std::ostream& out);

/// Machine-readable summary. Keys other tools rely on: `robot` {`name`, `dof`, `links`,
/// `triangles`}, `static` [{`name`, `triangles`}], `movable` [{`name`, `triangles`, `grasps`}],
/// `places` [names], `environment_triangles`. Further keys may be added, never renamed.
nlohmann::ordered_json scene_summary_json(const Scene& scene);

}  // namespace attache::cli
