// The PLY check that runs before assimp (core/ply_check.h): every malformed header or body is a
// ParseError at the right line and column, well-formed ASCII and binary files pass, and
// load_mesh applies the check to .ply files and to PLY content under an unknown extension.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/mesh_io.h"
#include "core/ply_check.h"
#include "core/primitives.h"
#include "tests/robustness/scratch_dir_test.h"

namespace attache {
namespace {

namespace fs = std::filesystem;

const std::string kTetHeader =
    "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
    "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n";
const std::string kTetBody = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

class PlyCheckTest : public test::ScratchDirTest {
 protected:
  PlyCheckTest() : ScratchDirTest("attache_ply_check_") {}

  /// The ParseError's message for `bytes`, with "file:line:column: error: " replaced by "L:C ".
  std::string error_of(const std::string& bytes) const {
    const std::string file = write("input.ply", bytes);
    try {
      check_ply_file(file);
    } catch (const ParseError& e) {
      EXPECT_EQ(e.where().file, file);
      EXPECT_EQ(e.code(), ExitCode::DataError);
      return std::to_string(e.where().line) + ":" + std::to_string(e.where().column) + " " +
             e.message();
    }
    return "accepted";
  }
};

TEST_F(PlyCheckTest, WellFormedAsciiAndBinaryFilesPass) {
  EXPECT_EQ(error_of(kTetHeader + kTetBody), "accepted");
  EXPECT_EQ(error_of("ply\r\nformat ascii 1.0\r\ncomment made by hand\r\nelement vertex 1\r\n"
                     "property double x\r\nend_header\r\n1.5e-3\r\n"),
            "accepted");
  // assimp's own binary writer (little endian) and a reload through load_mesh.
  const std::string file = (dir_ / "capsule.ply").string();
  const TriangleMesh capsule = make_capsule(0.05, 0.2, 12, 3);
  save_mesh(capsule, file);
  EXPECT_NO_THROW(check_ply_file(file));
  EXPECT_EQ(load_mesh(file).num_triangles(), capsule.num_triangles());
}

TEST_F(PlyCheckTest, TheAssimpHangFindingIsRejectedAtItsElementLine) {
  // The fuzz finding (tests/fuzz/regressions/mesh/ply-face-count-...-hang), reduced: an element
  // line with extra tokens and no end_header. assimp 5.2.5 spins on it for minutes.
  const std::string hang =
      "ply\nformat ascii 1.0\nelement vertex 12\nproperty float x\nproperty float y\n"
      "property float z\nelement face 20012 0.015 -0.004\n0.012 0 -0.004\n";
  EXPECT_EQ(error_of(hang), "7:20 invalid PLY file: expected 'element NAME COUNT' (5 tokens)");
  const std::string file = write("hang.ply", hang);
  EXPECT_THROW(load_mesh(file), ParseError);
}

TEST_F(PlyCheckTest, MalformedHeadersNameLineAndColumn) {
  EXPECT_EQ(error_of("plx\n"), "1:1 invalid PLY file: the first line must be 'ply'");
  EXPECT_EQ(error_of("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"),
            "5:1 invalid PLY file: the header ends without 'end_header'");
  EXPECT_EQ(error_of("ply\nformat ascii 2.0\n"),
            "2:14 invalid PLY file: unsupported version '2.0'");
  EXPECT_EQ(error_of("ply\nformat text 1.0\n"), "2:8 invalid PLY file: unknown format 'text'");
  EXPECT_EQ(error_of("ply\nelement vertex 1\n"),
            "2:1 invalid PLY file: element before the 'format' line");
  EXPECT_EQ(error_of("ply\nformat ascii 1.0\nelement vertex -3\n"),
            "3:16 invalid PLY file: element count '-3' is not a non-negative integer");
  EXPECT_EQ(error_of("ply\nformat ascii 1.0\nelement vertex 2\nproperty flaot x\n"),
            "4:10 invalid PLY file: unknown property type 'flaot'");
  EXPECT_EQ(error_of("ply\nformat ascii 1.0\nelement f 2\nproperty list float int v\n"),
            "4:15 invalid PLY file: list count type 'float' is not an integer type");
  EXPECT_EQ(error_of("ply\nformat ascii 1.0\nproperty float x\n"),
            "3:1 invalid PLY file: property before any element");
  EXPECT_EQ(error_of("ply\nformat ascii 1.0\nelemnt vertex 2\n").substr(0, 45),
            "3:1 invalid PLY file: unknown header keyword ");
  EXPECT_EQ(error_of("ply\nformat ascii 1.0\n\nend_header\n"),
            "3:1 invalid PLY file: empty line in the header");
  // An element with rows but nothing to read would make a reader loop without consuming input.
  EXPECT_EQ(error_of("ply\nformat ascii 1.0\nelement vertex 4000000000\nend_header\n"),
            "3:1 invalid PLY file: element 'vertex' has no properties");
  const std::string long_header =
      "ply\nformat ascii 1.0\ncomment " + std::string(kMaxPlyHeaderBytes, 'c') + "\n";
  EXPECT_NE(error_of(long_header).find("no 'end_header' within the first"), std::string::npos);
}

TEST_F(PlyCheckTest, AsciiBodiesMustHoldEveryDeclaredRow) {
  EXPECT_EQ(error_of(kTetHeader + "0 0 0\n1 0 0\n"),
            "12:1 invalid PLY file: the file ends before element 'vertex' row 3 of 4");
  EXPECT_EQ(error_of(kTetHeader + "0 0 0\n1 0\n"),
            "11:4 invalid PLY file: element 'vertex' row 2 of 4 is too short");
  EXPECT_EQ(error_of(kTetHeader + "0 0 0 7\n"),
            "10:7 invalid PLY file: extra value '7' in element 'vertex' row 1 of 4");
  EXPECT_EQ(error_of(kTetHeader + "0 0 zero\n"),
            "10:5 invalid PLY file: 'zero' in element 'vertex' row 1 of 4 is not a number");
  const std::string vertices = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
  EXPECT_EQ(error_of(kTetHeader + vertices + "300000 0 2 1\n"),
            "14:13 invalid PLY file: element 'face' row 1 of 4 is too short");
  EXPECT_EQ(error_of(kTetHeader + vertices + "-3 0 2 1\n"),
            "14:1 invalid PLY file: list length '-3' in element 'face' row 1 of 4 is not a "
            "non-negative integer");
}

TEST_F(PlyCheckTest, BinaryBodiesMustHoldEveryDeclaredRecord) {
  const std::string header =
      "ply\nformat binary_big_endian 1.0\nelement vertex 2\nproperty float x\n"
      "element face 1\nproperty list uint int vertex_indices\nend_header\n";
  const std::string vertices(8, '\0');
  // A list length of 2^32 - 1 entries in a file of a few bytes.
  EXPECT_EQ(error_of(header + vertices + std::string("\xff\xff\xff\xff", 4)),
            "0:0 invalid PLY file: binary data ends in element 'face' row 1 of 1 (declared on "
            "line 5)");
  EXPECT_EQ(error_of(header + std::string(7, '\0')).substr(0, 61),
            "0:0 invalid PLY file: binary data ends in element 'vertex' ro");
  EXPECT_EQ(error_of(header + vertices + std::string("\0\0\0\1\0\0\0\0", 8)), "accepted");
}

TEST_F(PlyCheckTest, LoadMeshChecksPlyContentUnderAnUnknownExtension) {
  EXPECT_TRUE(has_ply_magic(write("tet.txt", kTetHeader + kTetBody)));
  EXPECT_FALSE(has_ply_magic(write("tet.obj", "v 0 0 0\n")));
  EXPECT_FALSE(has_ply_magic((dir_ / "missing.ply").string()));
  const std::string broken = write("broken.txt", kTetHeader + "0 0 0\n");
  try {
    load_mesh(broken);
    FAIL() << "expected ParseError";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.where().line, 11) << e.what();
  }
}

}  // namespace
}  // namespace attache
