#include "ui/mesh_normals.h"

#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace attache::ui {

namespace {

constexpr double kPi = 3.14159265358979323846;
// Positions closer than this are one vertex for normal averaging.
constexpr double kWeldQuantum = 1e-7;  // [m]

struct CellKey {
  std::int64_t x, y, z;
  bool operator==(const CellKey& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct CellHash {
  std::size_t operator()(const CellKey& k) const {
    // Teschner et al. spatial hash primes, in unsigned arithmetic.
    return static_cast<std::size_t>(static_cast<std::uint64_t>(k.x) * 73856093u ^
                                    static_cast<std::uint64_t>(k.y) * 19349663u ^
                                    static_cast<std::uint64_t>(k.z) * 83492791u);
  }
};

}  // namespace

std::vector<ShadedVertex> shaded_vertices(const TriangleMesh& mesh, double crease_angle_deg) {
  const auto& V = mesh.vertices();
  const auto& T = mesh.triangles();
  const std::size_t nt = T.size();

  // Position groups: vertex index -> group id.
  std::vector<std::uint32_t> group(V.size());
  std::unordered_map<CellKey, std::uint32_t, CellHash> groups;
  groups.reserve(V.size());
  for (std::size_t i = 0; i < V.size(); ++i) {
    const CellKey key{std::llround(V[i].x() / kWeldQuantum), std::llround(V[i].y() / kWeldQuantum),
                      std::llround(V[i].z() / kWeldQuantum)};
    group[i] = groups.emplace(key, static_cast<std::uint32_t>(groups.size())).first->second;
  }

  // Area-weighted face normals (length = 2 * area) and unit normals.
  std::vector<Vec3> weighted(nt), unit(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    const Vec3 n =
        (mesh.corner(t, 1) - mesh.corner(t, 0)).cross(mesh.corner(t, 2) - mesh.corner(t, 0));
    weighted[t] = n;
    const double len = n.norm();
    unit[t] = len > 0 ? Vec3(n / len) : Vec3(Vec3::UnitZ());
  }

  // Faces around each position group (CSR layout).
  std::vector<std::uint32_t> start(groups.size() + 1, 0);
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) ++start[group[T[t][k]] + 1];
  for (std::size_t g = 0; g < groups.size(); ++g) start[g + 1] += start[g];
  std::vector<std::uint32_t> faces(start.back());
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) faces[fill[group[T[t][k]]]++] = static_cast<std::uint32_t>(t);

  const double cos_crease = std::cos(crease_angle_deg * kPi / 180.0);
  std::vector<ShadedVertex> out(3 * nt);
  for (std::size_t t = 0; t < nt; ++t) {
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t g = group[T[t][k]];
      Vec3 n = Vec3::Zero();
      if (weighted[t].squaredNorm() > 0) {
        for (std::uint32_t i = start[g]; i < start[g + 1]; ++i) {
          const std::uint32_t f = faces[i];
          if (unit[f].dot(unit[t]) >= cos_crease) n += weighted[f];
        }
      }
      const double len = n.norm();
      n = len > 0 ? Vec3(n / len) : unit[t];
      const Vec3& p = mesh.corner(t, k);
      ShadedVertex& v = out[3 * t + k];
      for (int c = 0; c < 3; ++c) {
        v.position[c] = static_cast<float>(p[c]);
        v.normal[c] = static_cast<float>(n[c]);
      }
    }
  }
  return out;
}

}  // namespace attache::ui
