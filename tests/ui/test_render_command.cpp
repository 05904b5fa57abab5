// `attache-cli render`: images for good flags, clear messages and exit codes for bad ones, and
// never an output file (partial or not) when the command fails.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli.h"
#include "core/error.h"
#include "ui/image.h"

namespace attache {
namespace {

namespace fs = std::filesystem;

struct Outcome {
  int code;
  std::string out, err;
};

Outcome render(std::vector<std::string> args) {
  args.insert(args.begin(), {"attache-cli", "render"});
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const int code = cli::run(int(argv.size()), argv.data(), out, err);
  return {code, out.str(), err.str()};
}

class RenderCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("attache_render_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    out_ = (dir_ / "image.png").string();
  }
  void TearDown() override { fs::remove_all(dir_); }
  void expect_no_output() const {
    EXPECT_FALSE(fs::exists(out_));
    EXPECT_FALSE(fs::exists(out_ + ".partial"));
  }
  std::string scene(const std::string& file) const {
    return std::string(ATTACHE_SOURCE_DIR) + "/scenes/" + file;
  }
  fs::path dir_;
  std::string out_;
};

TEST_F(RenderCommand, WritesAnImageOfTheRequestedSize) {
  const Outcome r = render({scene("tables.yaml"), "--size", "200x150", "--out", out_});
  ASSERT_EQ(r.code, 0) << r.err;
  const ui::Image image = ui::read_png(out_);
  EXPECT_EQ(image.width, 200);
  EXPECT_EQ(image.height, 150);
  EXPECT_NE(r.out.find("wrote"), std::string::npos);
}

TEST_F(RenderCommand, ConfigurationDistancesAndCameraChangeTheImage) {
  const std::string plain = (dir_ / "plain.png").string();
  ASSERT_EQ(render({scene("tables.yaml"), "--size", "160x120", "--out", plain}).code, 0);
  const Outcome r = render({scene("tables.yaml"), "--size", "160x120", "--distances", "--config",
                            "0.5", "0.4", "0", "-1.2", "0", "0.5", "0", "--out", out_});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_GT(ui::compare_images(ui::read_png(out_), ui::read_png(plain), 8).differing_pixels, 100u);
  const std::string eye = (dir_ / "eye.png").string();
  ASSERT_EQ(render({scene("tables.yaml"), "--size", "160x120", "--eye", "2,2,2", "--target",
                    "0,0,0.7", "--out", eye})
                .code,
            0);
  EXPECT_GT(ui::compare_images(ui::read_png(eye), ui::read_png(plain), 8).differing_pixels, 100u);
}

TEST_F(RenderCommand, BadFlagsAreUsageErrorsWithoutOutput) {
  const int usage = static_cast<int>(ExitCode::Usage);
  const std::vector<std::vector<std::string>> bad = {
      {scene("tables.yaml"), "--size", "10x10", "--out", out_},
      {scene("tables.yaml"), "--size", "wide", "--out", out_},
      {scene("tables.yaml"), "--camera", "nowhere", "--out", out_},
      {scene("tables.yaml"), "--eye", "1,2", "--target", "0,0,0", "--out", out_},
      {scene("tables.yaml"), "--eye", "1,2,3", "--out", out_},
      {scene("tables.yaml"), "--camera", "top", "--eye", "1,2,3", "--target", "0,0,0", "--out",
       out_},
      {scene("tables.yaml"), "--config", "0", "0", "--out", out_},
      {scene("tables.yaml"), "--highlight", "no_place", "--out", out_},
      {scene("tables.yaml"), "--size", "100x100"},
  };
  for (const auto& args : bad) {
    const Outcome r = render(args);
    std::string line;
    for (const auto& a : args) line += a + " ";
    EXPECT_EQ(r.code, usage) << line << "\n" << r.err;
    EXPECT_FALSE(r.err.empty()) << line;
    expect_no_output();
  }
  const Outcome camera = render({scene("tables.yaml"), "--camera", "nowhere", "--out", out_});
  EXPECT_NE(camera.err.find("overview"), std::string::npos)
      << "lists the valid names: " << camera.err;
}

TEST_F(RenderCommand, MissingSceneAndUnwritableOutput) {
  Outcome r = render({scene("no_such_scene.yaml"), "--out", out_});
  EXPECT_EQ(r.code, static_cast<int>(ExitCode::NoInput)) << r.err;
  expect_no_output();
  const std::string nowhere = (dir_ / "missing_dir" / "image.png").string();
  r = render({scene("tables.yaml"), "--size", "64x48", "--out", nowhere});
  EXPECT_EQ(r.code, static_cast<int>(ExitCode::CantCreate)) << r.err;
  EXPECT_FALSE(fs::exists(nowhere));
  EXPECT_FALSE(fs::exists(nowhere + ".partial"));
}

TEST_F(RenderCommand, BadPlanFilesAreReportedWithoutOutput) {
  const std::string not_json = (dir_ / "broken.json").string();
  std::ofstream(not_json) << "{ \"format\": ";
  Outcome r = render({scene("tables.yaml"), "--plan", not_json, "--out", out_});
  EXPECT_EQ(r.code, static_cast<int>(ExitCode::DataError)) << r.err;
  EXPECT_NE(r.err.find("broken.json"), std::string::npos) << r.err;
  expect_no_output();

  const std::string other = (dir_ / "other.json").string();
  std::ofstream(other) << "{\"format\": \"something-else\"}";
  r = render({scene("tables.yaml"), "--plan", other, "--out", out_});
  EXPECT_EQ(r.code, static_cast<int>(ExitCode::DataError)) << r.err;
  expect_no_output();

  r = render({scene("tables.yaml"), "--plan", (dir_ / "missing.json").string(), "--out", out_});
  EXPECT_EQ(r.code, static_cast<int>(ExitCode::NoInput)) << r.err;
  expect_no_output();

  r = render({scene("tables.yaml"), "--step", "2", "--out", out_});
  EXPECT_EQ(r.code, static_cast<int>(ExitCode::Usage)) << r.err;
  expect_no_output();
}

}  // namespace
}  // namespace attache
