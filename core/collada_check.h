#pragma once
// A check of the number lists in COLLADA files, run before a COLLADA file reaches assimp.
//
// assimp 5.2.5's Collada reader parses index lists with strtol10/strtoul10, which do not move
// past a character that is neither a digit nor whitespace, and the `<p>` loop runs until the end
// of the text: one stray `]` in a `<p>` list makes it push zeros forever (a 1 KB file grew past
// 2 GB in seconds and would run into the OOM killer). The `<vcount>` and `<v>` loops stop only
// after a declared count, and some counts size allocations before any value is read
// (`<vertex_weights count>` and the sum of its `<vcount>` are resized into zero-filled vectors),
// and accessors are read without comparing them with the size of their array.
// So load_mesh checks the file first: every index list holds unsigned integers separated by
// whitespace, and every declared count fits in the values the file holds, naming the file, line
// and column of what is wrong. Linear in the file size; it reads only what these lists need, the
// rest of the XML is assimp's (which rejects malformed XML itself). Each element costs O(1)
// beyond its bytes, however deep the nesting.

#include <string>

namespace attache {

/// True when assimp would pick its Collada reader by content: "<collada" (any case) in the first
/// 200 bytes, NUL bytes ignored (assimp's SearchFileHeaderForToken). Never throws; false for
/// unreadable files.
bool has_collada_signature(const std::string& path);

/// Checks the COLLADA file at `path`:
/// - the lists assimp reads hold only decimal digits and XML whitespace (also through character
///   references and CDATA), no value exceeding 2^31 - 1: `<p>` and `<vcount>` anywhere below a
///   primitive element (triangles, lines, linestrips, polygons, polylist, trifans, tristrips) up
///   to the first element below it other than input, vcount, p, extra and ph (assimp 5.2.5 walks
///   all descendants and throws there), and `<vcount>` and `<v>` that are children of
///   `<vertex_weights>`; `<v>` may also hold the joint -1 (the bind shape);
/// - a primitive element's `count` is at most the number of indices in its `<p>` lists, and a
///   polylist's `<vcount>` values sum to at most that number;
/// - `<vertex_weights count>` is at most the number of its `<vcount>` values (without a
///   `<vcount>`, at most the file's size in bytes: assimp allocates `count` weight counts), which
///   sum to at most half the number of its `<v>` values (a joint and a weight per influence);
/// - `<float_array>`, `<Name_array>` and `<IDREF_array>` declare at most as many values as they
///   hold, and every `<accessor>` reads only values its array declares (offset + (count - 1) *
///   stride + max(stride, params) at most the array's count; assimp reads past the array, or
///   through a null pointer when the array has no count);
/// - every `count`, and an accessor's `stride` and `offset`, is a plain non-negative integer;
/// - elements nest at most 512 deep (assimp 5.2.5 recurses per scene node: 10 000 nested
///   `<node>`s overflowed its stack);
/// - no `<instance_controller>`: assimp 5.2.5 builds bones from an instanced skin without
///   checking its indices against its sources (SEGV, huge allocation or abort), and collision
///   geometry needs no skin.
/// The file ends at its first NUL byte, as for assimp's XML parser. Columns count characters
/// (UTF-8; a leading byte-order mark is not one). Throws FileNotFoundError if
/// unreadable and ParseError ("path:line:column: error: invalid COLLADA file: ...") for anything
/// else. Thread-safe.
void check_collada_file(const std::string& path);

}  // namespace attache
