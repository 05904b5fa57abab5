#pragma once
// The attache-cli entry point as a library function, so tests drive it exactly as a user would.

#include <iosfwd>

namespace attache::cli {

/// Parses argv, runs the chosen subcommand, and maps every attache::Error to its ExitCode
/// (message on `err`); unexpected exceptions become ExitCode::Internal. Never throws.
int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace attache::cli
