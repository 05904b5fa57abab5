#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

#include "core/error.h"
#include "core/mesh_io.h"
#include "core/primitives.h"
#include "core/robot_model.h"

namespace attache {
namespace {

namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
const std::string kRobotDir = std::string(ATTACHE_SOURCE_DIR) + "/resources/robot";
const std::string kRobotUrdf = kRobotDir + "/attache_arm.urdf";

TEST(BundledRobot, StructureMatchesTheIiwaLayout) {
  const auto robot = RobotModel::from_urdf_file(kRobotUrdf);
  EXPECT_EQ(robot->name(), "attache_arm");
  ASSERT_EQ(robot->dof(), 7);
  EXPECT_EQ(robot->links().size(), 13u);
  EXPECT_EQ(robot->links()[robot->tool_link()].name, "tool0");
  EXPECT_EQ(robot->links()[0].name, "base_link");

  const double limits_deg[7] = {170, 120, 170, 120, 170, 120, 175};
  const double speeds_deg[7] = {98, 98, 100, 130, 140, 180, 180};
  const Vec3 axes[7] = {Vec3::UnitZ(), Vec3::UnitY(), Vec3::UnitZ(), -Vec3::UnitY(),
                        Vec3::UnitZ(), Vec3::UnitY(), Vec3::UnitZ()};
  for (int i = 0; i < 7; ++i) {
    const Joint& j = robot->joints()[robot->joint_of_q(i)];
    EXPECT_EQ(j.name, "joint_" + std::to_string(i + 1));
    EXPECT_EQ(j.type, JointType::Revolute);
    EXPECT_EQ(j.q_index, i);
    EXPECT_TRUE(j.axis_J.isApprox(axes[i])) << j.name;
    EXPECT_NEAR(robot->lower_limits()[i], -limits_deg[i] * kDeg, 1e-6);
    EXPECT_NEAR(robot->upper_limits()[i], limits_deg[i] * kDeg, 1e-6);
    EXPECT_NEAR(robot->velocity_limits()[i], speeds_deg[i] * kDeg, 1e-6);
  }
  // Parents before children, and each link's parent joint points back at it.
  for (std::size_t l = 1; l < robot->links().size(); ++l) {
    const Joint& j = robot->joints()[robot->links()[l].parent_joint];
    EXPECT_EQ(j.child_link, static_cast<int>(l));
    EXPECT_LT(j.parent_link, static_cast<int>(l));
  }
}

TEST(BundledRobot, CollisionMeshesAreClosedAndAboutTheThePapersSize) {
  const auto robot = RobotModel::from_urdf_file(kRobotUrdf);
  // The paper's robot has 2400 triangles; ours is generated to match within a few percent.
  EXPECT_GE(robot->total_triangles(), 2300u);
  EXPECT_LE(robot->total_triangles(), 2500u);
  for (const Link& link : robot->links()) {
    if (link.name == "tool0") {
      EXPECT_TRUE(link.collision_L.empty());
      continue;
    }
    SCOPED_TRACE(link.name);
    EXPECT_TRUE(link.collision_L.is_closed());
    EXPECT_GT(link.collision_L.signed_volume(), 0.0);
  }
  // The base is a ~0.6 x 0.6 x 0.4 m box kept off the floor.
  const Aabb base = robot->links()[0].collision_L.aabb();
  EXPECT_NEAR(base.extent().x(), 0.6, 0.02);
  EXPECT_NEAR(base.extent().y(), 0.6, 0.02);
  EXPECT_GT(base.min.z(), 0.01);
  // Where two links share a joint housing, the display mesh of the first has it slightly
  // smaller so the two do not z-fight on screen (resources/robot/generate_robot.py); collision
  // meshes are what planning uses and keep the full housing.
  for (const char* name : {"link_1", "link_3", "link_5"}) {
    SCOPED_TRACE(name);
    const Link& l = robot->links()[robot->link_index(name)];
    ASSERT_FALSE(l.visual_L.empty());
    EXPECT_EQ(l.visual_L.num_triangles(), l.collision_L.num_triangles());
    EXPECT_LT(l.visual_L.aabb().max.z(), l.collision_L.aabb().max.z() - 0.001);
  }
  // Neighbouring arm links get different colours so the arm reads well on screen.
  for (int i = 1; i <= 7; ++i) {
    const int a = robot->link_index("link_" + std::to_string(i - 1));
    const int b = robot->link_index("link_" + std::to_string(i));
    EXPECT_FALSE(robot->links()[a].rgba.isApprox(robot->links()[b].rgba)) << i;
  }
}

TEST(BundledRobot, GripperIsOpenForSixToEightCentimetreObjects) {
  const auto robot = RobotModel::from_urdf_file(kRobotUrdf);
  const int left = robot->link_index("gripper_finger_left");
  const int right = robot->link_index("gripper_finger_right");
  const int gripper = robot->link_index("gripper_base");
  ASSERT_GE(left, 0);
  ASSERT_GE(right, 0);
  ASSERT_GE(gripper, 0);
  // Finger pads in the gripper frame: fixed joint poses applied to the finger meshes.
  const auto pads_in_gripper = [&](int finger) {
    const Joint& j = robot->joints()[robot->links()[finger].parent_joint];
    EXPECT_EQ(j.type, JointType::Fixed);
    EXPECT_EQ(j.parent_link, gripper);
    return robot->links()[finger].collision_L.transformed(j.X_PJ).aabb();
  };
  const Aabb l = pads_in_gripper(left), r = pads_in_gripper(right);
  const double opening = l.min.y() - r.max.y();
  EXPECT_GT(opening, 0.082);
  EXPECT_LT(opening, 0.095);
  // tool0 sits between the pads.
  const Joint& tool = robot->joints()[robot->links()[robot->tool_link()].parent_joint];
  const Vec3 p = tool.X_PJ.translation();
  EXPECT_NEAR(p.y(), 0.0, 1e-9);
  EXPECT_GT(p.z(), l.min.z());
  EXPECT_LT(p.z(), l.max.z());
  EXPECT_TRUE(tool.X_PJ.linear().isIdentity(1e-12));  // z points out of the gripper like the flange
}

TEST(BundledRobot, AdjacencyCoversJointsAndRigidGroups) {
  const auto robot = RobotModel::from_urdf_file(kRobotUrdf);
  const auto id = [&](const char* name) {
    const int i = robot->link_index(name);
    EXPECT_GE(i, 0) << name;
    return i;
  };
  EXPECT_TRUE(robot->adjacent(id("link_1"), id("link_2")));
  EXPECT_TRUE(robot->adjacent(id("link_2"), id("link_1")));
  EXPECT_TRUE(robot->adjacent(id("base_link"), id("link_0")));
  EXPECT_TRUE(robot->adjacent(id("link_7"), id("gripper_base")));
  // Both fingers and the gripper body are one rigid group.
  EXPECT_TRUE(robot->adjacent(id("gripper_finger_left"), id("gripper_finger_right")));
  EXPECT_TRUE(robot->adjacent(id("link_7"), id("gripper_finger_left")));
  EXPECT_FALSE(robot->adjacent(id("link_1"), id("link_3")));
  EXPECT_FALSE(robot->adjacent(id("base_link"), id("link_1")));
  EXPECT_FALSE(robot->adjacent(id("link_6"), id("gripper_base")));
  EXPECT_FALSE(robot->adjacent(id("base_link"), id("gripper_finger_left")));
  for (const auto& [a, b] : robot->adjacent_pairs()) EXPECT_LT(a, b);
  EXPECT_TRUE(std::is_sorted(robot->adjacent_pairs().begin(), robot->adjacent_pairs().end()));
}

TEST(BundledRobot, CommittedFilesMatchTheGenerator) {
  if (std::system("python3 --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "python3 absent";
  const std::string cmd = "python3 '" + kRobotDir + "/generate_robot.py' --check > /dev/null";
  EXPECT_EQ(std::system(cmd.c_str()), 0)
      << "resources/robot is stale: run python3 resources/robot/generate_robot.py";
}

/// URDF snippets written to a fresh folder per test.
class UrdfTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("attache_urdf_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) const {
    const fs::path p = dir_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
  }
  /// Expects a ParseError at `line` whose message contains `needle`.
  void expect_parse_error(const std::string& xml, int line, const std::string& needle) {
    const std::string file = write("robot.urdf", xml);
    try {
      RobotModel::from_urdf_file(file);
      FAIL() << "expected ParseError containing '" << needle << "'";
    } catch (const ParseError& e) {
      EXPECT_EQ(e.code(), ExitCode::DataError);
      EXPECT_EQ(e.where().file, file);
      EXPECT_EQ(e.where().line, line) << e.what();
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      const std::string prefix = line > 0 ? file + ":" + std::to_string(line) + ":" : file + ":";
      EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
    }
  }
  fs::path dir_;
};

const char* kPrimitiveRobot = R"(<?xml version="1.0"?>
<robot name="prims">
  <material name="red"><color rgba="1 0 0 1"/></material>
  <link name="base">
    <visual><geometry><box size="0.1 0.1 0.1"/></geometry><material name="red"/></visual>
    <collision><origin xyz="0 0 0.05"/><geometry><box size="0.2 0.4 0.1"/></geometry></collision>
  </link>
  <link name="arm">
    <collision><origin xyz="0 0 0.25"/><geometry><cylinder radius="0.05" length="0.5"/></geometry></collision>
    <collision><origin xyz="0 0 0.5" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.05" length="0.2"/></geometry></collision>
  </link>
  <link name="slider">
    <visual><geometry><sphere radius="0.03"/></geometry>
      <material name="blue"><color rgba="0 0 1 0.5"/></material></visual>
    <collision><geometry><sphere radius="0.03"/></geometry></collision>
  </link>
  <link name="wheel"/>
  <link name="tip"/>
  <joint name="z_spin" type="continuous">
    <parent link="base"/><child link="arm"/><origin xyz="0 0 0.1"/><axis xyz="0 0 2"/>
  </joint>
  <joint name="wheel_spin" type="revolute">
    <parent link="base"/><child link="wheel"/><origin xyz="0.3 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" velocity="2" effort="1"/>
  </joint>
  <joint name="slide" type="prismatic">
    <parent link="arm"/><child link="slider"/><origin xyz="0 0 0.5"/><axis xyz="1 0 0"/>
    <limit lower="-0.1" upper="0.2" velocity="0.5" effort="10"/>
  </joint>
  <joint name="tip_mount" type="fixed">
    <parent link="slider"/><child link="tip"/><origin xyz="0 0 0.03"/>
  </joint>
</robot>
)";

TEST_F(UrdfTest, PrimitivesJointTypesMaterialsAndDefaultTool) {
  const auto robot = RobotModel::from_urdf_file(write("prims.urdf", kPrimitiveRobot));
  ASSERT_EQ(robot->dof(), 3);
  // Configuration order follows the file's joint order; links are parents first.
  EXPECT_EQ(robot->joints()[robot->joint_of_q(0)].name, "z_spin");
  EXPECT_EQ(robot->joints()[robot->joint_of_q(1)].name, "wheel_spin");
  EXPECT_EQ(robot->joints()[robot->joint_of_q(2)].name, "slide");
  const Joint& spin = robot->joints()[robot->joint_of_q(0)];
  EXPECT_EQ(spin.type, JointType::Revolute);  // continuous: one turn each way
  EXPECT_NEAR(spin.lower, -kPi, 1e-12);
  EXPECT_NEAR(spin.upper, kPi, 1e-12);
  EXPECT_TRUE(spin.axis_J.isApprox(Vec3::UnitZ()));  // normalised
  EXPECT_TRUE(spin.X_PJ.translation().isApprox(Vec3(0, 0, 0.1)));
  const Joint& slide = robot->joints()[robot->joint_of_q(2)];
  EXPECT_EQ(slide.type, JointType::Prismatic);
  EXPECT_DOUBLE_EQ(robot->lower_limits()[2], -0.1);
  EXPECT_DOUBLE_EQ(robot->upper_limits()[2], 0.2);
  EXPECT_DOUBLE_EQ(robot->velocity_limits()[2], 0.5);
  EXPECT_DOUBLE_EQ(robot->velocity_limits()[0], 0.0);  // continuous without <limit>: unknown

  // Tool: no "tool0", so the deepest link of the longest actuated chain.
  EXPECT_EQ(robot->links()[robot->tool_link()].name, "tip");

  // Collision elements merged in the link frame with their origins.
  const Link& base = robot->links()[robot->link_index("base")];
  EXPECT_EQ(base.collision_L.num_triangles(), 12u);
  EXPECT_TRUE(base.collision_L.aabb().min.isApprox(Vec3(-0.1, -0.2, 0)));
  EXPECT_TRUE(base.collision_L.aabb().max.isApprox(Vec3(0.1, 0.2, 0.1)));
  EXPECT_TRUE(base.rgba.isApprox(Eigen::Vector4f(1, 0, 0, 1)));  // global material by name
  const Link& arm = robot->links()[robot->link_index("arm")];
  EXPECT_EQ(arm.collision_L.num_triangles() % 2, 0u);
  const Aabb arm_box = arm.collision_L.aabb();
  EXPECT_NEAR(arm_box.min.z(), 0.0, 1e-12);
  EXPECT_NEAR(arm_box.max.z(), 0.55, 1e-9);  // the crosswise cylinder's radius above z = 0.5
  EXPECT_NEAR(arm_box.max.y(), 0.1, 1e-9);   // rolled about x: its length now runs along y
  EXPECT_TRUE(arm.collision_L.is_closed());
  EXPECT_TRUE(arm.rgba.isApprox(Eigen::Vector4f(0.7f, 0.7f, 0.7f, 1)));  // no visual: grey
  const Link& slider = robot->links()[robot->link_index("slider")];
  EXPECT_TRUE(slider.rgba.isApprox(Eigen::Vector4f(0, 0, 1, 0.5f)));  // inline material
  EXPECT_NEAR(slider.collision_L.aabb().max.z(), 0.03, 1e-12);

  EXPECT_TRUE(robot->adjacent(robot->link_index("slider"), robot->link_index("tip")));
  EXPECT_FALSE(robot->adjacent(robot->link_index("wheel"), robot->link_index("arm")));

  Eigen::VectorXd q(3);
  q << 0.5, 0.2, 0.25;
  EXPECT_FALSE(robot->within_limits(q));
  EXPECT_TRUE(robot->within_limits(q, 0.06));
  q[2] = 0.1;
  EXPECT_TRUE(robot->within_limits(q));
  EXPECT_FALSE(robot->within_limits(Eigen::VectorXd::Zero(2)));
}

TEST_F(UrdfTest, ExplicitToolLink) {
  const std::string file = write("prims.urdf", kPrimitiveRobot);
  EXPECT_EQ(RobotModel::from_urdf_file(file, "wheel")->links()[0].name, "base");
  EXPECT_EQ(RobotModel::from_urdf_file(file, "wheel")->tool_link(),
            RobotModel::from_urdf_file(file)->link_index("wheel"));
  EXPECT_THROW(RobotModel::from_urdf_file(file, "no_such_link"), ParseError);
}

TEST_F(UrdfTest, MeshReferencesResolveRelativePackageAndFileUrls) {
  fs::create_directories(dir_ / "meshes");
  save_mesh(make_box(Vec3(1, 2, 3)), (dir_ / "meshes" / "box.stl").string());
  const std::string abs = (dir_ / "meshes" / "box.stl").string();
  const std::string xml = R"(<robot name="m">
  <link name="a"><collision><geometry><mesh filename="meshes/box.stl" scale="0.1 0.1 0.1"/></geometry></collision></link>
  <link name="b"><collision><geometry><mesh filename="package://my_robot/meshes/box.stl"/></geometry></collision></link>
  <link name="c"><collision><geometry><mesh filename="file://)" +
                          abs + R"("/></geometry></collision></link>
  <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
  <joint name="bc" type="fixed"><parent link="b"/><child link="c"/></joint>
</robot>)";
  const auto robot = RobotModel::from_urdf_file(write("urdf/../robot.urdf", xml));
  ASSERT_EQ(robot->links().size(), 3u);
  EXPECT_EQ(robot->dof(), 0);
  EXPECT_NEAR(robot->links()[0].collision_L.signed_volume(), 6e-3, 1e-9);
  EXPECT_NEAR(robot->links()[1].collision_L.signed_volume(), 6.0, 1e-6);
  EXPECT_NEAR(robot->links()[2].collision_L.signed_volume(), 6.0, 1e-6);
  EXPECT_EQ(robot->total_triangles(), 36u);
}

TEST_F(UrdfTest, MissingFileIsFileNotFound) {
  try {
    RobotModel::from_urdf_file((dir_ / "absent.urdf").string());
    FAIL() << "expected FileNotFoundError";
  } catch (const FileNotFoundError& e) {
    EXPECT_EQ(e.code(), ExitCode::NoInput);
    EXPECT_NE(std::string(e.what()).find("absent.urdf"), std::string::npos);
  }
}

TEST_F(UrdfTest, MalformedXmlReportsLineAndColumn) {
  expect_parse_error("<robot name=\"r\">\n  <link name=\"a\">\n  </lnk>\n</robot>\n", 3,
                     "malformed XML");
  expect_parse_error("", 0, "malformed XML");
  expect_parse_error("<?xml version=\"1.0\"?>\n<sdf version=\"1.6\"/>\n", 2, "<robot>");
}

TEST_F(UrdfTest, UnknownMeshFileNamesTheElement) {
  expect_parse_error(R"(<robot name="r">
  <link name="a">
    <collision>
      <geometry>
        <mesh filename="meshes/missing.stl"/>
      </geometry>
    </collision>
  </link>
</robot>
)",
                     5, "meshes/missing.stl");
}

TEST_F(UrdfTest, VisualsAreMergedForDisplayAndLeaveCollisionAlone) {
  const auto robot = RobotModel::from_urdf_file(write("robot.urdf", R"(<robot name="v">
  <link name="a">
    <visual><origin xyz="0 0 1"/><geometry><box size="0.2 0.2 0.2"/></geometry></visual>
    <visual><geometry><sphere radius="0.05"/></geometry></visual>
    <collision><geometry><box size="1 1 1"/></geometry></collision>
  </link>
  <link name="b"><collision><geometry><box size="1 2 3"/></geometry></collision></link>
  <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
</robot>)"));
  const Link& a = robot->links()[robot->link_index("a")];
  // Both visuals, each at its origin; the collision box untouched.
  EXPECT_NEAR(a.visual_L.aabb().max.z(), 1.1, 1e-12);
  EXPECT_NEAR(a.visual_L.aabb().min.z(), -0.05, 1e-9);
  EXPECT_GT(a.visual_L.num_triangles(), 12u);
  EXPECT_EQ(&a.display_L(), &a.visual_L);
  EXPECT_EQ(a.collision_L.num_triangles(), 12u);
  EXPECT_NEAR(a.collision_L.aabb().max.z(), 0.5, 1e-12);
  EXPECT_EQ(robot->total_triangles(), 24u);  // collision triangles only
  // No visual: a view draws the collision mesh.
  const Link& b = robot->links()[robot->link_index("b")];
  EXPECT_TRUE(b.visual_L.empty());
  EXPECT_EQ(&b.display_L(), &b.collision_L);
}

TEST_F(UrdfTest, BrokenVisualMeshIsParseErrorAtItsElement) {
  expect_parse_error(R"(<robot name="r">
  <link name="a">
    <visual><geometry><box size="1 1 1"/></geometry></visual>
    <visual>
      <geometry><mesh filename="meshes/no_such_visual.dae"/></geometry>
    </visual>
    <collision><geometry><box size="1 1 1"/></geometry></collision>
  </link>
</robot>
)",
                     5, "no_such_visual.dae");
}

TEST_F(UrdfTest, GarbageMeshFileIsParseErrorAtTheMeshElement) {
  write("bad.stl", "this is not an STL file at all\n\x01\x02\x03");
  expect_parse_error(R"(<robot name="r">
  <link name="a">
    <collision><geometry><box size="1 1 1"/></geometry></collision>
    <collision><geometry><mesh filename="bad.stl"/></geometry></collision>
  </link>
</robot>
)",
                     4, "bad.stl");
}

TEST_F(UrdfTest, SemanticErrorsPointAtTheOffendingElement) {
  // urdfdom's own checks (missing limits on a revolute joint), located by the joint's name.
  expect_parse_error(R"(<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="revolute">
    <parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
  </joint>
</robot>
)",
                     4, "j");
  // urdfdom drops a collision element with a bad number but returns a model: still an error.
  expect_parse_error(R"(<robot name="r">
  <link name="a">
    <collision><origin xyz="0 zero 0"/><geometry><box size="1 1 1"/></geometry></collision>
  </link>
</robot>
)",
                     2, "zero");
  expect_parse_error(R"(<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="free" type="floating">
    <parent link="a"/><child link="b"/>
  </joint>
</robot>
)",
                     4, "unsupported joint type");
  expect_parse_error(R"(<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="prismatic">
    <parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <limit lower="1" upper="-1" velocity="1" effort="1"/>
  </joint>
</robot>
)",
                     4, "invalid limits");
  expect_parse_error(R"(<robot name="r">
  <link name="a"/>
  <joint name="j" type="fixed">
    <parent link="a"/><child link="ghost"/>
  </joint>
</robot>
)",
                     3, "ghost");
}

}  // namespace
}  // namespace attache
