#include "core/primitives.h"

#include <cassert>
#include <cmath>

namespace attache {

namespace {

constexpr double kPi = 3.14159265358979323846;

using Index = std::uint32_t;

Index to_index(std::size_t i) {
  return static_cast<Index>(i);
}

/// Appends a ring of `segments` vertices at height z with radius r; returns its first index.
Index add_ring(std::vector<Vec3>& v, int segments, double r, double z) {
  const Index first = to_index(v.size());
  for (int i = 0; i < segments; ++i) {
    const double a = 2.0 * kPi * i / segments;
    v.emplace_back(r * std::cos(a), r * std::sin(a), z);
  }
  return first;
}

/// Quads between ring `lower` (smaller z) and ring `upper`, outward seen from outside.
void stitch_rings(std::vector<Triangle>& t, int segments, Index lower, Index upper) {
  for (int i = 0; i < segments; ++i) {
    const Index j = static_cast<Index>((i + 1) % segments);
    const Index a = lower + i, b = lower + j, c = upper + j, d = upper + i;
    t.push_back({a, b, c});
    t.push_back({a, c, d});
  }
}

/// Fan from a pole to a ring. `top`: pole above the ring (normal +z side).
void fan(std::vector<Triangle>& t, int segments, Index pole, Index ring, bool top) {
  for (int i = 0; i < segments; ++i) {
    const Index j = static_cast<Index>((i + 1) % segments);
    if (top)
      t.push_back({ring + i, ring + j, pole});
    else
      t.push_back({ring + j, ring + i, pole});
  }
}

}  // namespace

TriangleMesh make_box(const Vec3& size) {
  assert((size.array() >= 0).all());
  const Vec3 h = 0.5 * size;
  std::vector<Vec3> v;
  v.reserve(8);
  // Vertex i has x = +h.x iff bit 0 set, y iff bit 1, z iff bit 2.
  for (int i = 0; i < 8; ++i)
    v.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
  // Each face as a quad, counter-clockwise seen from outside.
  const Index quads[6][4] = {
      {0, 2, 3, 1},  // -z
      {4, 5, 7, 6},  // +z
      {0, 1, 5, 4},  // -y
      {2, 6, 7, 3},  // +y
      {0, 4, 6, 2},  // -x
      {1, 3, 7, 5},  // +x
  };
  std::vector<Triangle> t;
  t.reserve(12);
  for (const auto& q : quads) {
    t.push_back({q[0], q[1], q[2]});
    t.push_back({q[0], q[2], q[3]});
  }
  return TriangleMesh(std::move(v), std::move(t));
}

TriangleMesh make_cylinder(double radius, double length, int segments) {
  assert(segments >= 3 && radius > 0 && length >= 0);
  std::vector<Vec3> v;
  std::vector<Triangle> t;
  v.reserve(2 * segments + 2);
  t.reserve(4 * segments);
  const double hz = 0.5 * length;
  const Index bottom = add_ring(v, segments, radius, -hz);
  const Index top = add_ring(v, segments, radius, hz);
  const Index bottom_centre = to_index(v.size());
  v.emplace_back(0, 0, -hz);
  const Index top_centre = to_index(v.size());
  v.emplace_back(0, 0, hz);
  stitch_rings(t, segments, bottom, top);
  fan(t, segments, bottom_centre, bottom, false);
  fan(t, segments, top_centre, top, true);
  return TriangleMesh(std::move(v), std::move(t));
}

TriangleMesh make_sphere(double radius, int segments, int rings) {
  assert(segments >= 3 && rings >= 2 && radius > 0);
  std::vector<Vec3> v;
  std::vector<Triangle> t;
  v.reserve(2 + static_cast<std::size_t>(segments) * (rings - 1));
  t.reserve(2 * static_cast<std::size_t>(segments) * (rings - 1));
  const Index south = to_index(v.size());
  v.emplace_back(0, 0, -radius);
  Index previous = 0;
  for (int k = 1; k < rings; ++k) {
    // Polar angle from the south pole.
    const double theta = kPi * k / rings;
    const Index ring = add_ring(v, segments, radius * std::sin(theta), -radius * std::cos(theta));
    if (k == 1)
      fan(t, segments, south, ring, false);
    else
      stitch_rings(t, segments, previous, ring);
    previous = ring;
  }
  const Index north = to_index(v.size());
  v.emplace_back(0, 0, radius);
  fan(t, segments, north, previous, true);
  return TriangleMesh(std::move(v), std::move(t));
}

TriangleMesh make_capsule(double radius, double length, int segments, int rings) {
  assert(segments >= 3 && rings >= 1 && radius > 0 && length >= 0);
  std::vector<Vec3> v;
  std::vector<Triangle> t;
  const double hz = 0.5 * length;
  const Index south = to_index(v.size());
  v.emplace_back(0, 0, -hz - radius);
  Index previous = 0;
  // Lower cap: rings from just above the south pole up to the equator at z = -hz.
  for (int k = 1; k <= rings; ++k) {
    const double theta = 0.5 * kPi * k / rings;
    const Index ring =
        add_ring(v, segments, radius * std::sin(theta), -hz - radius * std::cos(theta));
    if (k == 1)
      fan(t, segments, south, ring, false);
    else
      stitch_rings(t, segments, previous, ring);
    previous = ring;
  }
  // Upper cap: from its equator at z = +hz up to just below the north pole.
  for (int k = rings; k >= 1; --k) {
    const double theta = 0.5 * kPi * k / rings;
    const Index ring =
        add_ring(v, segments, radius * std::sin(theta), hz + radius * std::cos(theta));
    stitch_rings(t, segments, previous, ring);
    previous = ring;
  }
  const Index north = to_index(v.size());
  v.emplace_back(0, 0, hz + radius);
  fan(t, segments, north, previous, true);
  return TriangleMesh(std::move(v), std::move(t));
}

}  // namespace attache
