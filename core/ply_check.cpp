#include "core/ply_check.h"

#include <charconv>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <map>
#include <vector>

#include "core/error.h"
#include "core/file_bytes.h"

namespace attache {

namespace {

enum class PlyFormat { Ascii, BinaryLittleEndian, BinaryBigEndian };

struct PlyProperty {
  bool is_list = false;
  int count_bytes = 0;  ///< size of the list's count (lists only)
  int value_bytes = 0;  ///< size of the scalar, or of each list entry
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  int line = 0;  ///< of its `element` line
  std::vector<PlyProperty> properties;
};

struct Token {
  std::string text;
  int column = 0;  ///< 1-based
};

std::vector<Token> tokenize(const std::string& line) {
  std::vector<Token> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) tokens.push_back({line.substr(start, i - start), static_cast<int>(start) + 1});
  }
  return tokens;
}

/// Byte size of a PLY scalar type name; 0 if it is not one.
int type_bytes(const std::string& type, bool* is_integer = nullptr) {
  static const std::map<std::string, std::pair<int, bool>> kTypes = {
      {"char", {1, true}},    {"uchar", {1, true}},    {"int8", {1, true}},
      {"uint8", {1, true}},   {"short", {2, true}},    {"ushort", {2, true}},
      {"int16", {2, true}},   {"uint16", {2, true}},   {"int", {4, true}},
      {"uint", {4, true}},    {"int32", {4, true}},    {"uint32", {4, true}},
      {"float", {4, false}},  {"float32", {4, false}}, {"double", {8, false}},
      {"float64", {8, false}}};
  const auto it = kTypes.find(type);
  if (it == kTypes.end()) return 0;
  if (is_integer != nullptr) *is_integer = it->second.second;
  return it->second.first;
}

bool parse_count(const std::string& text, std::uint64_t& value) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end;
}

bool is_number(const std::string& text) {
  double value = 0;
  const char* begin = text.data() + (!text.empty() && text[0] == '+' ? 1 : 0);
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  // Out-of-range values (1e999) are numbers too; the mesh loader rejects non-finite ones.
  return (ec == std::errc() || ec == std::errc::result_out_of_range) && ptr == end;
}

/// Splits the file into lines on demand, keeping track of line numbers and byte offsets.
class LineReader {
 public:
  explicit LineReader(const std::string& data) : data_(data) {}
  /// Next line without its "\n" or "\r\n"; false at the end of the data.
  bool next(std::string& line) {
    if (pos_ >= data_.size()) return false;
    const std::size_t end = data_.find('\n', pos_);
    const std::size_t stop = end == std::string::npos ? data_.size() : end;
    line.assign(data_, pos_, stop - pos_);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    pos_ = end == std::string::npos ? data_.size() : end + 1;
    ++line_;
    return true;
  }
  int line() const { return line_; }
  std::size_t offset() const { return pos_; }

 private:
  const std::string& data_;
  std::size_t pos_ = 0;
  int line_ = 0;
};

class PlyChecker {
 public:
  PlyChecker(std::string path, std::string data) : path_(std::move(path)), data_(std::move(data)) {}

  void check() {
    LineReader lines(data_);
    const std::size_t body = check_header(lines);
    if (format_ == PlyFormat::Ascii) {
      check_ascii_body(lines);
    } else {
      check_binary_body(body);
    }
  }

 private:
  [[noreturn]] void fail(int line, int column, const std::string& message) const {
    throw ParseError(SourceLocation{path_, line, column}, "invalid PLY file: " + message);
  }

  /// Returns the byte offset of the body.
  std::size_t check_header(LineReader& lines) {
    std::string line;
    if (!lines.next(line) || line != "ply") fail(1, 1, "the first line must be 'ply'");
    while (true) {
      if (lines.offset() > kMaxPlyHeaderBytes)
        fail(lines.line(), 1,
             "no 'end_header' within the first " + std::to_string(kMaxPlyHeaderBytes) + " bytes");
      if (!lines.next(line)) fail(lines.line() + 1, 1, "the header ends without 'end_header'");
      const std::vector<Token> t = tokenize(line);
      const int n = lines.line();
      if (t.empty()) fail(n, 1, "empty line in the header");
      const std::string& keyword = t[0].text;
      if (keyword == "comment" || keyword == "obj_info") continue;
      if (keyword == "end_header") {
        if (t.size() != 1) fail(n, t[1].column, "unexpected '" + t[1].text + "' after end_header");
        if (!has_format_) fail(n, 1, "end_header before the 'format' line");
        return lines.offset();
      }
      if (keyword == "format") {
        check_format(t, n);
      } else if (keyword == "element") {
        check_element(t, n);
      } else if (keyword == "property") {
        check_property(t, n);
      } else {
        fail(n, t[0].column,
             "unknown header keyword '" + keyword +
                 "' (expected format, element, property, comment, obj_info or end_header)");
      }
    }
  }

  void check_format(const std::vector<Token>& t, int n) {
    if (has_format_) fail(n, 1, "a second 'format' line");
    if (!elements_.empty()) fail(n, 1, "'format' after the first element");
    if (t.size() != 3)
      fail(n, 1, "expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
    if (t[1].text == "ascii") {
      format_ = PlyFormat::Ascii;
    } else if (t[1].text == "binary_little_endian") {
      format_ = PlyFormat::BinaryLittleEndian;
    } else if (t[1].text == "binary_big_endian") {
      format_ = PlyFormat::BinaryBigEndian;
    } else {
      fail(n, t[1].column, "unknown format '" + t[1].text + "'");
    }
    if (t[2].text != "1.0") fail(n, t[2].column, "unsupported version '" + t[2].text + "'");
    has_format_ = true;
  }

  void check_element(const std::vector<Token>& t, int n) {
    if (!has_format_) fail(n, 1, "element before the 'format' line");
    finish_element();
    if (t.size() != 3) {
      fail(n, t.size() > 3 ? t[3].column : 1,
           "expected 'element NAME COUNT' (" + std::to_string(t.size()) + " tokens)");
    }
    PlyElement e;
    e.name = t[1].text;
    e.line = n;
    if (!parse_count(t[2].text, e.count))
      fail(n, t[2].column, "element count '" + t[2].text + "' is not a non-negative integer");
    elements_.push_back(std::move(e));
  }

  void check_property(const std::vector<Token>& t, int n) {
    if (elements_.empty()) fail(n, 1, "property before any element");
    PlyProperty p;
    if (t.size() >= 2 && t[1].text == "list") {
      if (t.size() != 5) fail(n, 1, "expected 'property list COUNT_TYPE TYPE NAME'");
      bool integer = false;
      p.is_list = true;
      p.count_bytes = type_bytes(t[2].text, &integer);
      if (p.count_bytes == 0 || !integer)
        fail(n, t[2].column, "list count type '" + t[2].text + "' is not an integer type");
      p.value_bytes = type_bytes(t[3].text);
      if (p.value_bytes == 0) fail(n, t[3].column, "unknown property type '" + t[3].text + "'");
    } else {
      if (t.size() != 3) fail(n, 1, "expected 'property TYPE NAME'");
      p.value_bytes = type_bytes(t[1].text);
      if (p.value_bytes == 0) fail(n, t[1].column, "unknown property type '" + t[1].text + "'");
    }
    elements_.back().properties.push_back(p);
  }

  /// An element with rows but no properties would make a reader loop without consuming data.
  void finish_element() const {
    if (!elements_.empty() && elements_.back().properties.empty() && elements_.back().count > 0)
      fail(elements_.back().line, 1, "element '" + elements_.back().name + "' has no properties");
  }

  void check_ascii_body(LineReader& lines) {
    finish_element();
    std::string line;
    for (const PlyElement& e : elements_) {
      for (std::uint64_t row = 0; row < e.count; ++row) {
        const std::string where = "element '" + e.name + "' row " + std::to_string(row + 1) +
                                  " of " + std::to_string(e.count);
        if (!lines.next(line)) fail(lines.line() + 1, 1, "the file ends before " + where);
        const std::vector<Token> t = tokenize(line);
        const int n = lines.line();
        std::size_t k = 0;
        for (const PlyProperty& p : e.properties) {
          std::uint64_t entries = 1;
          if (p.is_list) {
            if (k >= t.size()) fail(n, static_cast<int>(line.size()) + 1, where + " is too short");
            if (!parse_count(t[k].text, entries))
              fail(
                  n, t[k].column,
                  "list length '" + t[k].text + "' in " + where + " is not a non-negative integer");
            ++k;
          }
          if (entries > t.size() - k)
            fail(n, static_cast<int>(line.size()) + 1, where + " is too short");
          for (std::uint64_t i = 0; i < entries; ++i, ++k)
            if (!is_number(t[k].text))
              fail(n, t[k].column, "'" + t[k].text + "' in " + where + " is not a number");
        }
        if (k < t.size()) fail(n, t[k].column, "extra value '" + t[k].text + "' in " + where);
      }
    }
  }

  std::uint64_t read_unsigned(std::size_t at, int bytes) const {
    std::uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) {
      const int shift = format_ == PlyFormat::BinaryLittleEndian ? 8 * i : 8 * (bytes - 1 - i);
      v |= static_cast<std::uint64_t>(static_cast<unsigned char>(data_[at + i])) << shift;
    }
    return v;
  }

  void check_binary_body(std::size_t at) {
    finish_element();
    const std::size_t size = data_.size();
    for (const PlyElement& e : elements_) {
      for (std::uint64_t row = 0; row < e.count; ++row) {
        for (const PlyProperty& p : e.properties) {
          std::uint64_t entries = 1;
          if (p.is_list) {
            if (size - at < static_cast<std::size_t>(p.count_bytes)) truncated(e, row);
            entries = read_unsigned(at, p.count_bytes);
            // Signed count types: a negative count reads as a huge unsigned one and fails below.
            at += p.count_bytes;
          }
          if (entries > (size - at) / static_cast<std::size_t>(p.value_bytes)) truncated(e, row);
          at += entries * p.value_bytes;
        }
      }
    }
  }

  [[noreturn]] void truncated(const PlyElement& e, std::uint64_t row) const {
    fail(0, 0,
         "binary data ends in element '" + e.name + "' row " + std::to_string(row + 1) + " of " +
             std::to_string(e.count) + " (declared on line " + std::to_string(e.line) + ")");
  }

  std::string path_;
  std::string data_;
  bool has_format_ = false;
  PlyFormat format_ = PlyFormat::Ascii;
  std::vector<PlyElement> elements_;
};

}  // namespace

bool has_ply_magic(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[5] = {};
  in.read(magic, sizeof magic);
  const std::streamsize n = in.gcount();
  return n >= 4 && magic[0] == 'p' && magic[1] == 'l' && magic[2] == 'y' &&
         (magic[3] == '\n' || (n >= 5 && magic[3] == '\r' && magic[4] == '\n'));
}

void check_ply_file(const std::string& path) {
  PlyChecker(path, read_file_bytes(path)).check();
}

}  // namespace attache
