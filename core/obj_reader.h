#pragma once
// Wavefront OBJ files read with tinyobjloader, for load_mesh (core/mesh_io.h): assimp 5.2.5's
// OBJ importer fills a 16 MB stream buffer for every file it reads, ~6 ms per 100-vertex mesh,
// and every scene load reads a dozen (the robot's links, the objects). Only what that reading
// gives exactly the same surface for is read here; anything else is left to assimp.

#include <optional>
#include <string>
#include <vector>

#include "core/mesh.h"

namespace attache {

struct ObjSurface {
  std::vector<Vec3> vertices;  ///< in the order the faces first use them (as assimp's import)
  std::vector<Triangle> triangles;
};

/// The triangles of a plain OBJ file: `v` lines of three finite numbers, triangular `f` lines
/// (with or without texture and normal indices), comments, groups, objects, smoothing and
/// normal/texture lines. Returns nullopt — the caller then reads the file with assimp, which
/// reports problems with its own messages — for anything else: any other line (materials,
/// polygons, lines, points, unknown keys), a number that is not one, a parse error or warning,
/// an index out of range, no triangles.
std::optional<ObjSurface> read_plain_obj(const std::string& path);

}  // namespace attache
