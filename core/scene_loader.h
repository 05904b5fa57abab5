#pragma once
// Scene files (YAML). Format documented in docs/formats.md.

#include <string>

#include "core/scene.h"

namespace attache {

/// Loads a scene file. Relative paths inside (URDF, meshes, includes) resolve against the scene
/// file's folder, then ATTACHE_DATA_DIR / the source tree's resources/.
/// Throws FileNotFoundError if the file is missing, ParseError (file:line:column and the offending
/// key) on bad YAML, unknown keys, wrong types, unknown mesh files or inconsistent references.
Scene load_scene(const std::string& path);

/// Same for YAML text; `source` names it in messages, `base_dir` resolves relative paths.
Scene load_scene_from_string(const std::string& yaml, const std::string& source,
                             const std::string& base_dir);

}  // namespace attache
