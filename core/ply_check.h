#pragma once
// A strict structural check of PLY files, run before a PLY file reaches assimp.
//
// assimp 5.2.5's PLY reader does not terminate on some malformed files (an `element` line with
// extra tokens and no `end_header` makes it spin in read/lseek for minutes), so load_mesh checks
// the file itself first and rejects what the PLY format does not allow, naming the file, line
// and column. The check walks the whole body (ASCII tokens or binary records), so assimp never
// sees a file whose element counts or list lengths run past its end. Linear in the file size.

#include <cstddef>
#include <string>

namespace attache {

/// Headers longer than this are rejected (real headers are a few hundred bytes).
constexpr std::size_t kMaxPlyHeaderBytes = 64 * 1024;

/// True when the file starts with the PLY magic line ("ply" then a newline). Never throws;
/// false for unreadable files.
bool has_ply_magic(const std::string& path);

/// Checks the PLY file at `path`. Header: the magic line, one `format` line (ascii |
/// binary_little_endian | binary_big_endian, version 1.0) before any element, `comment` and
/// `obj_info` lines, `element NAME COUNT` lines each followed by at least one
/// `property TYPE NAME` or `property list COUNT_TYPE TYPE NAME` line, and `end_header`, all
/// within kMaxPlyHeaderBytes. Body: every declared element row is present (ASCII: one number per
/// scalar, a non-negative integer count then that many numbers per list; binary: the bytes each
/// record needs). Throws FileNotFoundError if unreadable and ParseError ("path:line:column" in
/// the header and ASCII body) for anything else. Thread-safe.
void check_ply_file(const std::string& path);

}  // namespace attache
