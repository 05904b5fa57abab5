#pragma once
// Whole-file reads for the pre-checks that scan a file before a third-party reader sees it.

#include <string>

namespace attache {

/// The bytes of `path`, read in binary mode. Throws FileNotFoundError ("cannot open" or
/// "read error"). Thread-safe.
std::string read_file_bytes(const std::string& path);

}  // namespace attache
