#include "core/collada_check.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <vector>

#include "core/error.h"
#include "core/file_bytes.h"

namespace attache {

namespace {

/// Larger values wrap or turn negative in assimp's int readers (strtol10 clamps those to 0).
constexpr std::uint64_t kMaxListValue = 2147483647;
/// assimp's SearchFileHeaderForToken looks at this many leading bytes.
constexpr std::size_t kSignatureBytes = 200;
/// Joint and weight: what assimp reads from `<v>` per influence counted in `<vcount>`.
constexpr std::uint64_t kValuesPerInfluence = 2;
/// The one negative value COLLADA gives a meaning in `<v>`: joint -1 is the bind shape.
constexpr std::uint64_t kBindShapeJoint = 1;
/// assimp 5.2.5 reads scene nodes recursively: 10 000 nested <node>s overflowed an 8 MB stack
/// (SEGV; 5 000 did not). Real files nest a few dozen levels; this leaves room for sanitized
/// builds and smaller thread stacks.
constexpr std::size_t kMaxElementDepth = 512;
const std::string kUtf8Bom = "\xef\xbb\xbf";

/// How the text of an element is read.
enum class ListKind {
  None,     ///< not checked
  Indices,  ///< `<p>`: strtol10 until the end of the text
  Counts,   ///< `<vcount>`: strtoul10, a count of times
  Pairs,    ///< `<v>` of `<vertex_weights>`: strtoul10, a count of times
  Values,   ///< data arrays: only their number of whitespace-separated values matters
};

/// Elements whose `count` bounds the lists inside them.
enum class Container { None, Primitive, VertexWeights };

bool is_primitive(const std::string& name) {
  return name == "triangles" || name == "lines" || name == "linestrips" || name == "polygons" ||
         name == "polylist" || name == "trifans" || name == "tristrips";
}

/// What assimp 5.2.5's ReadIndexData accepts below a primitive: it walks all of the primitive's
/// descendants in document order (not only its children) and throws at the first other name, so
/// no list after such an element is read.
bool is_read_below_primitive(const std::string& name) {
  return name == "input" || name == "vcount" || name == "p" || name == "extra" || name == "ph";
}

bool is_data_array(const std::string& name) {
  return name == "float_array" || name == "Name_array" || name == "IDREF_array";
}

/// XML whitespace, which is exactly what assimp's SkipSpacesAndLineEnd skips.
bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}
bool is_digit(char c) {
  return c >= '0' && c <= '9';
}

std::string printable(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u < 0x7f) {
      out += c;
    } else {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\x%02x", u);
      out += buffer;
    }
  }
  return out;
}

constexpr std::size_t kNone = static_cast<std::size_t>(-1);

/// UTF-8 continuation bytes do not start a character (columns count characters).
bool is_continuation(char c) {
  return (static_cast<unsigned char>(c) & 0xc0) == 0x80;
}

struct Element {
  std::string name;
  /// Indices into the open-element stack, taken from the parent when opened, so that finding
  /// them costs O(1) however deep the nesting (walking the stack made the check quadratic).
  std::size_t container_at = kNone;  ///< nearest enclosing primitive or vertex_weights
  std::size_t accessor_at = kNone;   ///< nearest enclosing accessor
  bool walk_stopped = false;         ///< a primitive: assimp stops reading its lists (see above)
  ListKind kind = ListKind::None;
  Container container = Container::None;
  std::size_t offset = 0;  ///< of its '<'
  bool has_count = false;
  std::uint64_t count = 0;
  std::size_t count_offset = 0;  ///< of the count attribute's value
  // A list's own numbers.
  std::uint64_t values = 0;
  std::uint64_t sum = 0;
  // A container's lists.
  std::uint64_t indices = 0;      ///< in its `<p>` lists
  std::uint64_t counts = 0;       ///< values in its `<vcount>`
  std::uint64_t counts_sum = 0;   ///< their sum
  bool has_counts = false;        ///< it has a `<vcount>` assimp reads
  std::uint64_t pair_values = 0;  ///< values in its `<v>`
  // Data arrays and accessors.
  std::string id;
  std::string source;        ///< an accessor's "#array-id"
  std::uint64_t stride = 1;  ///< an accessor's
  std::uint64_t first = 0;   ///< an accessor's offset attribute
  std::uint64_t params = 0;  ///< an accessor's <param> elements
};

class ColladaChecker {
 public:
  ColladaChecker(std::string path, std::string data)
      : path_(std::move(path)), data_(std::move(data)) {
    // assimp hands the file to pugixml as a C string: it ends at the first NUL.
    const std::size_t nul = data_.find('\0');
    if (nul != std::string::npos) data_.resize(nul);
  }

  void check() {
    std::size_t pos = 0;
    while (pos < data_.size()) {
      const std::size_t lt = data_.find('<', pos);
      const std::size_t text_end = lt == std::string::npos ? data_.size() : lt;
      text(pos, text_end);
      if (lt == std::string::npos) break;
      pos = markup(lt);
    }
    // Unclosed elements are pugixml's error; their lists were checked as far as they go.
    for (const Element& accessor : accessors_) check_accessor(accessor);
  }

 private:
  [[noreturn]] void fail(std::size_t offset, const std::string& message) const {
    int line = 1;
    int column = 1;
    // A byte-order mark is not a character of the first line.
    const std::size_t first =
        data_.compare(0, kUtf8Bom.size(), kUtf8Bom) == 0 ? kUtf8Bom.size() : 0;
    for (std::size_t i = first; i < offset && i < data_.size(); ++i) {
      if (data_[i] == '\n') {
        ++line;
        column = 1;
      } else if (!is_continuation(data_[i])) {
        ++column;
      }
    }
    throw ParseError(SourceLocation{path_, line, column}, "invalid COLLADA file: " + message);
  }

  std::size_t find_or_fail(const char* token, std::size_t from, std::size_t start,
                           const char* what) const {
    const std::size_t at = data_.find(token, from);
    if (at == std::string::npos) fail(start, std::string("unterminated ") + what);
    return at;
  }

  /// Handles the markup starting at `lt`; returns the offset after it.
  std::size_t markup(std::size_t lt) {
    if (data_.compare(lt, 4, "<!--") == 0) return find_or_fail("-->", lt + 4, lt, "comment") + 3;
    if (data_.compare(lt, 9, "<![CDATA[") == 0) {
      const std::size_t end = find_or_fail("]]>", lt + 9, lt, "CDATA section");
      text(lt + 9, end);
      return end + 3;
    }
    if (data_.compare(lt, 2, "<?") == 0)
      return find_or_fail("?>", lt + 2, lt, "processing instruction") + 2;
    if (data_.compare(lt, 2, "<!") == 0) return declaration(lt);
    if (data_.compare(lt, 2, "</") == 0) {
      const std::size_t gt = find_or_fail(">", lt + 2, lt, "end tag");
      if (!open_.empty()) close();
      return gt + 1;
    }
    return start_tag(lt);
  }

  /// <!DOCTYPE ...> with an optional internal subset in brackets.
  std::size_t declaration(std::size_t lt) const {
    int depth = 0;
    for (std::size_t i = lt + 2; i < data_.size(); ++i) {
      const char c = data_[i];
      if (c == '"' || c == '\'') {
        i = data_.find(c, i + 1);
        if (i == std::string::npos) break;
      } else if (c == '[') {
        ++depth;
      } else if (c == ']') {
        --depth;
      } else if (c == '>' && depth <= 0) {
        return i + 1;
      }
    }
    fail(lt, "unterminated declaration");
  }

  std::size_t start_tag(std::size_t lt) {
    std::size_t i = lt + 1;
    while (i < data_.size() && !is_space(data_[i]) && data_[i] != '>' && data_[i] != '/') ++i;
    Element e;
    e.name = data_.substr(lt + 1, i - lt - 1);
    e.offset = lt;
    while (true) {
      while (i < data_.size() && is_space(data_[i])) ++i;
      if (i >= data_.size()) fail(lt, "unterminated start tag <" + printable(e.name) + ">");
      if (data_[i] == '>' || (data_[i] == '/' && i + 1 < data_.size() && data_[i + 1] == '>')) {
        const bool empty = data_[i] == '/';
        open(std::move(e));
        if (empty) close();
        return i + (empty ? 2 : 1);
      }
      const std::size_t name_start = i;
      while (i < data_.size() && !is_space(data_[i]) && data_[i] != '=' && data_[i] != '>') ++i;
      const std::string attribute = data_.substr(name_start, i - name_start);
      while (i < data_.size() && is_space(data_[i])) ++i;
      if (i >= data_.size() || data_[i] != '=') fail(i, "expected '=' after attribute name");
      ++i;
      while (i < data_.size() && is_space(data_[i])) ++i;
      if (i >= data_.size() || (data_[i] != '"' && data_[i] != '\''))
        fail(i, "expected a quoted attribute value");
      const std::size_t value_start = i + 1;
      const std::size_t value_end = data_.find(data_[i], value_start);
      if (value_end == std::string::npos) fail(i, "unterminated attribute value");
      attribute_value(e, attribute, value_start, value_end);
      i = value_end + 1;
    }
  }

  void attribute_value(Element& e, const std::string& attribute, std::size_t begin,
                       std::size_t end) const {
    if (attribute == "count") {
      e.has_count = true;
      e.count = read_integer(e, attribute, begin, end);
      e.count_offset = begin;
    } else if (attribute == "id") {
      e.id = data_.substr(begin, end - begin);
    } else if (e.name == "accessor" && attribute == "source") {
      e.source = data_.substr(begin, end - begin);
    } else if (e.name == "accessor" && attribute == "stride") {
      e.stride = read_integer(e, attribute, begin, end);
    } else if (e.name == "accessor" && attribute == "offset") {
      e.first = read_integer(e, attribute, begin, end);
    }
  }

  std::uint64_t read_integer(const Element& e, const std::string& attribute, std::size_t begin,
                             std::size_t end) const {
    std::size_t b = begin;
    std::size_t t = end;
    while (b < t && is_space(data_[b])) ++b;
    while (t > b && is_space(data_[t - 1])) --t;
    std::uint64_t value = 0;
    bool ok = b < t;
    for (std::size_t i = b; i < t && ok; ++i) {
      ok = is_digit(data_[i]);
      value = std::min(value * 10 + static_cast<std::uint64_t>(data_[i] - '0'), kMaxListValue + 1);
    }
    if (!ok || value > kMaxListValue)
      fail(begin, attribute + " of <" + printable(e.name) + "> must be an integer from 0 to " +
                      std::to_string(kMaxListValue) + ", found '" +
                      printable(data_.substr(begin, end - begin)) + "'");
    return value;
  }

  void open(Element e) {
    // assimp 5.2.5 builds bones from an instanced skin without relating its <v> indices and
    // <vertex_weights count> to the joints, weights and mesh (SEGV, 2^63-byte allocation,
    // ai_assert abort: tests/fuzz/regressions/mesh/dae-skin-*). Collision geometry needs no
    // skin, so an instanced controller is refused rather than validated half-way.
    if (e.name == "instance_controller")
      fail(e.offset,
           "<instance_controller> (a skinned or morphed instance) is not supported; "
           "instance the mesh with <instance_geometry>");
    if (open_.size() >= kMaxElementDepth)
      fail(e.offset, "<" + printable(e.name) + "> is nested deeper than " +
                         std::to_string(kMaxElementDepth) +
                         " elements (assimp's recursive reader overflows its stack)");
    if (!open_.empty()) {
      const std::size_t parent_at = open_.size() - 1;
      const Element& parent = open_.back();
      e.container_at = parent.container != Container::None ? parent_at : parent.container_at;
      e.accessor_at = parent.name == "accessor" ? parent_at : parent.accessor_at;
    }
    Element* container = e.container_at == kNone ? nullptr : &open_[e.container_at];
    const bool in_primitive = container != nullptr && container->container == Container::Primitive;
    // assimp reads only direct children of <vertex_weights>.
    const bool in_weights = container != nullptr &&
                            container->container == Container::VertexWeights &&
                            e.container_at == open_.size() - 1;
    if (in_primitive && !is_read_below_primitive(e.name)) container->walk_stopped = true;
    const bool primitive_list = in_primitive && !container->walk_stopped;
    if (is_primitive(e.name)) {
      e.container = Container::Primitive;
    } else if (e.name == "vertex_weights") {
      e.container = Container::VertexWeights;
    } else if (e.name == "p" && primitive_list) {
      e.kind = ListKind::Indices;
    } else if (e.name == "vcount" && (primitive_list || in_weights)) {
      e.kind = ListKind::Counts;
    } else if (e.name == "v" && in_weights) {
      e.kind = ListKind::Pairs;
    } else if (is_data_array(e.name)) {
      e.kind = ListKind::Values;
    }
    if (!open_.empty()) finish_value(open_.back());
    if (e.name == "param" && e.accessor_at != kNone) ++open_[e.accessor_at].params;
    open_.push_back(std::move(e));
  }

  void close() {
    finish_value(open_.back());
    Element e = std::move(open_.back());
    open_.pop_back();
    if (e.kind == ListKind::Values && e.has_count && e.count > e.values)
      fail(e.count_offset, "<" + e.name + "> declares count=" + std::to_string(e.count) +
                               " but holds " + std::to_string(e.values) + " values");
    // assimp keeps exactly `count` values of an array (0 without the attribute); the last of
    // several arrays with one id wins, as in its data library.
    if (e.kind == ListKind::Values) arrays_[e.id] = {e.count, e.name};
    if (e.name == "accessor") accessors_.push_back(std::move(e));
    if (e.kind == ListKind::Indices || e.kind == ListKind::Counts || e.kind == ListKind::Pairs)
      add_to_container(e);
    if (e.container == Container::Primitive) check_primitive(e);
    if (e.container == Container::VertexWeights) check_vertex_weights(e);
  }

  void add_to_container(const Element& list) {
    // A list's kind is set only below an open container, which is still open here.
    Element& container = open_[list.container_at];
    if (list.kind == ListKind::Indices) container.indices += list.values;
    if (list.kind == ListKind::Pairs) container.pair_values += list.values;
    if (list.kind == ListKind::Counts) {
      container.counts += list.values;
      container.counts_sum += list.sum;
      container.has_counts = true;
    }
  }

  /// assimp 5.2.5 reads an accessor's values without comparing them with its array's size
  /// (an array without a count is empty: a null pointer read): value k of element i is at
  /// offset + i * stride + k, k below the number of params.
  void check_accessor(const Element& e) const {
    if (e.count == 0 || e.source.size() < 2 || e.source[0] != '#') return;
    const auto array = arrays_.find(e.source.substr(1));
    if (array == arrays_.end()) return;  // assimp reports the unresolved reference itself
    const std::uint64_t needed = e.first + (e.count - 1) * e.stride + std::max(e.stride, e.params);
    if (needed > array->second.count)
      fail(e.offset, "<accessor> of '" + printable(e.source) + "' reads " + std::to_string(needed) +
                         " values (offset " + std::to_string(e.first) + ", count " +
                         std::to_string(e.count) + ", stride " + std::to_string(e.stride) + ", " +
                         std::to_string(e.params) + " params) but its <" + array->second.name +
                         "> declares count=" + std::to_string(array->second.count));
  }

  void check_primitive(const Element& e) const {
    const std::string tag = "<" + e.name + ">";
    if (e.has_count && e.count > e.indices)
      fail(e.count_offset, tag + " declares count=" + std::to_string(e.count) +
                               " but its <p> lists hold " + std::to_string(e.indices) + " indices");
    if (e.counts_sum > e.indices)
      fail(e.offset, "the <vcount> values of this " + tag + " add up to " +
                         std::to_string(e.counts_sum) + " vertices but its <p> lists hold " +
                         std::to_string(e.indices) + " indices");
  }

  void check_vertex_weights(const Element& e) const {
    // Without a <vcount> assimp still resizes its weight counts to `count` (zero-filled, no
    // influences): allowed up to the file's size in bytes, as a skinned mesh needs more than a
    // byte per vertex; larger counts only allocate.
    if (!e.has_counts && e.has_count && e.count > data_.size())
      fail(e.count_offset, "<vertex_weights> declares count=" + std::to_string(e.count) +
                               " without a <vcount>: assimp allocates that many weight counts, "
                               "so without a <vcount> it may not exceed the file's size (" +
                               std::to_string(data_.size()) + " bytes)");
    if (e.has_counts && e.has_count && e.count > e.counts)
      fail(e.count_offset, "<vertex_weights> declares count=" + std::to_string(e.count) +
                               " but its <vcount> holds " + std::to_string(e.counts) + " values");
    if (e.counts_sum > e.pair_values / kValuesPerInfluence)
      fail(e.offset, "the <vcount> values of this <vertex_weights> add up to " +
                         std::to_string(e.counts_sum) + " influences but its <v> holds " +
                         std::to_string(e.pair_values) + " values (a joint and a weight each)");
  }

  /// Character data in [begin, end) of the innermost open element (text or CDATA). A value
  /// never continues across markup (pugixml splits the text there too).
  void text(std::size_t begin, std::size_t end) {
    if (open_.empty() || open_.back().kind == ListKind::None) return;
    Element& e = open_.back();
    for (std::size_t i = begin; i < end; ++i) {
      const std::size_t at = i;
      char c = data_[i];
      if (c == '&') c = reference(i, end);  // moves i to the reference's ';'
      if (is_space(c)) {
        finish_value(e);
      } else if (e.kind == ListKind::Values) {
        if (!in_value_) ++e.values;
        in_value_ = true;
      } else if (c == '-' && e.kind == ListKind::Pairs && !in_value_) {
        // Joint -1 (the bind shape): assimp's strtoul10 stops at the sign, so this and the
        // rest of the list read as 0, but its loop runs only as often as <vcount> says.
        in_value_ = true;
        negative_ = true;
        value_start_ = at;
        value_ = 0;
        ++e.values;
      } else {
        if (!is_digit(c)) bad_character(e, at, c, i);
        if (!in_value_) {
          in_value_ = true;
          value_start_ = at;
          value_ = 0;
          ++e.values;
        }
        value_ = value_ * 10 + static_cast<std::uint64_t>(c - '0');
        if (negative_ && value_ > kBindShapeJoint) bad_negative(e);
        if (value_ > kMaxListValue)
          fail(value_start_, "value in <" + e.name + "> is larger than " +
                                 std::to_string(kMaxListValue) +
                                 " (assimp's reader would wrap it around)");
      }
    }
    finish_value(e);
  }

  void finish_value(Element& e) {
    if (in_value_ && e.kind == ListKind::Counts) e.sum += value_;
    if (in_value_ && negative_ && value_ != kBindShapeJoint) bad_negative(e);
    negative_ = false;
    in_value_ = false;
    value_ = 0;
  }

  static int digit_value(char c, bool hex) {
    if (is_digit(c)) return c - '0';
    if (!hex) return -1;
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  }

  /// Decodes the numeric character reference at data_[i] ('&') and leaves i on its ';'. Returns
  /// '&' (which no number list allows) for anything else, and for references to non-ASCII
  /// characters.
  char reference(std::size_t& i, std::size_t end) const {
    const std::size_t semicolon = data_.find(';', i);
    if (semicolon == std::string::npos || semicolon >= end || data_.compare(i, 2, "&#") != 0)
      return '&';
    const bool hex = i + 2 < semicolon && (data_[i + 2] == 'x' || data_[i + 2] == 'X');
    std::size_t j = i + (hex ? 3 : 2);
    if (j >= semicolon) return '&';
    constexpr std::uint64_t kFirstNonAscii = 0x80;
    std::uint64_t code = 0;
    for (; j < semicolon; ++j) {
      const int d = digit_value(data_[j], hex);
      if (d < 0) return '&';
      code = std::min<std::uint64_t>(code * (hex ? 16 : 10) + static_cast<std::uint64_t>(d),
                                     kFirstNonAscii);
    }
    if (code >= kFirstNonAscii) return '&';
    i = semicolon;
    return static_cast<char>(code);
  }

  /// The list's text at [at, last] is a character no number list allows. In a <p> list a sign
  /// does not stall assimp (strtol10 skips it) but -1 becomes index 0, a silently wrong mesh.
  [[noreturn]] void bad_character(const Element& e, std::size_t at, char c,
                                  std::size_t last) const {
    const std::string list = "<" + e.name + "> " + (e.kind == ListKind::Indices ? "index " : "") +
                             "list (it holds unsigned integers separated by whitespace)";
    if (c == '-') fail(at, "negative value in the " + list);
    fail(at, "unexpected '" + printable(data_.substr(at, last - at + 1)) + "' in the " + list);
  }

  [[noreturn]] void bad_negative(const Element& e) const {
    fail(value_start_, "negative value in the <" + e.name +
                           "> list other than -1 (the bind shape; it holds joint and weight "
                           "indices separated by whitespace)");
  }

  std::string path_;
  std::string data_;
  std::vector<Element> open_;
  struct DataArray {
    std::uint64_t count = 0;
    std::string name;
  };
  std::map<std::string, DataArray> arrays_;
  std::vector<Element> accessors_;
  bool in_value_ = false;
  bool negative_ = false;  ///< the value being read started with '-' (only in <v>)
  std::size_t value_start_ = 0;
  std::uint64_t value_ = 0;
};

}  // namespace

bool has_collada_signature(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(kSignatureBytes, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
  head.erase(std::remove(head.begin(), head.end(), '\0'), head.end());
  std::transform(head.begin(), head.end(), head.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return head.find("<collada") != std::string::npos;
}

void check_collada_file(const std::string& path) {
  ColladaChecker(path, read_file_bytes(path)).check();
}

}  // namespace attache
