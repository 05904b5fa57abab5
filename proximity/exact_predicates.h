#pragma once
// Exact orientation signs for the convex hull builder (convex_hull.h): a floating-point filter
// with a forward error bound, and Shewchuk's expansion arithmetic (Shewchuk 1997, "Adaptive
// precision floating-point arithmetic and fast robust geometric predicates") when the filter
// cannot decide. Exact signs are what makes the hull's vertex set and edge graph the real ones,
// so hill climbing on that graph finds the true support vertex; a tolerance-based hull would
// drop vertices that are slightly outside and so weaken GJK's certified lower bound.

#include "core/mesh.h"

namespace attache::proximity {

/// Sign (+1, 0, -1) of ((b - a) x (c - a)) . (p - a): +1 when p lies on the side the normal of
/// the counter-clockwise triangle (a, b, c) points to. Exact for all finite inputs (no overflow
/// or underflow assumed). Pure, thread-safe.
int orient3d_sign(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& p);

/// Sign of (b - a) x (c - a) of the 2-D points (a_i, a_j), (b_i, b_j), (c_i, c_j): the
/// orientation of the three points projected onto the coordinate plane (i, j). Exact.
int orient2d_sign(const Vec3& a, const Vec3& b, const Vec3& c, int i, int j);

/// The floating-point value of orient3d (for choosing the farthest point; its sign is not
/// trustworthy near zero, use orient3d_sign for decisions).
double orient3d_value(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& p);

}  // namespace attache::proximity
