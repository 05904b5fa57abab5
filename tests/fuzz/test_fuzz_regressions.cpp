// Replays every input in tests/fuzz/regressions/<target>/ (inputs that once crashed, hung or
// leaked under a fuzzer, plus hand-written edge cases) and the seed corpus through the same entry
// points as the libFuzzer targets, so a fixed finding stays fixed in normal CI.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/fuzz/fuzz_entry_points.h"

namespace attache::fuzz {
namespace {
namespace fs = std::filesystem;

std::string read_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<fs::path> inputs_under(const fs::path& dir) {
  std::vector<fs::path> files;
  if (!fs::is_directory(dir)) return files;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_regular_file()) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

void replay(const std::string& target, const fs::path& dir) {
  for (const fs::path& file : inputs_under(dir)) {
    SCOPED_TRACE(file.string());
    const std::string data = read_bytes(file);
    try {
      fuzz_dispatch(target, data);
    } catch (const std::exception& e) {
      ADD_FAILURE() << target << " reader let an untyped exception escape for " << file << ": "
                    << e.what();
    }
  }
}

class FuzzRegression : public ::testing::TestWithParam<std::string> {};

TEST_P(FuzzRegression, RegressionInputsAreAcceptedOrRejectedWithTypedErrors) {
  replay(GetParam(), fs::path(ATTACHE_FUZZ_DIR) / "regressions" / GetParam());
}

TEST_P(FuzzRegression, SeedCorpusIsAcceptedOrRejectedWithTypedErrors) {
  const fs::path dir = fs::path(ATTACHE_FUZZ_DIR) / "corpus" / GetParam();
  ASSERT_FALSE(inputs_under(dir).empty()) << "seed corpus missing: " << dir;
  replay(GetParam(), dir);
}

INSTANTIATE_TEST_SUITE_P(AllTargets, FuzzRegression, ::testing::ValuesIn(fuzz_target_names()),
                         [](const auto& info) { return info.param; });

TEST(FuzzDispatch, UnknownTargetIsRejected) {
  EXPECT_THROW(fuzz_dispatch("no-such-target", ""), std::invalid_argument);
}

}  // namespace
}  // namespace attache::fuzz
