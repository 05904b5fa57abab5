// `render --out` PNGs are complete or absent, like every other output (core/output_file.h): the
// image is encoded in memory and lands through a uniquely named temporary file and a rename, so
// a failed write, a failed render or two writers of one path never leave a truncated or mixed
// image, a temporary file, or a changed old image behind.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "core/error.h"
#include "tests/app/cli_runner.h"
#include "tests/robustness/file_size_limit.h"
#include "tests/robustness/scratch_dir_test.h"
#include "ui/image.h"

namespace attache {
namespace {

namespace fs = std::filesystem;

using test::run_cli;

/// Noise does not compress: its PNG is about as large as its pixels.
ui::Image noise_image(int size, unsigned seed) {
  ui::Image image(size, size);
  std::mt19937 rng(seed);
  for (auto& byte : image.rgba) byte = static_cast<std::uint8_t>(rng());
  return image;
}

class RenderOutputTest : public test::ScratchDirTest {
 protected:
  RenderOutputTest() : ScratchDirTest("attache_render_output_") {}
  static std::string tables() { return std::string(ATTACHE_SOURCE_DIR) + "/scenes/tables.yaml"; }
};

TEST_F(RenderOutputTest, AWriteFailingHalfWayLeavesTheOldImageAndNoTemporaryFile) {
  // A file size limit makes write(2) fail with EFBIG after 4 KB, as a full disk would with
  // ENOSPC; the image's PNG is about 64 KB. The old in-place writer left a 4 KB truncated PNG.
  constexpr rlim_t kLimitBytes = 4096;
  const std::string out = path("shot.png");
  std::ofstream(out) << "previous image\n";
  const ui::Image image = noise_image(128, 1);
  std::string message;
  {
    const test::FileSizeLimit limit(kLimitBytes);
    ASSERT_TRUE(limit.active());
    try {
      ui::write_png(image, out);
    } catch (const OutputError& e) {
      message = e.what();
    }
  }
  EXPECT_NE(message.find("shot.png: cannot write: write failed: File too large"), std::string::npos)
      << message;
  EXPECT_EQ(read(out), "previous image\n");
  EXPECT_EQ(files_in_dir(), 1u) << "a temporary or partial file was left behind";
}

TEST_F(RenderOutputTest, ConcurrentWritersOfOnePathLeaveOneCompleteImage) {
  // The old writer used one fixed NAME.partial per target: two writers truncated and interleaved
  // each other's bytes, and the second rename failed. Unique temporary files make every write
  // succeed and the last rename win with a whole image.
  constexpr int kWriters = 4;
  constexpr int kRounds = 5;
  const std::string out = path("shared.png");
  std::vector<ui::Image> images;
  for (int i = 0; i < kWriters; ++i) images.push_back(noise_image(96, 10 + i));
  std::vector<int> failures(kWriters, 0);
  std::vector<std::thread> writers;
  for (int i = 0; i < kWriters; ++i) {
    writers.emplace_back([&, i] {
      for (int round = 0; round < kRounds; ++round) {
        try {
          ui::write_png(images[i], out);
        } catch (const OutputError&) {
          ++failures[i];
        }
      }
    });
  }
  for (auto& w : writers) w.join();
  for (int i = 0; i < kWriters; ++i) EXPECT_EQ(failures[i], 0) << "writer " << i;
  const ui::Image result = ui::read_png(out);
  int matches = 0;
  for (const auto& image : images) matches += result.rgba == image.rgba ? 1 : 0;
  EXPECT_EQ(matches, 1) << "the file is not exactly one writer's image";
  EXPECT_EQ(files_in_dir(), 1u);
}

TEST_F(RenderOutputTest, RenderReplacesAnExistingImageWithThePermissionsOfAPlainCreate) {
  const std::string out = path("tables.png");
  std::ofstream(out) << "an older, unrelated file\n";
  const mode_t mask = ::umask(022);
  const test::CliResult r = run_cli({"render", tables(), "--size", "64x48", "--out", out});
  ::umask(mask);
  ASSERT_EQ(r.code, 0) << r.err;
  const ui::Image image = ui::read_png(out);
  EXPECT_EQ(image.width, 64);
  EXPECT_EQ(image.height, 48);
  struct stat st {};
  ASSERT_EQ(::stat(out.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644u);  // mkstemp alone would give 0600
  EXPECT_EQ(files_in_dir(), 1u);
}

TEST_F(RenderOutputTest, AFailedRenderLeavesTheExistingImageUntouched) {
  const std::string out = path("tables.png");
  ASSERT_EQ(run_cli({"render", tables(), "--size", "64x48", "--out", out}).code, 0);
  const std::string before = read(out);
  // Fails after the scene is loaded (the place is checked against it).
  const test::CliResult r = run_cli(
      {"render", tables(), "--size", "200x150", "--highlight", "no_such_place", "--out", out});
  EXPECT_EQ(r.code, static_cast<int>(ExitCode::Usage)) << r.err;
  EXPECT_EQ(read(out), before);
  EXPECT_EQ(files_in_dir(), 1u);
}

TEST_F(RenderOutputTest, AnUnusableDestinationIsReportedBeforeTheSceneIsLoaded) {
  fs::create_directories(path("folder"));
  // The scene does not exist: the output error coming first shows nothing was loaded or rendered.
  const test::CliResult r =
      run_cli({"render", path("no_such_scene.yaml"), "--out", path("folder")});
  EXPECT_EQ(r.code, static_cast<int>(ExitCode::CantCreate)) << r.err;
  EXPECT_NE(r.err.find(path("folder") + ": cannot write: is a folder"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_directory(path("folder")));
  EXPECT_EQ(files_in_dir(), 1u);
}

}  // namespace
}  // namespace attache
