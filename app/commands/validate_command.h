#pragma once
// `attache-cli validate DOMAIN PROBLEM PLAN [--module-path DIR]... [--json]`: replays an IPC-format
// plan (PLAN may be "-" for stdin, so `attache-cli plan D P | attache-cli validate D P -` works)
// with the independent validator (planner/symbolic/plan_validator.h) and reports the first
// failing step and why. Exit codes: 0 valid, 5 invalid, 64 usage, 65 malformed domain/problem/
// plan, 66 unreadable file, 67 module library/symbol missing.

#include <iosfwd>
#include <string>
#include <vector>

namespace attache::cli {

struct ValidateOptions {
  std::string domain;
  std::string problem;
  std::string plan;  ///< "-" = standard input
  std::vector<std::string> module_path;
  bool json = false;
};

/// Runs the validation and prints the verdict (text or JSON) on `out`, parser warnings and
/// module warnings on `err`. Returns the exit code; throws attache::Error for bad input.
int run_validate(const ValidateOptions& options, std::istream& in, std::ostream& out,
                 std::ostream& err);

}  // namespace attache::cli
