#include "core/obj_reader.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>

#define TINYOBJLOADER_IMPLEMENTATION
#define TINYOBJLOADER_USE_DOUBLE
#include <tiny_obj_loader.h>

namespace attache {

namespace {

constexpr std::uint32_t kUnused = std::numeric_limits<std::uint32_t>::max();
constexpr unsigned char kTriangle = 3;
constexpr int kCoordinates = 3;

/// True iff every line is one tinyobjloader reads exactly as assimp does: a comment, a vertex of
/// three finite numbers (tinyobjloader reads "nan" or "1x" as 0 without a word), or a face,
/// texture/normal, group, object or smoothing line. Material lines and anything else (which
/// tinyobjloader skips silently) are left to assimp.
bool plain_lines(const std::string& text) {
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream tokens(line);
    std::string key;
    if (!(tokens >> key) || key[0] == '#') continue;
    if (key == "f") {
      // tinyobjloader keeps a face's corner count in an unsigned char: a 259-corner face would
      // read as a triangle whose other corners shift into the next faces.
      int corners = 0;
      for (std::string token; tokens >> token;) ++corners;
      if (corners != kTriangle) return false;
      continue;
    }
    if (key == "vt" || key == "vn" || key == "g" || key == "o" || key == "s") continue;
    if (key != "v") return false;
    int n = 0;
    for (std::string token; tokens >> token; ++n) {
      char* end = nullptr;
      const double x = std::strtod(token.c_str(), &end);
      if (end != token.c_str() + token.size() || !std::isfinite(x)) return false;
    }
    if (n != kCoordinates) return false;
  }
  return true;
}

}  // namespace

std::optional<ObjSurface> read_plain_obj(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.find('\0') != std::string::npos || !plain_lines(text)) return std::nullopt;
  tinyobj::ObjReaderConfig config;
  config.triangulate = false;  // polygons go to assimp, whose triangulation load_mesh documents
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromString(text, "", config) || !reader.Warning().empty() ||
      !reader.Error().empty())
    return std::nullopt;
  const std::vector<tinyobj::real_t>& xyz = reader.GetAttrib().vertices;
  const std::size_t n_vertices = xyz.size() / 3;
  ObjSurface out;
  std::vector<std::uint32_t> remap(n_vertices, kUnused);
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    if (!shape.lines.indices.empty() || !shape.points.indices.empty()) return std::nullopt;
    const tinyobj::mesh_t& mesh = shape.mesh;
    std::size_t next = 0;
    for (const unsigned char corners : mesh.num_face_vertices) {
      if (corners != kTriangle || next + kTriangle > mesh.indices.size()) return std::nullopt;
      Triangle t{};
      for (int c = 0; c < kTriangle; ++c) {
        const int v = mesh.indices[next++].vertex_index;
        if (v < 0 || static_cast<std::size_t>(v) >= n_vertices) return std::nullopt;
        std::uint32_t& slot = remap[static_cast<std::size_t>(v)];
        if (slot == kUnused) {
          const Vec3 p(xyz[3 * v], xyz[3 * v + 1], xyz[3 * v + 2]);
          if (!p.allFinite()) return std::nullopt;
          slot = static_cast<std::uint32_t>(out.vertices.size());
          out.vertices.push_back(p);
        }
        t[c] = slot;
      }
      out.triangles.push_back(t);
    }
    if (next != mesh.indices.size()) return std::nullopt;  // faces and indices disagree
  }
  if (out.triangles.empty()) return std::nullopt;
  return out;
}

}  // namespace attache
