#pragma once
// Helpers for the planner/symbolic tests: locate text in a test input, expect exact errors.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "planner/symbolic/pddl_parser.h"

namespace attache::symbolic::test {

/// "file:line:column" of the `occurrence`-th (1-based) appearance of `needle` in `text`.
inline std::string location_of(const std::string& file, const std::string& text,
                               const std::string& needle, int occurrence = 1) {
  std::size_t pos = std::string::npos;
  for (int i = 0; i < occurrence; ++i) {
    pos = text.find(needle, pos == std::string::npos ? 0 : pos + 1);
    if (pos == std::string::npos) {
      ADD_FAILURE() << "'" << needle << "' not in test input";
      return "?";
    }
  }
  int line = 1, column = 1;
  for (std::size_t i = 0; i < pos; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

/// The benchmark folder (../shared/benchmarks), or "" if it is not there.
inline std::string benchmark_dir() {
  const std::string dir = ATTACHE_BENCHMARK_DIR;
  return std::filesystem::is_directory(dir) ? dir : std::string();
}

#define ATTACHE_REQUIRE_BENCHMARKS(dir)                                           \
  const std::string dir = ::attache::symbolic::test::benchmark_dir();             \
  if (dir.empty()) {                                                              \
    GTEST_SKIP() << "benchmark data " << ATTACHE_BENCHMARK_DIR                    \
                 << " is absent (it lives in ../shared, outside the repository)"; \
  }

}  // namespace attache::symbolic::test
