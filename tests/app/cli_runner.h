#pragma once
// Runs attache-cli in-process: argv in, exit code and both streams out.

#include <initializer_list>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli.h"

namespace attache::test {

struct CliResult {
  int code = -1;
  std::string out, err;
};

/// `args` without the program name.
inline CliResult run_cli(std::initializer_list<std::string> args) {
  std::vector<std::string> storage{"attache-cli"};
  storage.insert(storage.end(), args.begin(), args.end());
  std::vector<const char*> argv;
  for (const std::string& a : storage) argv.push_back(a.c_str());
  std::ostringstream out, err;
  CliResult r;
  r.code = attache::cli::run(static_cast<int>(argv.size()), argv.data(), out, err);
  r.out = out.str();
  r.err = err.str();
  return r;
}

}  // namespace attache::test
