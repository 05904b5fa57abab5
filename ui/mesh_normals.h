#pragma once
// Vertex streams for lit drawing: every triangle corner gets a normal that is smooth across
// gentle edges and sharp across creases (the usual crease-angle rule).

#include <vector>

#include "core/mesh.h"

namespace attache::ui {

struct ShadedVertex {
  float position[3];
  float normal[3];
};

/// Three vertices per triangle, in triangle order. A corner's normal averages (area-weighted)
/// the faces around its vertex position whose normals lie within `crease_angle_deg` of its own
/// face's normal. Vertices are matched by position, so unwelded soups (STL) shade the same as
/// welded meshes. Degenerate triangles keep an arbitrary unit normal.
std::vector<ShadedVertex> shaded_vertices(const TriangleMesh& mesh, double crease_angle_deg);

}  // namespace attache::ui
