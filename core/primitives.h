#pragma once
// Closed, outward-oriented tessellations of the geometric primitives (frame: centred at origin).

#include "core/mesh.h"

namespace attache {

/// Axis-aligned box with edge lengths `size`, centred at the origin. 12 triangles.
TriangleMesh make_box(const Vec3& size);
/// Cylinder along z, centred at the origin, `segments` >= 3 around: 4*segments triangles.
TriangleMesh make_cylinder(double radius, double length, int segments);
/// UV sphere with `segments` >= 3 around and `rings` >= 2 from pole to pole:
/// 2*segments*(rings-1) triangles.
TriangleMesh make_sphere(double radius, int segments, int rings);
/// Capsule along z: cylinder of `length` plus two hemispherical caps; `rings` per cap >= 1:
/// 4*segments*rings triangles.
TriangleMesh make_capsule(double radius, double length, int segments, int rings);

}  // namespace attache
