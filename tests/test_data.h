#pragma once
// Files under tests/data that test targets share without linking each other's libraries (the
// CLI tests and the symbolic planner's tests plan on the same gripper domain). A target that
// includes this header defines ATTACHE_TEST_DATA_DIR, the absolute path of tests/data.

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#ifndef ATTACHE_TEST_DATA_DIR
#error "define ATTACHE_TEST_DATA_DIR (tests/data) for the test target that includes test_data.h"
#endif

namespace attache::test {

/// Contents of tests/data/`relative`. Throws std::runtime_error naming the path when the file
/// cannot be read, so the test that asked for it fails with that message.
inline std::string read_test_data(const std::string& relative) {
  const std::string path = std::string(ATTACHE_TEST_DATA_DIR) + "/" + relative;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read test data file " + path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Gripper (IPC 1998): tests/data/pddl/gripper.pddl.
inline const std::string& gripper_domain() {
  static const std::string text = read_test_data("pddl/gripper.pddl");
  return text;
}

}  // namespace attache::test
