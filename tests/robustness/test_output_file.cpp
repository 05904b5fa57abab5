// Output files are complete or absent (core/output_file.h): the content lands through a
// temporary file and a rename, failures leave nothing behind, and an existing file is replaced
// only by a complete new one.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/output_file.h"
#include "tests/robustness/file_size_limit.h"
#include "tests/robustness/scratch_dir_test.h"

namespace attache {
namespace {

namespace fs = std::filesystem;

class OutputFileTest : public test::ScratchDirTest {
 protected:
  OutputFileTest() : ScratchDirTest("attache_output_file_") {}
};

TEST_F(OutputFileTest, WritesTheWholeContentAndNothingElse) {
  const std::string big(3 * 1024 * 1024 + 17, 'x');
  write_file_atomically(path("plan.json"), big);
  EXPECT_EQ(read(path("plan.json")), big);
  EXPECT_EQ(files_in_dir(), 1u);  // no temporary file left over
}

TEST_F(OutputFileTest, ReplacesAnExistingFile) {
  std::ofstream(path("table.md")) << "old content that is longer than the new one\n";
  write_file_atomically(path("table.md"), "new\n");
  EXPECT_EQ(read(path("table.md")), "new\n");
  EXPECT_EQ(files_in_dir(), 1u);
}

TEST_F(OutputFileTest, GetsThePermissionsOfAPlainCreate) {
  const mode_t mask = ::umask(022);  // tests are single-threaded here
  write_file_atomically(path("a.txt"), "a");
  ::umask(mask);
  struct stat st {};
  ASSERT_EQ(::stat(path("a.txt").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644u);  // mkstemp alone would give 0600
}

TEST_F(OutputFileTest, MissingFolderIsAnOutputErrorAndCreatesNothing) {
  const std::string out = path("no/such/folder/plan.json");
  for (int check_only = 0; check_only < 2; ++check_only) {
    try {
      if (check_only) {
        check_output_writable(out);
      } else {
        write_file_atomically(out, "{}");
      }
      FAIL() << "expected OutputError";
    } catch (const OutputError& e) {
      EXPECT_EQ(e.code(), ExitCode::CantCreate);
      EXPECT_EQ(std::string(e.what()),
                out + ": cannot write: folder '" + path("no/such/folder") + "' does not exist");
    }
  }
  EXPECT_EQ(files_in_dir(), 0u);
}

TEST_F(OutputFileTest, AFolderIsNotAnOutputFile) {
  fs::create_directories(path("out"));
  EXPECT_THROW(check_output_writable(path("out")), OutputError);
  EXPECT_THROW(write_file_atomically(path("out"), "x"), OutputError);
  EXPECT_TRUE(fs::is_directory(path("out")));
  EXPECT_EQ(files_in_dir(), 1u);
}

TEST_F(OutputFileTest, CheckingLeavesNoProbeFile) {
  check_output_writable(path("later.json"));
  EXPECT_FALSE(fs::exists(path("later.json")));
  EXPECT_EQ(files_in_dir(), 0u);
}

TEST_F(OutputFileTest, AWriteFailingHalfWayLeavesNoTruncatedFile) {
  // A file size limit makes write(2) fail with EFBIG after 4 KB, as a full disk would with ENOSPC.
  constexpr rlim_t kLimitBytes = 4096;
  std::ofstream(path("plan.json")) << "previous plan\n";
  std::string message;
  {
    const test::FileSizeLimit limit(kLimitBytes);
    ASSERT_TRUE(limit.active());
    try {
      write_file_atomically(path("plan.json"), std::string(64 * 1024, 'x'));
    } catch (const OutputError& e) {
      message = e.what();
    }
  }
  EXPECT_NE(message.find("plan.json: cannot write: write failed: File too large"),
            std::string::npos)
      << message;
  EXPECT_EQ(read(path("plan.json")), "previous plan\n");  // the old file, untouched
  EXPECT_EQ(files_in_dir(), 1u);
}

}  // namespace
}  // namespace attache
