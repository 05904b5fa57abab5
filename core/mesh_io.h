#pragma once
// Mesh files through assimp (STL, OBJ, DAE, PLY and whatever else assimp reads).

#include <string>

#include "core/mesh.h"

namespace attache {

/// Loads every mesh of the file, node transforms applied, into one mesh (vertices welded at
/// 1e-9, degenerate triangles dropped), then scales it. Throws FileNotFoundError for a missing
/// file and ParseError (naming the file) for unreadable or empty content.
TriangleMesh load_mesh(const std::string& path, const Vec3& scale = Vec3::Ones());

/// Writes the mesh; the format follows the extension (.stl, .obj, .ply, .dae).
/// Throws OutputError on failure.
void save_mesh(const TriangleMesh& mesh, const std::string& path);

}  // namespace attache
