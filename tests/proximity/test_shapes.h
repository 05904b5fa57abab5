#pragma once
// Small test meshes (tens to a few hundred triangles) and random poses for the proximity tests.

#include <cmath>
#include <random>

#include "core/mesh.h"
#include "core/primitives.h"

namespace attache::proximity::testing {

/// Closed torus around z: major radius R, tube radius r, nu x nv quads.
inline TriangleMesh make_torus(double R, double r, int nu, int nv) {
  std::vector<Vec3> v;
  std::vector<Triangle> t;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double a = 2 * M_PI * i / nu, b = 2 * M_PI * j / nv;
      v.emplace_back((R + r * std::cos(b)) * std::cos(a), (R + r * std::cos(b)) * std::sin(a),
                     r * std::sin(b));
    }
  auto id = [&](int i, int j) { return static_cast<std::uint32_t>((i % nu) * nv + (j % nv)); };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      t.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      t.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return TriangleMesh(std::move(v), std::move(t));
}

/// Closed L-shaped prism: the L of arm length `a`, arm width `w`, extruded by `h` along z.
inline TriangleMesh make_l_shape(double a, double w, double h) {
  const double px[6] = {0, a, a, w, w, 0}, py[6] = {0, 0, w, w, a, a};
  std::vector<Vec3> v;
  for (int k = 0; k < 2; ++k)
    for (int i = 0; i < 6; ++i) v.emplace_back(px[i], py[i], k * h);
  std::vector<Triangle> t;
  for (std::uint32_t i = 1; i + 1 < 6; ++i) {  // fan from the convex corner sees the whole L
    t.push_back({0, i + 1, i});
    t.push_back({6, 6 + i, 6 + i + 1});
  }
  for (std::uint32_t i = 0; i < 6; ++i) {
    const std::uint32_t j = (i + 1) % 6;
    t.push_back({i, j, 6 + j});
    t.push_back({i, 6 + j, 6 + i});
  }
  return TriangleMesh(std::move(v), std::move(t));
}

/// Open cube frame (the 12 edges as bars of width `bar`): a cube with a hole through every
/// side, like the dexterity apparatus' cubes. 144 triangles.
inline TriangleMesh make_cube_frame(double size, double bar) {
  TriangleMesh out;
  const double h = 0.5 * (size - bar);
  for (int axis = 0; axis < 3; ++axis)
    for (int s1 = -1; s1 <= 1; s1 += 2)
      for (int s2 = -1; s2 <= 1; s2 += 2) {
        Vec3 dims = Vec3::Constant(bar), c = Vec3::Zero();
        dims[axis] = size;
        c[(axis + 1) % 3] = s1 * h;
        c[(axis + 2) % 3] = s2 * h;
        out.append(make_box(dims), Isometry3(Eigen::Translation3d(c)));
      }
  return out;
}

/// A soup of random slivers, needles, zero-area and repeated-vertex triangles in a box of
/// half-size `extent`.
inline TriangleMesh make_degenerate_soup(std::mt19937& rng, int n, double extent) {
  std::uniform_real_distribution<double> u(-extent, extent), small(-1e-7, 1e-7);
  std::vector<Vec3> v;
  std::vector<Triangle> t;
  for (int i = 0; i < n; ++i) {
    const Vec3 a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng));
    Vec3 c;
    switch (i % 4) {
      case 0: c = 0.5 * (a + b) + Vec3(small(rng), small(rng), small(rng)); break;  // sliver
      case 1: c = a + 1e-3 * (b - a); break;                                         // collinear
      case 2: c = b; break;                                                          // repeated
      default: c = a + Vec3(small(rng), small(rng), small(rng)); break;              // needle
    }
    const auto k = static_cast<std::uint32_t>(v.size());
    v.push_back(a);
    v.push_back(b);
    v.push_back(c);
    t.push_back({k, k + 1, k + 2});
  }
  return TriangleMesh(std::move(v), std::move(t));
}

inline Eigen::Matrix3d random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> g;
  Eigen::Quaterniond q(g(rng), g(rng), g(rng), g(rng));
  q.normalize();
  return q.toRotationMatrix();
}

inline Isometry3 random_pose(std::mt19937& rng, double translation) {
  std::uniform_real_distribution<double> u(-translation, translation);
  Isometry3 X = Isometry3::Identity();
  X.linear() = random_rotation(rng);
  X.translation() = Vec3(u(rng), u(rng), u(rng));
  return X;
}

}  // namespace attache::proximity::testing
