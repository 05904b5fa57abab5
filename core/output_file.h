#pragma once
// Output files that are either complete or absent.
//
// Every non-image output (problem -o, plan --out, batch --out) goes through write_file_atomically:
// the content is written to a temporary file in the destination's folder and renamed over the
// destination only once it is complete, so an error half-way (disk full, a signal) never leaves a
// truncated file and an existing file is replaced in one step. check_output_writable lets a
// command find an unusable destination before it spends minutes planning.

#include <string>

namespace attache {

/// Throws OutputError (exit 73) unless a file can be created at `path`: its folder exists and is
/// writable and `path` is not a folder. Creates nothing (a probe file is removed again).
void check_output_writable(const std::string& path);

/// Writes `content` to `path` through a temporary file in the same folder and rename(2). The
/// file gets the permissions a plain create would (0666 minus the umask); an existing file is
/// replaced. Throws OutputError and leaves neither `path` (if it did not exist) nor the temporary
/// file behind on any failure. Thread-safe for different paths.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace attache
