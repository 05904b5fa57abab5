// The COLLADA check that runs before assimp (core/collada_check.h): every character assimp's
// index readers would stall on, and every count that would size an allocation beyond what the
// file holds, is a ParseError at the right line and column; the shipped DAE seed and valid
// polylist/skin files pass; load_mesh applies the check to .dae files and COLLADA content under
// an unknown extension, and refuses zipped COLLADA.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/collada_check.h"
#include "core/error.h"
#include "core/mesh_io.h"
#include "tests/robustness/scratch_dir_test.h"

namespace attache {
namespace {

namespace fs = std::filesystem;

// A unit cube's 12 triangles on 8 corners (the <p> list is on line 7, its first index in column 4).
const std::string kHead =
    "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
    "<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">\n"
    "<library_geometries><geometry id=\"g\"><mesh>\n"
    "<source id=\"p\"><float_array id=\"pa\" count=\"24\">0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 "
    "1 1 1 0 1 1</float_array><technique_common><accessor source=\"#pa\" count=\"8\" "
    "stride=\"3\"><param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/><param "
    "name=\"Z\" type=\"float\"/></accessor></technique_common></source>\n"
    "<vertices id=\"v\"><input semantic=\"POSITION\" source=\"#p\"/></vertices>\n";
const std::string kCubeIndices =
    "0 2 1 0 3 2 4 5 6 4 6 7 0 1 5 0 5 4 1 2 6 1 6 5 2 3 7 2 7 6 3 0 4 3 4 7";
const std::string kTail =
    "</mesh></geometry></library_geometries>\n"
    "<library_visual_scenes><visual_scene id=\"s\"><node id=\"n\"><instance_geometry "
    "url=\"#g\"/></node></visual_scene></library_visual_scenes>\n"
    "<scene><instance_visual_scene url=\"#s\"/></scene>\n</COLLADA>\n";

std::string triangles(const std::string& indices, const std::string& count = "12") {
  return kHead + "<triangles count=\"" + count +
         "\"><input semantic=\"VERTEX\" source=\"#v\" offset=\"0\"/>\n<p>" + indices +
         "</p></triangles>\n" + kTail;
}

/// The cube as 12 polylist triangles; `vcount` replaces the 12 threes.
std::string polylist(const std::string& vcount = "3 3 3 3 3 3 3 3 3 3 3 3") {
  return kHead +
         "<polylist count=\"12\"><input semantic=\"VERTEX\" source=\"#v\" offset=\"0\"/>\n"
         "<vcount>" +
         vcount + "</vcount>\n<p>" + kCubeIndices + "</p></polylist>\n" + kTail;
}

/// The cube with a skin on one joint; `count`, `vcount` and `v` fill <vertex_weights> (line 10).
std::string skin(const std::string& count, const std::string& vcount, const std::string& v) {
  const std::string controller =
      "<library_controllers><controller id=\"c\"><skin source=\"#g\">"
      "<source id=\"j\"><Name_array id=\"ja\" count=\"1\">b</Name_array></source>"
      "<source id=\"w\"><float_array id=\"wa\" count=\"1\">1</float_array></source>"
      "<joints><input semantic=\"JOINT\" source=\"#j\"/></joints>\n"
      "<vertex_weights count=\"" +
      count + "\"><vcount>" + vcount + "</vcount><v>" + v +
      "</v></vertex_weights></skin></controller></library_controllers>\n";
  std::string file = triangles(kCubeIndices);
  file.insert(file.find("<library_visual_scenes>"), controller);
  return file;
}

class ColladaCheckTest : public test::ScratchDirTest {
 protected:
  ColladaCheckTest() : ScratchDirTest("attache_collada_check_") {}

  /// "L:C message" of the ParseError for `bytes`, or "accepted".
  std::string error_of(const std::string& bytes) const {
    const std::string file = write("input.dae", bytes);
    try {
      check_collada_file(file);
    } catch (const ParseError& e) {
      EXPECT_EQ(e.where().file, file);
      EXPECT_EQ(e.code(), ExitCode::DataError);
      EXPECT_EQ(e.message().rfind("invalid COLLADA file: ", 0), 0u) << e.message();
      return std::to_string(e.where().line) + ":" + std::to_string(e.where().column) + " " +
             e.message().substr(std::string("invalid COLLADA file: ").size());
    }
    return "accepted";
  }

  /// Just "L:C" of the error.
  std::string where_of(const std::string& bytes) const {
    const std::string message = error_of(bytes);
    return message.substr(0, message.find(' '));
  }
};

TEST_F(ColladaCheckTest, ValidFilesPassAndLoad) {
  EXPECT_EQ(error_of(triangles(kCubeIndices)), "accepted");
  EXPECT_EQ(error_of(polylist()), "accepted");
  EXPECT_EQ(error_of(skin("8", "1 1 1 1 1 1 1 1", "0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0")), "accepted");
  // Whitespace of every kind, character references to digits and spaces, CDATA, comments.
  EXPECT_EQ(error_of(triangles("\n\t0 2 1&#32;0 3 &#x32;\r\n" + kCubeIndices.substr(12) + " ")),
            "accepted");
  EXPECT_EQ(error_of(triangles("<![CDATA[" + kCubeIndices + "]]>")), "accepted");
  EXPECT_EQ(error_of(triangles(kCubeIndices + "<!-- ] -->")), "accepted");
  // What the check accepts assimp reads: the cube's 12 triangles.
  EXPECT_EQ(load_mesh(write("cube.dae", triangles(kCubeIndices))).num_triangles(), 12u);
  EXPECT_EQ(load_mesh(write("poly.dae", polylist())).num_triangles(), 12u);
}

TEST_F(ColladaCheckTest, TheShippedDaeSeedsPass) {
  const fs::path corpus = fs::path(ATTACHE_SOURCE_DIR) / "tests/fuzz/corpus/mesh";
  int seeds = 0;
  for (const auto& entry : fs::directory_iterator(corpus)) {
    if (entry.path().extension() != ".dae") continue;
    // Fuzz seeds carry the extension selector in byte 0.
    std::ifstream in(entry.path(), std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(error_of(bytes.substr(1)), "accepted") << entry.path();
    ++seeds;
  }
  EXPECT_GE(seeds, 1);
}

TEST_F(ColladaCheckTest, TheFuzzFindingIsRejectedAtItsBracket) {
  // tests/fuzz/regressions/mesh/dae-p-stray-bracket-assimp-oom: `]` in <p> on line 7, column 115
  // of the file (byte 0 selects the extension). assimp pushed zeros until 2 GB.
  const fs::path input =
      fs::path(ATTACHE_SOURCE_DIR) / "tests/fuzz/regressions/mesh/dae-p-stray-bracket-assimp-oom";
  std::ifstream in(input, std::ios::binary);
  ASSERT_TRUE(in.good()) << input;
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string file = write("finding.dae", bytes.substr(1));
  EXPECT_EQ(error_of(bytes.substr(1)).substr(0, 21), "7:115 unexpected ']' ");
  EXPECT_THROW(load_mesh(file), ParseError);
}

TEST_F(ColladaCheckTest, StallingCharactersInIndexListsNameLineAndColumn) {
  // Each of these made assimp 5.2.5's <p> loop push indices until memory ran out.
  EXPECT_EQ(where_of(triangles("0 2 1 ] " + kCubeIndices.substr(6))), "7:10");
  EXPECT_EQ(error_of(triangles("0 2 1 x " + kCubeIndices.substr(6))).substr(0, 20),
            "7:10 unexpected 'x' ");
  EXPECT_EQ(where_of(triangles("0 2 1,0 " + kCubeIndices.substr(8))), "7:9");
  EXPECT_EQ(where_of(triangles("0 2 1a " + kCubeIndices.substr(6))), "7:9");
  EXPECT_EQ(error_of(triangles("0 2 \f1 " + kCubeIndices.substr(6))).substr(0, 21),
            "7:8 unexpected '\\x0c'");
  EXPECT_EQ(where_of(triangles("0 2 \v1 " + kCubeIndices.substr(6))), "7:8");
  EXPECT_EQ(error_of(triangles("0 2 &#12;1 " + kCubeIndices.substr(6))).substr(0, 23),
            "7:8 unexpected '&#12;' ");
  EXPECT_EQ(where_of(triangles("0 2 &amp; " + kCubeIndices.substr(6))), "7:8");
  EXPECT_EQ(where_of(triangles("<![CDATA[0 2 ] " + kCubeIndices.substr(4) + "]]>")), "7:17");
  EXPECT_EQ(where_of(triangles("0 2 \xff " + kCubeIndices.substr(4))), "7:8");
  // A sign: assimp's strtol10 skips it (no loop) but reads -1 as index 0, a silently wrong mesh.
  EXPECT_EQ(error_of(triangles("0 2 -1 " + kCubeIndices.substr(6))).substr(0, 23),
            "7:8 negative value in t");
  EXPECT_EQ(where_of(triangles("0 2 -] " + kCubeIndices.substr(6))), "7:8");
  EXPECT_EQ(where_of(triangles("0 2 +1 " + kCubeIndices.substr(6))), "7:8");
  // Too large for assimp's int reader (it would wrap or clamp the value to 0).
  EXPECT_EQ(error_of(triangles("0 2 2147483648 " + kCubeIndices.substr(6))).substr(0, 19),
            "7:8 value in <p> is");
  EXPECT_EQ(error_of(triangles("0 2 2147483647 " + kCubeIndices.substr(6))), "accepted");
  // <p> of a <ph> (assimp 5.2.5's pre-order walk of the primitive reads it too).
  const std::string ph = "<ph><p>0 1 ] 2</p><h>3</h></ph>";
  std::string polygons = triangles(kCubeIndices);
  polygons.replace(polygons.find("<p>"), 0, ph);
  for (std::size_t at; (at = polygons.find("triangles")) != std::string::npos;)
    polygons.replace(at, 9, "polygons");
  EXPECT_EQ(where_of(polygons), "7:12");
}

TEST_F(ColladaCheckTest, StallingCharactersInCountListsNameLineAndColumn) {
  // <vcount> of a polylist: strtoul10 stalls on these and pushes 0 for every declared primitive.
  EXPECT_EQ(error_of(polylist("3 3 ] 3 3 3 3 3 3 3 3 3")).substr(0, 34),
            "7:13 unexpected ']' in the <vcount");
  EXPECT_EQ(where_of(polylist("3 3 -3 3 3 3 3 3 3 3 3 3")), "7:13");
  EXPECT_EQ(where_of(polylist("3 3 +3 3 3 3 3 3 3 3 3 3")), "7:13");
  // <vcount> and <v> of a skin.
  EXPECT_EQ(where_of(skin("8", "1 1 ] 1 1 1 1 1", "0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0")), "10:39");
  EXPECT_EQ(where_of(skin("8", "1 1 1 1 1 1 1 1", "0 0 ] 0 0 0 0 0 0 0 0 0 0 0 0 0")), "10:66");
  // Outside those elements the same characters are not this check's business.
  std::string other = triangles(kCubeIndices);
  other.replace(other.find("<library_visual_scenes>"), 0, "<asset><p>]</p><v>x</v></asset>\n");
  EXPECT_EQ(error_of(other), "accepted");
}

TEST_F(ColladaCheckTest, CountsBeyondTheFilesValuesNameTheirAttribute) {
  // Declared counts size allocations (reserve, or zero-filled resize for skins) before assimp
  // finds out the values are missing.
  EXPECT_EQ(error_of(triangles(kCubeIndices, "300000000")),
            "6:19 <triangles> declares count=300000000 but its <p> lists hold 36 indices");
  EXPECT_EQ(error_of(triangles(kCubeIndices, "-5")).substr(0, 40),
            "6:19 count of <triangles> must be an int");
  EXPECT_EQ(where_of(triangles(kCubeIndices, "4294967296")), "6:19");
  EXPECT_EQ(error_of(polylist("3 3 3 3 3 3 3 3 3 3 3 300000000")),
            "6:1 the <vcount> values of this <polylist> add up to 300000033 vertices but its "
            "<p> lists hold 36 indices");
  std::string big_array = triangles(kCubeIndices);
  big_array.replace(big_array.find("count=\"24\""), 10, "count=\"1000000000\"");
  EXPECT_EQ(error_of(big_array),
            "4:44 <float_array> declares count=1000000000 but holds 24 values");
  EXPECT_EQ(error_of(skin("300000000", "1 1 1 1 1 1 1 1", "0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0")),
            "10:24 <vertex_weights> declares count=300000000 but its <vcount> holds 8 values");
  EXPECT_EQ(error_of(skin("8", "1 1 1 1 1 1 1 300000000", "0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0")),
            "10:1 the <vcount> values of this <vertex_weights> add up to 300000007 influences but "
            "its <v> holds 16 values (a joint and a weight each)");
}

TEST_F(ColladaCheckTest, AccessorsMustStayInsideTheirArray) {
  // The second fuzz finding: a float_array whose count attribute is misspelt is empty for
  // assimp, which then read the accessor's 36 values through a null pointer (SEGV).
  const fs::path input = fs::path(ATTACHE_SOURCE_DIR) /
                         "tests/fuzz/regressions/mesh/dae-accessor-beyond-its-array-assimp-segv";
  std::ifstream in(input, std::ios::binary);
  ASSERT_TRUE(in.good()) << input;
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(error_of(bytes.substr(1)),
            "5:277 <accessor> of '#pa' reads 36 values (offset 0, count 12, stride 3, 3 params) "
            "but its <float_array> declares count=0");
  EXPECT_THROW(load_mesh(write("finding.dae", bytes.substr(1))), ParseError);

  const std::string cube = triangles(kCubeIndices);
  auto with = [&](const std::string& from, const std::string& to) {
    std::string file = cube;
    file.replace(file.find(from), from.size(), to);
    return file;
  };
  const std::string accessor = "<accessor source=\"#pa\" count=\"8\" stride=\"3\">";
  // (one character shorter, so the accessor starts a column earlier)
  EXPECT_EQ(where_of(with("count=\"24\"", "cont=\"24\"")), "4:126");
  EXPECT_EQ(error_of(with(accessor, "<accessor source=\"#pa\" count=\"9\" stride=\"3\">")),
            "4:127 <accessor> of '#pa' reads 27 values (offset 0, count 9, stride 3, 3 params) "
            "but its <float_array> declares count=24");
  EXPECT_EQ(where_of(with(accessor, "<accessor source=\"#pa\" count=\"8\" stride=\"4\">")),
            "4:127");
  EXPECT_EQ(where_of(with(accessor,
                          "<accessor source=\"#pa\" count=\"8\" offset=\"1\" "
                          "stride=\"3\">")),
            "4:127");
  // Three params on a stride of 1: the last element's Z is two values past the array.
  EXPECT_EQ(where_of(with(accessor, "<accessor source=\"#pa\" count=\"24\" stride=\"1\">")),
            "4:127");
  EXPECT_EQ(where_of(with(accessor, "<accessor source=\"#pa\" count=\"8\" stride=\"-3\">")),
            "4:168");
  // Within bounds: fewer elements, or an offset that still fits.
  EXPECT_EQ(error_of(with(accessor,
                          "<accessor source=\"#pa\" count=\"7\" offset=\"3\" "
                          "stride=\"3\">")),
            "accepted");
}

TEST_F(ColladaCheckTest, OnlyTheListsAssimpReadsAreChecked) {
  // assimp 5.2.5 walks all descendants of a primitive and throws at the first name other than
  // input, vcount, p, extra and ph: a <p> in <extra> is read (a stall there is a hang), one
  // behind a <technique> is not (assimp refuses the file with its own error first).
  auto inside_triangles = [](const std::string& markup) {
    std::string file = triangles(kCubeIndices);
    file.replace(file.find("</triangles>"), 0, markup);
    return file;
  };
  EXPECT_EQ(error_of(inside_triangles("<extra><technique profile=\"MAYA\"><p>note: see "
                                      "docs</p><vcount>-</vcount></technique></extra>")),
            "accepted");
  EXPECT_EQ(error_of(inside_triangles("<extra><p>0 ]</p></extra>")),
            "7:91 unexpected ']' in the <p> index list (it holds unsigned integers separated by "
            "whitespace)");
  EXPECT_EQ(where_of(inside_triangles("<extra><vcount>x</vcount></extra>")), "7:94");
  // <vertex_weights> reads only its children.
  std::string nested = skin("8", "1 1 1 1 1 1 1 1", "0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0");
  nested.replace(nested.find("</vertex_weights>"), 0, "<extra><vcount>]</vcount><v>x</v></extra>");
  EXPECT_EQ(error_of(nested), "accepted");
}

TEST_F(ColladaCheckTest, TheBindShapeJointMinusOneIsAllowedInV) {
  // list_of_ints; assimp's strtoul10 reads -1 (and the rest of the list) as 0, but its <v>
  // loop runs exactly as often as <vcount> says, so nothing stalls.
  const std::string vcount = "1 1 1 1 1 1 1 1";
  EXPECT_EQ(error_of(skin("8", vcount, "-1 0 0 0 -1 0 0 0 0 0 0 0 0 0 0 0")), "accepted");
  EXPECT_EQ(error_of(skin("8", vcount, "0 0 -2 0 0 0 0 0 0 0 0 0 0 0 0 0")).substr(0, 45),
            "10:66 negative value in the <v> list other th");
  EXPECT_EQ(where_of(skin("8", vcount, "0 0 - 0 0 0 0 0 0 0 0 0 0 0 0 0")), "10:66");
  EXPECT_EQ(where_of(skin("8", vcount, "0 0 -10 0 0 0 0 0 0 0 0 0 0 0 0")), "10:66");
  EXPECT_EQ(where_of(skin("8", vcount, "0 0 1-1 0 0 0 0 0 0 0 0 0 0 0 0")), "10:67");
  EXPECT_EQ(where_of(skin("8", vcount, "0 0 -1x 0 0 0 0 0 0 0 0 0 0 0 0")), "10:68");
  // Still refused where it stalls or silently becomes index 0.
  EXPECT_EQ(where_of(skin("8", "1 1 -1 1 1 1 1 1", "0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0")), "10:39");
  EXPECT_EQ(where_of(triangles("0 2 -1 " + kCubeIndices.substr(6))), "7:8");
}

TEST_F(ColladaCheckTest, VertexWeightsWithoutVcountAreBoundedByTheFileSize) {
  auto without_vcount = [](const std::string& count) {
    std::string file = skin(count, "", "");
    file.replace(file.find("<vcount></vcount>"), 17, "");
    return file;
  };
  EXPECT_EQ(error_of(without_vcount("8")), "accepted");
  const std::string big = without_vcount("300000000");
  EXPECT_EQ(error_of(big),
            "10:24 <vertex_weights> declares count=300000000 without a <vcount>: "
            "assimp allocates that many weight counts, so without a <vcount> it "
            "may not exceed the file's size (" +
                std::to_string(big.size()) + " bytes)");
}

TEST_F(ColladaCheckTest, ColumnsCountCharactersNotBytes) {
  const std::string bom = "\xef\xbb\xbf";
  const std::string one_line =
      "<COLLADA><library_geometries><geometry><mesh><triangles count=\"1\"><p>0 x</p>"
      "</triangles></mesh></geometry></library_geometries></COLLADA>";
  EXPECT_EQ(where_of(one_line), "1:72");
  EXPECT_EQ(where_of(bom + one_line), "1:72");
  // e-acute (2 bytes) and the euro sign (3 bytes) before the list on its line.
  std::string wide = triangles("0 2 1 ] " + kCubeIndices.substr(6));
  wide.replace(wide.find("<p>"), 0, "<!--\xc3\xa9\xe2\x82\xac-->");
  EXPECT_EQ(where_of(wide), "7:19");
}

TEST_F(ColladaCheckTest, DeepNestingIsRefusedAtTheLimitInLinearTime) {
  // 10 000 nested <node>s crashed assimp (stack overflow in its recursive scene reader); and
  // finding the enclosing primitive by walking the open elements made 80 000 nested elements
  // take 60 s. The bound is 5 s of this process's CPU time, generous for a loaded or sanitized
  // build; each case took over a minute before.
  constexpr int kDepth = 100000;
  constexpr int kLimit = 512;
  constexpr double kMaxCpuSeconds = 5.0;
  const std::string head = "<COLLADA><library_geometries><geometry><mesh><triangles count=\"0\">";
  auto nest = [&](const std::string& open, const std::string& close, int depth,
                  const std::string& core) {
    std::string file = head;
    for (int i = 0; i < depth; ++i) file += open;
    file += core;
    for (int i = 0; i < depth; ++i) file += close;
    return file + "</triangles></mesh></geometry></library_geometries></COLLADA>";
  };
  auto cpu_seconds_of = [&](const std::string& file, const std::string& expected) {
    const std::clock_t start = std::clock();
    EXPECT_EQ(error_of(file).substr(0, expected.size()), expected);
    return static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
  };
  // 5 elements are open before the nesting: the (kLimit - 5 + 1)-th <a> is one too deep.
  constexpr int kOpenBefore = 5;
  EXPECT_LT(cpu_seconds_of(nest("<a>", "</a>", kDepth, ""),
                           "1:" + std::to_string(67 + 3 * (kLimit - kOpenBefore)) +
                               " <a> is nested deeper than 512 elements"),
            kMaxCpuSeconds);
  EXPECT_EQ(error_of(nest("<a>", "</a>", kLimit - kOpenBefore, "")), "accepted");
  // Elements assimp does not read stop its walk: nothing after them is checked.
  EXPECT_EQ(error_of(nest("<a>", "</a>", 400, "<p>0 ]</p><param/>")), "accepted");
  // <extra> keeps the walk going: the innermost list is read, and rejected.
  EXPECT_EQ(where_of(nest("<extra>", "</extra>", 400, "<p>0 ]</p>")),
            "1:" + std::to_string(66 + 7 * 400 + 6));
  // A deep scene node hierarchy, the case that crashed assimp.
  std::string scene = triangles(kCubeIndices);
  std::string nodes;
  for (int i = 0; i < kDepth; ++i) nodes += "<node>";
  scene.replace(scene.find("<instance_geometry"), 0, nodes);
  // (line 9; COLLADA, library_visual_scenes, visual_scene and node "n" are open before)
  EXPECT_LT(cpu_seconds_of(scene, "9:3106 <node> is nested deeper than 512"), kMaxCpuSeconds);
}

TEST_F(ColladaCheckTest, InstancedControllersAreRefusedAtTheirTag) {
  // The skin is fine as data (accepted above); instancing it makes assimp build bones from it.
  std::string file = skin("8", "1 1 1 1 1 1 1 1", "0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0");
  const std::string geometry = "<instance_geometry url=\"#g\"/>";
  const std::size_t at = file.find(geometry);
  ASSERT_NE(at, std::string::npos);
  file.replace(at, geometry.size(), "<instance_controller url=\"#c\"/>");
  const std::string message = error_of(file);
  EXPECT_NE(message.find("<instance_controller>"), std::string::npos) << message;
  const std::size_t line_start = file.rfind('\n', at);
  const std::size_t line = 1 + std::count(file.begin(), file.begin() + at, '\n');
  EXPECT_EQ(where_of(file), std::to_string(line) + ":" + std::to_string(at - line_start));
}

TEST_F(ColladaCheckTest, LoadMeshChecksColladaByExtensionAndContentAndRefusesZae) {
  const std::string bad = triangles("0 2 1 ] " + kCubeIndices.substr(6));
  for (const std::string name : {"bad.dae", "bad.DAE", "bad.xml", "bad.geom"}) {
    try {
      load_mesh(write(name, bad));
      ADD_FAILURE() << name << " was loaded";
    } catch (const ParseError& e) {
      EXPECT_EQ(e.where().line, 7) << name << ": " << e.what();
      EXPECT_EQ(e.where().column, 10) << name << ": " << e.what();
    }
  }
  EXPECT_TRUE(has_collada_signature(write("sig.geom", bad)));
  EXPECT_FALSE(has_collada_signature(write("plain.geom", "solid x\nendsolid x\n")));
  EXPECT_FALSE(has_collada_signature((dir_ / "missing.dae").string()));
  EXPECT_THROW(load_mesh(write("archive.zae", std::string("PK\3\4") + bad)), ParseError);
  EXPECT_THROW(load_mesh(write("archive.bin", std::string("PK\3\4") + bad)), ParseError);
}

}  // namespace
}  // namespace attache
