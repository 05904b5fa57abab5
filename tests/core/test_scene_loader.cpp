// Scene files: the bundled scenes load with the geometry the paper describes, and every kind of
// malformed file is rejected with a message naming file:line:column and the offending key.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/error.h"
#include "core/scene_loader.h"

namespace attache {
namespace {

namespace fs = std::filesystem;

const std::string kSource = ATTACHE_SOURCE_DIR;
const std::string kScenes = kSource + "/scenes";

// Figures from the issue and the paper: the robot has ~2400 triangles, the tables environment
// ~2500 and the dexterity environment ~8000. "About" is read as within 10 %.
constexpr int kRobotDof = 7;
constexpr std::size_t kRobotTriangles = 2404;
constexpr std::size_t kTablesTriangles = 2500;
constexpr std::size_t kDexterityTriangles = 8000;
constexpr double kAbout = 0.10;

void expect_about(std::size_t actual, std::size_t target) {
  EXPECT_GE(actual, static_cast<std::size_t>(target * (1 - kAbout))) << "target " << target;
  EXPECT_LE(actual, static_cast<std::size_t>(target * (1 + kAbout))) << "target " << target;
}

/// Sum over the objects, independent of Scene's own counters.
std::size_t count_triangles(const Scene& s) {
  std::size_t n = 0;
  for (const SceneObject& o : s.statics) n += o.mesh_O.num_triangles();
  for (const MovableObject& o : s.movables) n += o.mesh_O.num_triangles();
  return n;
}

void expect_robot(const Scene& s) {
  ASSERT_TRUE(s.robot);
  EXPECT_EQ(s.robot->dof(), kRobotDof);
  EXPECT_EQ(s.robot->total_triangles(), kRobotTriangles);
  EXPECT_EQ(s.q_initial.size(), kRobotDof);
  EXPECT_TRUE(s.robot->within_limits(s.q_initial));
}

/// Every movable starts on a place of its own, has grasps, and stands exactly on that place.
void expect_consistent_objects(const Scene& s) {
  for (const MovableObject& o : s.movables) {
    EXPECT_FALSE(o.grasps.empty()) << o.name;
    EXPECT_TRUE(o.mesh_O.is_closed()) << o.name;
    if (o.initial_place.empty()) continue;
    const Place* p = s.find_place(o.initial_place);
    ASSERT_NE(p, nullptr) << o.name;
    EXPECT_TRUE(o.X_WO.isApprox(p->X_WP, 1e-12)) << o.name;
    // The object's frame is the centre of the face it stands on: nothing below it.
    EXPECT_NEAR(o.mesh_O.aabb().min.z(), 0.0, 1e-9) << o.name;
  }
  for (const Place& p : s.places) EXPECT_NE(s.find_static(p.support), nullptr) << p.name;
}

TEST(BundledScenes, Tables) {
  const Scene s = load_scene(kScenes + "/tables.yaml");
  EXPECT_EQ(s.name, "tables");
  expect_robot(s);
  expect_about(s.environment_triangles(), kTablesTriangles);
  EXPECT_EQ(s.environment_triangles(), count_triangles(s));
  // The robot between three tables, four places on each, bottles, cereal boxes and boxes.
  for (const char* table : {"table1", "table2", "table3"}) {
    ASSERT_NE(s.find_static(table), nullptr) << table;
    int places = 0;
    for (const Place& p : s.places) places += p.support == table;
    EXPECT_EQ(places, 4) << table;
  }
  for (const char* m : {"red_box", "bottle1", "cereal1"}) EXPECT_NE(s.find_movable(m), nullptr);
  expect_consistent_objects(s);
  // Places lie on the table tops (table_height = 0.72 m).
  for (const Place& p : s.places) EXPECT_NEAR(p.X_WP.translation().z(), 0.72, 1e-12) << p.name;
  EXPECT_EQ(s.options.default_goal, "(on red_box table2_p1)");
  EXPECT_DOUBLE_EQ(s.options.safety_distance, 0.01);
}

TEST(BundledScenes, DexterityWithAndWithoutBoard) {
  const Scene plain = load_scene(kScenes + "/dexterity.yaml");
  const Scene board = load_scene(kScenes + "/dexterity_board.yaml");
  expect_robot(plain);
  expect_robot(board);
  expect_about(plain.environment_triangles(), kDexterityTriangles);
  expect_about(board.environment_triangles(), kDexterityTriangles);
  EXPECT_EQ(plain.environment_triangles(), count_triangles(plain));
  expect_consistent_objects(plain);
  expect_consistent_objects(board);
  // The board variant is the plain scene (via `extends`) plus one static object.
  EXPECT_EQ(board.name, "dexterity_board");
  EXPECT_EQ(plain.find_static("rear_board"), nullptr);
  ASSERT_NE(board.find_static("rear_board"), nullptr);
  EXPECT_EQ(board.statics.size(), plain.statics.size() + 1);
  EXPECT_EQ(board.movables.size(), plain.movables.size());
  EXPECT_EQ(board.places.size(), plain.places.size());
  // 60 cm cubes, each with a 15 cm hole in every side.
  const SceneObject* cube = plain.find_static("front_lower");
  ASSERT_NE(cube, nullptr);
  EXPECT_TRUE(
      cube->mesh_O.aabb().extent().isApprox(Vec3::Constant(0.60), 1e-6))  // assimp reads floats
      << cube->mesh_O.aabb().extent().transpose();
  EXPECT_TRUE(cube->mesh_O.is_closed());
  // Small cubes of about 8 cm stand on the stacks.
  for (const MovableObject& m : plain.movables) {
    const Vec3 size = m.mesh_O.aabb().extent();
    EXPECT_GT(size.minCoeff(), 0.06) << m.name;
    EXPECT_LT(size.maxCoeff(), 0.09) << m.name;
  }
  EXPECT_NE(plain.find_place("front_hole"), nullptr);
}

// ---------------------------------------------------------------------------------------------
// Malformed files. Each case is a small scene text named "bad.yaml" and names the line of the
// offending node and a token on that line: the reported column must be the token's (1-based, as
// editors count), so the message points exactly at what is wrong.

const std::string kRobot = "robot:\n  urdf: robot/attache_arm.urdf\n";  // lines 1-2

struct Expected {
  int line;
  std::string at;       ///< text the location must point at (first occurrence on that line)
  std::string message;  ///< must occur in the message
};

/// Line `line` (1-based) of `text`; "" past the end.
std::string line_of(const std::string& text, int line) {
  std::istringstream in(text);
  std::string s;
  for (int i = 1; std::getline(in, s); ++i)
    if (i == line) return s;
  return "";
}

void expect_parse_error(const std::string& yaml, const Expected& e) {
  const std::size_t pos = line_of(yaml, e.line).find(e.at);
  ASSERT_NE(pos, std::string::npos) << "test bug: '" << e.at << "' not on line " << e.line;
  const int column = static_cast<int>(pos) + 1;
  try {
    load_scene_from_string(yaml, "bad.yaml", kScenes);
    ADD_FAILURE() << "no error for:\n" << yaml;
  } catch (const ParseError& error) {
    EXPECT_EQ(error.code(), ExitCode::DataError);
    EXPECT_EQ(error.where().file, "bad.yaml");
    EXPECT_EQ(error.where().line, e.line) << error.what();
    EXPECT_EQ(error.where().column, column) << error.what() << "\nexpected at '" << e.at << "'";
    EXPECT_NE(error.message().find(e.message), std::string::npos)
        << "message: " << error.what() << "\nexpected to contain: " << e.message;
    const std::string prefix =
        "bad.yaml:" + std::to_string(e.line) + ":" + std::to_string(column) + ": error: ";
    EXPECT_EQ(std::string(error.what()).rfind(prefix, 0), 0u) << error.what();
  }
}

TEST(MalformedScene, MinimalSceneLoads) {
  // The base every malformed case below breaks in one place.
  const Scene s = load_scene_from_string(
      kRobot + "statics:\n  - name: floor\n    geometry: {box: [1, 1, 0.1]}\n", "ok.yaml", kScenes);
  EXPECT_EQ(s.name, "ok");  // no `name:`: the file's stem
  EXPECT_EQ(s.statics.size(), 1u);
  EXPECT_EQ(s.statics[0].mesh_O.num_triangles(), 12u);
}

TEST(MalformedScene, BadYaml) {
  // yaml-cpp notices an unclosed flow collection where the input ends.
  expect_parse_error(kRobot + "statics: [a, b\n", {4, "", "invalid YAML"});
  expect_parse_error(kRobot + "  name: [oops\n", {4, "", "invalid YAML"});
  expect_parse_error(kRobot + "statics:\n  - name: a\n   - name: b\n", {5, "-", "invalid YAML"});
  expect_parse_error(kRobot + "options: {safety_distance: 0.1}]\n", {3, "]", "invalid YAML"});
}

TEST(MalformedScene, EmptyFileAndNonMapRoot) {
  try {
    load_scene_from_string("", "bad.yaml", kScenes);
    ADD_FAILURE();
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml: error: empty scene file"), std::string::npos)
        << e.what();
  }
  expect_parse_error("- robot\n", {1, "-", "expected a map for the scene file, got a list"});
}

TEST(MalformedScene, MissingKeys) {
  expect_parse_error("name: lonely\n", {1, "name", "missing key 'robot' in the scene file"});
  expect_parse_error("robot:\n  base_pose: {xyz: [0, 0, 0]}\n",
                     {2, "base_pose", "missing key 'urdf' in 'robot'"});
  expect_parse_error(kRobot + "statics:\n  - geometry: {box: [1, 1, 1]}\n",
                     {4, "geometry", "missing key 'name' in statics[0]"});
  expect_parse_error(kRobot + "statics:\n  - name: floor\n",
                     {4, "name", "missing key in statics[0]: expected one of geometry, parts"});
  expect_parse_error(kRobot + "statics:\n  - {name: t, geometry: {cylinder: {radius: 0.1}}}\n",
                     {4, "{radius", "missing key 'length' in the cylinder of static object 't'"});
  expect_parse_error(kRobot +
                         "movables:\n  - {name: m, pose: {xyz: [0, 0, 0]}, geometry: {box: [0.05, "
                         "0.05, 0.05]}}\n",
                     {4, "{name", "missing key 'grasps' in movable object 'm'"});
}

TEST(MalformedScene, WrongTypes) {
  expect_parse_error(
      kRobot + "statics:\n  - {name: floor, geometry: {box: big}}\n",
      {4, "big", "expected a list of 3 numbers for box size [x, y, z], got a scalar"});
  expect_parse_error(kRobot + "statics:\n  - {name: floor, geometry: {box: [1, 1]}}\n",
                     {4, "[1, 1]", "expected 3 numbers for box size [x, y, z], got 2"});
  expect_parse_error(kRobot + "options:\n  safety_distance: [0.01]\n",
                     {4, "[0.01]", "expected a number for 'safety_distance', got a list"});
  expect_parse_error(kRobot + "statics: {floor: 1}\n",
                     {3, "{floor", "expected a list for 'statics', got a map"});
  expect_parse_error(kRobot + "statics:\n  - {name: floor, geometry: {box: [1, one, 1]}}\n",
                     {4, "one", "in box size [x, y, z][1]: unknown parameter 'one'"});
  expect_parse_error(kRobot +
                         "parameters: {w: 2 *}\nstatics:\n  - {name: f, geometry: {box: [w, "
                         "1, 1]}}\n",
                     {3, "2 *", "expression"});
  expect_parse_error(
      kRobot + "  initial_configuration: [0, 0, 0]\n",
      {3, "[0, 0, 0]", "'initial_configuration' has 3 values, robot 'attache_arm' has 7 DOF"});
  expect_parse_error(kRobot + "  initial_configuration: [0, 3, 0, 0, 0, 0, 0]\n",
                     {3, "3", "is 3, outside its limits"});
  expect_parse_error(kRobot + "statics:\n  - {name: floor, geometry: {box: [1, 1, -1]}}\n",
                     {4, "[1, 1, -1]", "box size must be positive, got -1"});
  expect_parse_error(
      kRobot + "statics:\n  - {name: f, color: [2, 0, 0], geometry: {box: [1, 1, 1]}}\n",
      {4, "2, 0, 0", "components must lie in [0, 1], got 2"});
}

TEST(MalformedScene, UnknownKeys) {
  expect_parse_error(kRobot + "stattics: []\n",
                     {3, "stattics", "unknown key 'stattics' in the scene file"});
  expect_parse_error(kRobot + "statics:\n  - {name: floor, geometry: {boxx: [1, 1, 1]}}\n",
                     {4, "boxx", "unknown key 'boxx' in the geometry of static object 'floor'"});
  expect_parse_error(
      "robot:\n  urdf: robot/attache_arm.urdf\n  tool: tool0\n",
      {3, "tool", "unknown key 'tool' in 'robot' (expected one of: urdf, tool_link"});
  expect_parse_error(kRobot +
                         "statics:\n  - {name: floor, geometry: {box: [1, 1, 1]}, "
                         "pose: {xyz: [0, 0, 0], rpy_degrees: [0, 0, 0]}}\n",
                     {4, "rpy_degrees", "unknown key 'rpy_degrees'"});
}

TEST(MalformedScene, UnknownFilesAndReferences) {
  expect_parse_error(kRobot + "statics:\n  - {name: f, geometry: {mesh: meshes/nope.obj}}\n",
                     {4, "meshes/", "mesh file 'meshes/nope.obj' not found (looked in: "});
  expect_parse_error("robot:\n  urdf: robot/missing.urdf\n",
                     {2, "robot/", "robot URDF 'robot/missing.urdf' not found"});
  expect_parse_error(kRobot + "places:\n  - {name: p, support: table9, xyz: [0, 0, 0]}\n",
                     {4, "table9", "place 'p' refers to unknown static object 'table9'"});
  expect_parse_error(
      kRobot +
          "statics:\n  - {name: t, geometry: {box: [1, 1, 1]}}\nplaces:\n"
          "  - {name: p, support: t, xyz: [0, 0, 0.5]}\nmovables:\n"
          "  - {name: m, place: q, geometry: {box: [0.05, 0.05, 0.05]}, grasps: [g]}\n",
      {8, "q,", "movable object 'm' stands on unknown place 'q'"});
  expect_parse_error(kRobot +
                         "statics:\n  - {name: t, geometry: {box: [1, 1, 1]}}\n"
                         "  - {name: T, geometry: {box: [1, 1, 1]}}\n",
                     {5, "T,", "duplicate name 'T' (first used at bad.yaml:4:12"});
  expect_parse_error(kRobot +
                         "movables:\n  - {name: m, pose: {xyz: [0, 0, 0]}, geometry: {box: "
                         "[0.05, 0.05, 0.05]}, grasps: [nope]}\n",
                     {4, "nope", "unknown grasp set 'nope'"});
  expect_parse_error(
      kRobot + "options:\n  default_goal: \"(on red_box table2_p1)\"\n",
      {4, "\"(on", "'default_goal' mentions 'red_box', which is no object or place"});
}

TEST(MalformedScene, MissingFileIsNoInput) {
  try {
    load_scene(kScenes + "/does_not_exist.yaml");
    ADD_FAILURE();
  } catch (const FileNotFoundError& e) {
    EXPECT_EQ(e.code(), ExitCode::NoInput);
    EXPECT_NE(std::string(e.what()).find("does_not_exist.yaml: cannot read file: no such file"),
              std::string::npos)
        << e.what();
  }
  try {
    load_scene(kScenes);
    ADD_FAILURE();
  } catch (const FileNotFoundError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot read file: is a directory"), std::string::npos)
        << e.what();
  }
}

// ---------------------------------------------------------------------------------------------
// `extends:` and parameters across files, through real files in a scratch folder.

class SceneFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("attache_scene_loader_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  fs::path dir_;
};

TEST_F(SceneFiles, DerivedParameterOverrideReachesTheBase) {
  const std::string derived =
      write("high_tables.yaml", "name: high\nextends: " + kScenes +
                                    "/tables.yaml\nparameters:\n  table_height: 0.80\n");
  const Scene s = load_scene(derived);
  EXPECT_EQ(s.name, "high");
  const Scene base = load_scene(kScenes + "/tables.yaml");
  ASSERT_EQ(s.places.size(), base.places.size());
  for (const Place& p : s.places) EXPECT_NEAR(p.X_WP.translation().z(), 0.80, 1e-12) << p.name;
  // Table legs grow with the top: the mesh reaches the new height.
  EXPECT_NEAR(s.find_static("table1")->mesh_O.aabb().max.z(), 0.80, 1e-9);
  EXPECT_EQ(s.environment_triangles(), base.environment_triangles());
}

TEST_F(SceneFiles, ErrorsInABaseFileNameTheBaseFile) {
  write("base.yaml", kRobot + "statics:\n  - {name: f, geometry: {box: [1, 1, w]}}\n");
  const std::string derived = write("derived.yaml", "extends: base.yaml\n");
  try {
    load_scene(derived);
    ADD_FAILURE();
  } catch (const ParseError& e) {
    EXPECT_EQ(e.where().file, (dir_ / "base.yaml").string()) << e.what();
    EXPECT_EQ(e.where().line, 4);
    EXPECT_NE(e.message().find("unknown parameter 'w'"), std::string::npos) << e.what();
  }
  // ... and the derived file can supply the parameter the base lacks.
  write("fixed.yaml", "extends: base.yaml\nparameters: {w: 0.5}\n");
  EXPECT_EQ(load_scene((dir_ / "fixed.yaml").string()).statics.size(), 1u);
}

TEST_F(SceneFiles, ExtendsCycleAndMissingBase) {
  const std::string a = write("a.yaml", "extends: b.yaml\n");
  write("b.yaml", "extends: a.yaml\n");
  try {
    load_scene(a);
    ADD_FAILURE();
  } catch (const ParseError& e) {
    EXPECT_NE(e.message().find("'extends' cycle"), std::string::npos) << e.what();
  }
  const std::string c = write("c.yaml", kRobot + "extends: nowhere.yaml\n");
  try {
    load_scene(c);
    ADD_FAILURE();
  } catch (const ParseError& e) {
    EXPECT_EQ(e.where().line, 3);
    EXPECT_EQ(e.where().column, 10);
    EXPECT_NE(e.message().find("'nowhere.yaml' named by 'extends' not found"), std::string::npos)
        << e.what();
  }
}

TEST_F(SceneFiles, MeshThatIsNotAMesh) {
  write("junk.obj", "this is not an OBJ file\n");
  try {
    load_scene(write("s.yaml", kRobot + "statics:\n  - {name: f, geometry: {mesh: junk.obj}}\n"));
    ADD_FAILURE();
  } catch (const ParseError& e) {
    EXPECT_EQ(e.where().line, 4) << e.what();
    EXPECT_NE(e.message().find("cannot load mesh file"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace attache
