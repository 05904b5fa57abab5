#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/error.h"
#include "core/mesh_io.h"
#include "core/obj_reader.h"
#include "core/primitives.h"

namespace attache {
namespace {

namespace fs = std::filesystem;

/// A fresh folder per test, removed afterwards.
class MeshIoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("attache_mesh_io_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name), std::ios::binary) << text;
    return path(name);
  }

  fs::path dir_;
};

/// Same geometry up to float precision and vertex order: counts, box, volume, closedness.
void expect_same_solid(const TriangleMesh& loaded, const TriangleMesh& original) {
  EXPECT_EQ(loaded.num_triangles(), original.num_triangles());
  EXPECT_EQ(loaded.num_vertices(), original.num_vertices());
  EXPECT_TRUE(loaded.is_closed());
  EXPECT_NEAR(loaded.signed_volume(), original.signed_volume(), 1e-6);
  EXPECT_TRUE(loaded.aabb().min.isApprox(original.aabb().min, 1e-6));
  EXPECT_TRUE(loaded.aabb().max.isApprox(original.aabb().max, 1e-6));
}

TEST_F(MeshIoTest, RoundTripsEveryFormat) {
  TriangleMesh original = make_capsule(0.05, 0.2, 12, 3);
  Isometry3 X = Isometry3::Identity();
  X.translation() = Vec3(0.3, -0.1, 0.25);
  X.linear() = Eigen::AngleAxisd(0.4, Vec3::UnitX()).toRotationMatrix();
  original = original.transformed(X);
  for (const std::string ext : {".stl", ".obj", ".ply", ".dae", ".STL"}) {
    SCOPED_TRACE(ext);
    const std::string file = path("capsule" + ext);
    save_mesh(original, file);
    expect_same_solid(load_mesh(file), original);
  }
}

TEST_F(MeshIoTest, ScaleIsAppliedAndMirroringKeepsOutwardOrientation) {
  const TriangleMesh box = make_box(Vec3(1, 2, 3));
  save_mesh(box, path("box.stl"));
  const TriangleMesh scaled = load_mesh(path("box.stl"), Vec3(0.001, 0.001, 0.001));
  EXPECT_NEAR(scaled.signed_volume(), 6e-9, 1e-15);
  const TriangleMesh mirrored = load_mesh(path("box.stl"), Vec3(-1, 1, 1));
  EXPECT_NEAR(mirrored.signed_volume(), 6.0, 1e-6);
}

TEST_F(MeshIoTest, AsciiStlSoupIsWelded) {
  // A tetrahedron as an ASCII STL soup: 12 corners must weld to 4 shared vertices.
  const std::string stl = R"(solid tet
facet normal 0 0 -1
 outer loop
  vertex 0 0 0
  vertex 0 1 0
  vertex 1 0 0
 endloop
endfacet
facet normal 0 -1 0
 outer loop
  vertex 0 0 0
  vertex 1 0 0
  vertex 0 0 1
 endloop
endfacet
facet normal -1 0 0
 outer loop
  vertex 0 0 0
  vertex 0 0 1
  vertex 0 1 0
 endloop
endfacet
facet normal 1 1 1
 outer loop
  vertex 1 0 0
  vertex 0 1 0
  vertex 0 0 1
 endloop
endfacet
endsolid tet
)";
  const TriangleMesh m = load_mesh(write("tet.stl", stl));
  EXPECT_EQ(m.num_vertices(), 4u);
  EXPECT_EQ(m.num_triangles(), 4u);
  EXPECT_TRUE(m.is_closed());
  EXPECT_NEAR(m.signed_volume(), 1.0 / 6.0, 1e-12);
}

TEST_F(MeshIoTest, ObjQuadsAreTriangulatedAndDegeneratesDropped) {
  // Unit cube with quad faces, plus one degenerate triangle (repeated vertex) and a line.
  const std::string obj = R"(# cube
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 0 0 1
v 1 0 1
v 1 1 1
v 0 1 1
f 1 4 3 2
f 5 6 7 8
f 1 2 6 5
f 2 3 7 6
f 3 4 8 7
f 4 1 5 8
f 1 2 2
l 1 7
)";
  const TriangleMesh m = load_mesh(write("cube.obj", obj));
  EXPECT_EQ(m.num_triangles(), 12u);
  EXPECT_TRUE(m.is_closed());
  EXPECT_NEAR(m.signed_volume(), 1.0, 1e-12);
}

TEST_F(MeshIoTest, PlainObjIsReadLikeAssimpReadsIt) {
  // A robot link as generated: read_plain_obj takes it. The same text behind a material library
  // line is left to assimp (tinyobjloader warns about the missing .mtl). Same surface, in the
  // same vertex order, up to assimp's float coordinates.
  const std::string link = std::string(ATTACHE_SOURCE_DIR) + "/resources/robot/meshes/link_1.obj";
  ASSERT_TRUE(read_plain_obj(link).has_value());
  std::ifstream in(link);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string with_mtl = write("link_mtl.obj", "mtllib missing.mtl\n" + text);
  EXPECT_FALSE(read_plain_obj(with_mtl).has_value());
  const TriangleMesh plain = load_mesh(link);
  const TriangleMesh by_assimp = load_mesh(with_mtl);
  ASSERT_EQ(plain.num_vertices(), by_assimp.num_vertices());
  ASSERT_EQ(plain.num_triangles(), by_assimp.num_triangles());
  for (std::size_t v = 0; v < plain.num_vertices(); ++v)
    EXPECT_LT((plain.vertices()[v] - by_assimp.vertices()[v]).norm(), 1e-7) << v;
  EXPECT_EQ(plain.triangles(), by_assimp.triangles());
  // Polygons, lines, bad indices and empty files are assimp's to read or reject.
  EXPECT_FALSE(
      read_plain_obj(write("quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n")));
  EXPECT_FALSE(read_plain_obj(write("line.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\nl 1 2\n")));
  EXPECT_FALSE(read_plain_obj(write("index.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3\n")));
  EXPECT_FALSE(read_plain_obj(write("nan.obj", "v nan 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n")));
  EXPECT_FALSE(read_plain_obj(write("empty.obj", "# nothing\n")));
  // 259 corners wrap to 3 in tinyobjloader's unsigned char count: the polygon must go to assimp,
  // not come back as one triangle plus shifted garbage.
  std::string big;
  constexpr int kCorners = 259;
  for (int i = 0; i < kCorners; ++i) {
    const double a = 2 * M_PI * i / kCorners;
    big += "v " + std::to_string(std::cos(a)) + " " + std::to_string(std::sin(a)) + " 0\n";
  }
  big += "f";
  for (int i = 1; i <= kCorners; ++i) big += " " + std::to_string(i);
  big += "\n";
  const std::string big_path = write("big.obj", big);
  EXPECT_FALSE(read_plain_obj(big_path));
  EXPECT_EQ(load_mesh(big_path).num_triangles(), static_cast<std::size_t>(kCorners - 2));
  EXPECT_THROW(load_mesh(path("index.obj")), ParseError);
  EXPECT_THROW(load_mesh(path("empty.obj")), ParseError);
}

TEST_F(MeshIoTest, AsciiPlyLoads) {
  const std::string ply = R"(ply
format ascii 1.0
element vertex 4
property float x
property float y
property float z
element face 4
property list uchar int vertex_indices
end_header
0 0 0
1 0 0
0 1 0
0 0 1
3 0 2 1
3 0 1 3
3 0 3 2
3 1 2 3
)";
  const TriangleMesh m = load_mesh(write("tet.ply", ply));
  EXPECT_EQ(m.num_triangles(), 4u);
  EXPECT_TRUE(m.is_closed());
  EXPECT_NEAR(m.signed_volume(), 1.0 / 6.0, 1e-7);
}

TEST_F(MeshIoTest, ColladaNodeTransformsAreApplied) {
  // One triangle instanced by two nodes: translated by (1,2,3) and scaled by 2 under a parent
  // translated by (0,0,10). Z_UP must not be rotated to y-up.
  const std::string dae = R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="tri" name="tri">
      <mesh>
        <source id="tri-pos">
          <float_array id="tri-pos-array" count="9">0 0 0 1 0 0 0 1 0</float_array>
          <technique_common>
            <accessor source="#tri-pos-array" count="3" stride="3">
              <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="tri-vtx"><input semantic="POSITION" source="#tri-pos"/></vertices>
        <triangles count="1"><input semantic="VERTEX" source="#tri-vtx" offset="0"/><p>0 1 2</p></triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene">
      <node id="a"><translate>1 2 3</translate><instance_geometry url="#tri"/></node>
      <node id="b"><translate>0 0 10</translate>
        <node id="c"><scale>2 2 2</scale><instance_geometry url="#tri"/></node>
      </node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";
  const TriangleMesh m = load_mesh(write("two.dae", dae));
  ASSERT_EQ(m.num_triangles(), 2u);
  const Aabb box = m.aabb();
  EXPECT_TRUE(box.min.isApprox(Vec3(0, 0, 3), 1e-9)) << box.min.transpose();
  EXPECT_TRUE(box.max.isApprox(Vec3(2, 3, 10), 1e-9)) << box.max.transpose();
  EXPECT_NEAR(m.surface_area(), 0.5 + 2.0, 1e-9);
}

TEST_F(MeshIoTest, MissingFileIsFileNotFound) {
  try {
    load_mesh(path("nope.stl"));
    FAIL() << "expected FileNotFoundError";
  } catch (const FileNotFoundError& e) {
    EXPECT_EQ(e.code(), ExitCode::NoInput);
    EXPECT_NE(std::string(e.what()).find("nope.stl"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_mesh(dir_.string()), FileNotFoundError);  // a folder is not a mesh
}

TEST_F(MeshIoTest, GarbageIsParseErrorNamingTheFile) {
  for (const std::string name : {"garbage.stl", "garbage.obj", "garbage.ply", "garbage.dae"}) {
    SCOPED_TRACE(name);
    const std::string file = write(name, std::string("\x01\x02 this is not a mesh \xff\n", 24));
    try {
      load_mesh(file);
      FAIL() << "expected ParseError";
    } catch (const ParseError& e) {
      EXPECT_EQ(e.code(), ExitCode::DataError);
      EXPECT_EQ(e.where().file, file);
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(load_mesh(write("empty.obj", "")), ParseError);
  EXPECT_THROW(load_mesh(write("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n")), ParseError);
}

TEST_F(MeshIoTest, SaveErrorsAreOutputErrors) {
  const TriangleMesh box = make_box(Vec3(1, 1, 1));
  try {
    save_mesh(box, path("box.xyz"));
    FAIL() << "expected OutputError";
  } catch (const OutputError& e) {
    EXPECT_EQ(e.code(), ExitCode::CantCreate);
  }
  EXPECT_THROW(save_mesh(box, path("no/such/folder/box.stl")), OutputError);
}

}  // namespace
}  // namespace attache
