#include "core/mesh_io.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>

#include "core/collada_check.h"
#include "core/error.h"
#include "core/obj_reader.h"
#include "core/ply_check.h"

namespace attache {

namespace {

/// Vertices closer than this are one vertex (STL stores every triangle's corners separately).
constexpr double kWeldTolerance = 1e-9;

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

Isometry3 to_isometry(const aiMatrix4x4& m) {
  // Node transforms may carry scale (e.g. Collada units), so keep the full affine part.
  Eigen::Matrix4d M;
  M << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3,
      m.d4;
  Isometry3 X;
  X.matrix() = M;
  return X;
}

void collect(const aiScene& scene, const aiNode& node, const Eigen::Matrix4d& parent,
             std::vector<Vec3>& vertices, std::vector<Triangle>& triangles) {
  const Eigen::Matrix4d world = parent * to_isometry(node.mTransformation).matrix();
  const Eigen::Matrix3d A = world.topLeftCorner<3, 3>();
  const Vec3 b = world.topRightCorner<3, 1>();
  // A mirroring transform flips the winding; undo that so closed meshes stay outward.
  const bool mirrored = A.determinant() < 0;
  for (unsigned mi = 0; mi < node.mNumMeshes; ++mi) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[mi]];
    const auto offset = static_cast<std::uint32_t>(vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      vertices.push_back(A * Vec3(p.x, p.y, p.z) + b);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      Triangle t{offset + face.mIndices[0], offset + face.mIndices[1], offset + face.mIndices[2]};
      if (mirrored) std::swap(t[1], t[2]);
      triangles.push_back(t);
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c)
    collect(scene, *node.mChildren[c], world, vertices, triangles);
}

/// Importers (OFF, PLY, ...) fed malformed files may leave aiMesh::mPrimitiveTypes claiming
/// primitives the mesh does not have; assimp's triangulation then fails an ai_assert, which the
/// Debian build turns into abort(). Recompute the flags from the faces before post-processing.
void recompute_primitive_types(aiScene& scene) {
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    aiMesh& mesh = *scene.mMeshes[m];
    unsigned types = 0;
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const unsigned n = mesh.mFaces[f].mNumIndices;
      types |= n == 1   ? aiPrimitiveType_POINT
               : n == 2 ? aiPrimitiveType_LINE
               : n == 3 ? aiPrimitiveType_TRIANGLE
                        : aiPrimitiveType_POLYGON;
    }
    mesh.mPrimitiveTypes = types;
  }
}

const char* export_format(const std::string& ext) {
  if (ext == ".stl") return "stlb";
  if (ext == ".obj") return "obj";
  if (ext == ".ply") return "plyb";
  if (ext == ".dae") return "collada";
  return nullptr;
}

/// A zip archive's local file header signature: "PK", 3, 4.
bool has_zip_magic(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[4] = {};
  in.read(magic, sizeof magic);
  return in.gcount() == 4 && magic[0] == 'P' && magic[1] == 'K' && magic[2] == 3 && magic[3] == 4;
}

/// assimp's reading of any format it knows (the .obj files read_plain_obj() leaves to it too).
void read_with_assimp(const std::string& path, const std::string& ext, std::vector<Vec3>& vertices,
                      std::vector<Triangle>& triangles) {
  Assimp::Importer importer;
  // assimp reads .ply files, and files of an extension it does not know by their magic line.
  if (ext == ".ply" || (!importer.IsExtensionSupported(ext) && has_ply_magic(path)))
    check_ply_file(path);
  // Collada by extension (.dae, or .xml claimed by several importers) or by content for an
  // extension assimp does not know: its reader loops on stray characters in index lists.
  const bool unknown_ext = !importer.IsExtensionSupported(ext);
  if (ext == ".dae" || ((ext == ".xml" || unknown_ext) && has_collada_signature(path)))
    check_collada_file(path);
  // Zipped Collada (.zae) would reach the same reader with a .dae the check cannot see.
  if (ext == ".zae" || (unknown_ext && has_zip_magic(path)))
    throw ParseError(SourceLocation{path},
                     "cannot read mesh: zip archives (.zae) are not read; unpack the .dae file");
  // Our frames are z-up like URDF/ROS; assimp would otherwise rotate Z_UP Collada files to y-up.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  auto fail_unless_read = [&](const aiScene* scene) {
    if (scene == nullptr || scene->mRootNode == nullptr) {
      const std::string why = importer.GetErrorString();
      throw ParseError(SourceLocation{path},
                       "cannot read mesh" + (why.empty() ? std::string() : ": " + why));
    }
  };
  // Validation first (face indices in range, mesh references resolve), so neither assimp's
  // post-processing nor collect() below ever sees an inconsistent scene.
  const aiScene* scene = importer.ReadFile(path, aiProcess_ValidateDataStructure);
  fail_unless_read(scene);
  // The scene belongs to the importer, which post-processes it in place.
  recompute_primitive_types(const_cast<aiScene&>(*scene));
  scene = importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                       aiProcess_SortByPType);
  fail_unless_read(scene);
  collect(*scene, *scene->mRootNode, Eigen::Matrix4d::Identity(), vertices, triangles);
  if (!std::all_of(vertices.begin(), vertices.end(), [](const Vec3& v) { return v.allFinite(); }))
    throw ParseError(SourceLocation{path}, "mesh has a non-finite vertex coordinate (nan or inf)");
}

}  // namespace

TriangleMesh load_mesh(const std::string& path, const Vec3& scale) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw FileNotFoundError(
        path, std::filesystem::exists(path, ec) ? "not a regular file" : "no such file");
  if (!std::ifstream(path).good()) throw FileNotFoundError(path, "permission denied");

  const std::string ext = lower_extension(path);
  std::vector<Vec3> vertices;
  std::vector<Triangle> triangles;
  if (ext == ".obj") {
    if (std::optional<ObjSurface> obj = read_plain_obj(path)) {
      vertices = std::move(obj->vertices);
      triangles = std::move(obj->triangles);
    }
  }
  if (triangles.empty()) read_with_assimp(path, ext, vertices, triangles);
  TriangleMesh mesh(std::move(vertices), std::move(triangles));
  mesh.scale(scale);
  // Mirroring scales (a negative component) flip every triangle's winding.
  if (scale.prod() < 0) {
    std::vector<Triangle> flipped = mesh.triangles();
    for (Triangle& t : flipped) std::swap(t[1], t[2]);
    mesh = TriangleMesh(mesh.vertices(), std::move(flipped));
  }
  mesh.merge_vertices(kWeldTolerance);
  mesh.remove_degenerate_triangles();
  if (mesh.empty()) throw ParseError(SourceLocation{path}, "mesh file contains no triangles");
  return mesh;
}

void save_mesh(const TriangleMesh& mesh, const std::string& path) {
  const std::string ext = lower_extension(path);
  const char* format = export_format(ext);
  if (format == nullptr)
    throw OutputError(path, "unsupported mesh format '" + ext + "' (use .stl, .obj, .ply, .dae)");
  if (mesh.num_vertices() > std::numeric_limits<unsigned>::max())
    throw OutputError(path, "mesh too large for the file format");

  // aiScene owns its arrays and frees them with delete/delete[], so they must come from new[].
  auto scene = std::make_unique<aiScene>();
  scene->mRootNode = new aiNode("mesh");
  scene->mRootNode->mNumMeshes = 1;
  scene->mRootNode->mMeshes = new unsigned[1]{0};
  scene->mNumMaterials = 1;
  scene->mMaterials = new aiMaterial* [1] { new aiMaterial() };
  scene->mNumMeshes = 1;
  scene->mMeshes = new aiMesh* [1] { new aiMesh() };
  aiMesh& out = *scene->mMeshes[0];
  out.mMaterialIndex = 0;
  out.mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  out.mNumVertices = static_cast<unsigned>(mesh.num_vertices());
  out.mVertices = new aiVector3D[out.mNumVertices];
  for (unsigned i = 0; i < out.mNumVertices; ++i) {
    const Vec3& p = mesh.vertices()[i];
    out.mVertices[i] = aiVector3D(static_cast<ai_real>(p.x()), static_cast<ai_real>(p.y()),
                                  static_cast<ai_real>(p.z()));
  }
  out.mNumFaces = static_cast<unsigned>(mesh.num_triangles());
  out.mFaces = new aiFace[out.mNumFaces];
  for (unsigned f = 0; f < out.mNumFaces; ++f) {
    aiFace& face = out.mFaces[f];
    face.mNumIndices = 3;
    face.mIndices = new unsigned[3];
    for (int k = 0; k < 3; ++k) face.mIndices[k] = mesh.triangles()[f][k];
  }

  Assimp::Exporter exporter;
  if (exporter.Export(scene.get(), format, path) != aiReturn_SUCCESS)
    throw OutputError(path, exporter.GetErrorString());
}

}  // namespace attache
