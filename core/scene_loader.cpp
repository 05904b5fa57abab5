// Scene files: YAML → Scene. The format is documented in docs/formats.md; keep the two in step.
//
// Structure: a scene file may `extends:` another one. Documents are read base-first, their
// sections are merged at node level (maps key by key, lists appended, parameters overridden by
// name), and only then evaluated, so a derived file's parameter overrides reach every expression
// of its base. Every node keeps the document it came from, so errors name the right file and
// relative paths resolve against the right folder.

#include "core/scene_loader.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <tuple>

#include "core/error.h"
#include "core/mesh_io.h"
#include "core/primitives.h"
#include "core/scene_expression.h"

namespace attache {
namespace {

namespace fs = std::filesystem;

constexpr int kDefaultCylinderSegments = 24;
constexpr int kDefaultSphereSegments = 24;
constexpr int kDefaultSphereRings = 12;
constexpr int kDefaultCapsuleRings = 6;
constexpr int kMaxTessellation = 1024;  ///< per primitive axis; beyond that it is a typo
constexpr int kMaxExtendsDepth = 16;    ///< `extends:` chains longer than this are a cycle
constexpr int kDefaultGeneratedGrasps = 4;
constexpr int kMaxGeneratedGrasps = 360;
constexpr double kDefaultTopGraspDepth = 0.03;  ///< [m] tool point below the top face
constexpr double kDefaultSideGraspHeightFraction = 0.5;
constexpr double kDefaultCameraFovDeg = 45;
/// A place farther than this from its support's bounding box is almost surely a wrong frame.
constexpr double kPlaceSupportTolerance = 0.05;  // [m]
constexpr double kJointLimitTolerance = 1e-9;
/// An object exactly as wide as `max_width` still fits (its vertices carry rounding error).
constexpr double kWidthTolerance = 1e-6;  // [m]

// ---------------------------------------------------------------------------------------------
// Located nodes and error reporting

struct Document {
  std::string file;  ///< as given by the user, for messages
  std::string dir;   ///< folder for relative paths
  YAML::Node root;
};

/// A YAML node together with the document it came from.
struct Located {
  YAML::Node node;
  const Document* doc = nullptr;

  bool defined() const { return node.IsDefined(); }
  Located child(const YAML::Node& n) const { return {n, doc}; }
};

SourceLocation where(const Located& n) {
  SourceLocation loc{n.doc ? n.doc->file : std::string(), 0, 0};
  const YAML::Mark mark = n.node.IsDefined() ? n.node.Mark() : YAML::Mark::null_mark();
  if (!mark.is_null()) {
    loc.line = mark.line + 1;
    loc.column = mark.column + 1;
  }
  return loc;
}

[[noreturn]] void fail(const Located& n, const std::string& message) {
  throw ParseError(where(n), message);
}

std::string in_quotes(const std::string& s) {
  return "'" + s + "'";
}

std::string join(const std::vector<std::string>& items, const std::string& sep) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? sep : "") + items[i];
  return out;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

const char* kind_of(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null:
      return "nothing";
    case YAML::NodeType::Scalar:
      return "a scalar";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a map";
    default:
      return "an undefined node";
  }
}

/// Reads one YAML map: rejects unknown and duplicate keys up front, so typos never pass silently.
class MapReader {
 public:
  MapReader(const Located& map, std::string what, std::vector<std::string> allowed)
      : map_(map), what_(std::move(what)) {
    if (!map.node.IsMap()) fail(map, "expected a map for " + what_ + ", got " + kind_of(map.node));
    for (auto it = map.node.begin(); it != map.node.end(); ++it) {
      const Located key = map.child(it->first);
      if (!it->first.IsScalar()) fail(key, "keys of " + what_ + " must be plain names");
      const std::string name = it->first.Scalar();
      if (std::find(allowed.begin(), allowed.end(), name) == allowed.end())
        fail(key, "unknown key " + in_quotes(name) + " in " + what_ +
                      " (expected one of: " + join(allowed, ", ") + ")");
      if (!entries_.emplace(name, std::make_pair(key, map.child(it->second))).second)
        fail(key, "duplicate key " + in_quotes(name) + " in " + what_);
    }
  }

  bool has(const std::string& key) const { return entries_.count(key) != 0; }
  /// The value, or an undefined Located (carrying the map's document) if absent.
  Located get(const std::string& key) const {
    auto it = entries_.find(key);
    return it == entries_.end() ? Located{YAML::Node(YAML::NodeType::Undefined), map_.doc}
                                : it->second.second;
  }
  Located require(const std::string& key) const {
    if (!has(key)) fail(map_, "missing key " + in_quotes(key) + " in " + what_);
    return get(key);
  }
  Located key_node(const std::string& key) const { return entries_.at(key).first; }
  const Located& node() const { return map_; }
  const std::string& what() const { return what_; }
  /// Exactly one of `keys` must be present; returns it.
  std::string require_one_of(const std::vector<std::string>& keys) const {
    std::vector<std::string> present;
    for (const std::string& k : keys)
      if (has(k)) present.push_back(k);
    if (present.size() == 1) return present.front();
    if (present.empty())
      fail(map_, "missing key in " + what_ + ": expected one of " + join(keys, ", "));
    fail(key_node(present[1]),
         "keys " + join(present, " and ") + " exclude each other in " + what_);
  }

 private:
  Located map_;
  std::string what_;
  std::map<std::string, std::pair<Located, Located>> entries_;
};

// ---------------------------------------------------------------------------------------------
// The loader

struct GeometryResult {
  TriangleMesh mesh;
  /// Offset that moves the primitive from centred to standing on its frame's xy plane.
  double base_offset = 0;
};

class SceneReader {
 public:
  Scene load_file(const std::string& path) {
    read_document_chain(path, nullptr, 0);
    return build();
  }

  Scene load_string(const std::string& yaml, const std::string& source,
                    const std::string& base_dir) {
    add_document(yaml, source, base_dir, nullptr, 0);
    return build();
  }

 private:
  // ----- documents and merging -----

  void read_document_chain(const std::string& path, const Located* from, int depth) {
    // A directory opens as an empty stream on Linux; say what it is instead of "empty file".
    std::error_code ec;
    if (fs::is_directory(path, ec)) throw FileNotFoundError(path, "is a directory");
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      if (from) fail(*from, "scene file " + in_quotes(path) + " not found or unreadable");
      throw FileNotFoundError(path, fs::exists(path) ? "permission denied" : "no such file");
    }
    std::stringstream text;
    text << in.rdbuf();
    if (in.bad()) throw FileNotFoundError(path, "read error");
    std::string dir = fs::path(path).parent_path().string();
    if (dir.empty()) dir = ".";
    add_document(text.str(), path, dir, from, depth);
  }

  void add_document(const std::string& text, const std::string& file, const std::string& dir,
                    const Located* from, int depth) {
    auto doc = std::make_unique<Document>();
    doc->file = file;
    doc->dir = dir;
    try {
      doc->root = YAML::Load(text);
    } catch (const YAML::ParserException& e) {
      throw ParseError(SourceLocation{file, e.mark.line + 1, e.mark.column + 1},
                       "invalid YAML: " + e.msg);
    }
    const Document* d = doc.get();
    documents_.push_back(std::move(doc));
    const Located root{d->root, d};
    if (root.node.IsNull() || !root.node.IsDefined())
      throw ParseError(SourceLocation{file, 0, 0}, "empty scene file");
    const MapReader top(root, "the scene file",
                        {"name", "extends", "parameters", "robot", "options", "grasp_sets",
                         "statics", "movables", "places", "cameras"});
    if (top.has("extends")) {
      if (depth >= kMaxExtendsDepth)
        fail(top.key_node("extends"), "'extends' nested deeper than " +
                                          std::to_string(kMaxExtendsDepth) + " files (a cycle?)");
      const Located ext = top.get("extends");
      const std::string base = resolve_scene_path(ext);
      for (const auto& other : documents_)
        if (other.get() != d && fs::weakly_canonical(other->file) == fs::weakly_canonical(base))
          fail(ext, "'extends' cycle: " + in_quotes(base) + " is already being read");
      read_document_chain(base, &ext, depth + 1);
    }
    if (top.has("name")) name_ = top.get("name");
    if (top.has("parameters")) {
      const Located params = top.get("parameters");
      if (!params.node.IsMap())
        fail(params, std::string("expected a map of name: value for 'parameters', got ") +
                         kind_of(params.node));
      for (auto it = params.node.begin(); it != params.node.end(); ++it) {
        const Located key = params.child(it->first);
        const std::string name = it->first.IsScalar() ? it->first.Scalar() : "";
        if (!is_expression_identifier(name))
          fail(key, "parameter name " + in_quotes(name) +
                        " is not an identifier (letters, digits, '_', starting with a letter)");
        if (is_expression_builtin(name))
          fail(key, "parameter " + in_quotes(name) + " would hide the built-in of that name");
        if (params_doc_.count(name) && params_doc_.at(name) == d)
          fail(key, "duplicate parameter " + in_quotes(name));
        if (!it->second.IsScalar())
          fail(params.child(it->second), "parameter " + in_quotes(name) +
                                             " must be a number or "
                                             "an expression, got " +
                                             kind_of(it->second));
        params_doc_[name] = d;
        expressions_.define(name, it->second.Scalar(), where(params.child(it->second)));
      }
    }
    merge_map(top, "robot", robot_keys_);
    merge_map(top, "options", option_keys_);
    if (top.has("grasp_sets")) {
      const Located sets = top.get("grasp_sets");
      if (!sets.node.IsMap())
        fail(sets,
             std::string("expected a map of set name: list of grasps for 'grasp_sets', got ") +
                 kind_of(sets.node));
      std::set<std::string> here;
      for (auto it = sets.node.begin(); it != sets.node.end(); ++it) {
        const std::string name = it->first.IsScalar() ? it->first.Scalar() : "";
        if (!is_identifier(name))
          fail(sets.child(it->first),
               "grasp set name " + in_quotes(name) + " is not an identifier");
        if (!here.insert(name).second)
          fail(sets.child(it->first), "duplicate grasp set " + in_quotes(name));
        grasp_sets_[name] = sets.child(it->second);  // a derived file's set replaces its base's
      }
    }
    append_list(top, "statics", statics_);
    append_list(top, "movables", movables_);
    append_list(top, "places", places_);
    append_list(top, "cameras", cameras_);
  }

  static void merge_map(const MapReader& top, const std::string& key,
                        std::map<std::string, std::pair<Located, Located>>& into) {
    if (!top.has(key)) return;
    const MapReader section(top.get(key), in_quotes(key), allowed_keys(key));
    for (auto it = section.node().node.begin(); it != section.node().node.end(); ++it) {
      const std::string k = it->first.Scalar();
      into[k] = {section.key_node(k), section.get(k)};
    }
  }

  static std::vector<std::string> allowed_keys(const std::string& section) {
    if (section == "robot") return {"urdf", "tool_link", "base_pose", "initial_configuration"};
    return {"safety_distance", "default_goal"};
  }

  static void append_list(const MapReader& top, const std::string& key,
                          std::vector<Located>& into) {
    if (!top.has(key)) return;
    const Located list = top.get(key);
    if (list.node.IsNull()) return;
    if (!list.node.IsSequence())
      fail(list, "expected a list for " + in_quotes(key) + ", got " + kind_of(list.node));
    for (const YAML::Node& item : list.node) into.push_back(list.child(item));
  }

  // ----- paths -----

  std::vector<fs::path> search_candidates(const Located& at, const std::string& rel) const {
    const fs::path p(rel);
    if (p.is_absolute()) return {p};
    std::vector<fs::path> out{fs::path(at.doc->dir) / p};
    if (const char* data = std::getenv("ATTACHE_DATA_DIR"); data && *data)
      out.push_back(fs::path(data) / "resources" / p);
#ifdef ATTACHE_SOURCE_DIR
    out.push_back(fs::path(ATTACHE_SOURCE_DIR) / "resources" / p);
#endif
    return out;
  }

  /// First existing candidate; otherwise a ParseError listing where it looked.
  std::string resolve(const Located& at, const std::string& what) const {
    const std::string rel = string_value(at, what);
    std::vector<std::string> tried;
    for (const fs::path& c : search_candidates(at, rel)) {
      std::error_code ec;
      if (fs::is_regular_file(c, ec)) return c.lexically_normal().string();
      tried.push_back(c.lexically_normal().string());
    }
    fail(at, what + " " + in_quotes(rel) + " not found (looked in: " + join(tried, ", ") + ")");
  }

  std::string resolve_scene_path(const Located& at) const {
    const std::string rel = string_value(at, "'extends'");
    const fs::path p = fs::path(rel).is_absolute() ? fs::path(rel) : fs::path(at.doc->dir) / rel;
    std::error_code ec;
    if (!fs::is_regular_file(p, ec))
      fail(at, "scene file " + in_quotes(rel) + " named by 'extends' not found (looked in: " +
                   p.lexically_normal().string() + ")");
    return p.lexically_normal().string();
  }

  // ----- scalars -----

  static std::string string_value(const Located& n, const std::string& what) {
    if (!n.node.IsScalar()) fail(n, "expected a string for " + what + ", got " + kind_of(n.node));
    return n.node.Scalar();
  }

  double number(const Located& n, const std::string& what) {
    if (!n.node.IsScalar()) fail(n, "expected a number for " + what + ", got " + kind_of(n.node));
    try {
      return expressions_.evaluate(n.node.Scalar(), where(n));
    } catch (const ExpressionError& e) {
      fail(n, "in " + what + ": " + e.what());
    }
  }

  double positive(const Located& n, const std::string& what) {
    const double v = number(n, what);
    if (!(v > 0)) fail(n, what + " must be positive, got " + format(v));
    return v;
  }

  double non_negative(const Located& n, const std::string& what) {
    const double v = number(n, what);
    if (!(v >= 0)) fail(n, what + " must not be negative, got " + format(v));
    return v;
  }

  int integer(const Located& n, const std::string& what, int min, int max) {
    const double v = number(n, what);
    if (std::abs(v - std::round(v)) > 1e-9)
      fail(n, what + " must be a whole number, got " + format(v));
    if (v < min || v > max)
      fail(n, what + " must be between " + std::to_string(min) + " and " + std::to_string(max) +
                  ", got " + format(v));
    return static_cast<int>(std::lround(v));
  }

  std::vector<double> numbers(const Located& n, const std::string& what, std::size_t min_size,
                              std::size_t max_size) {
    const std::string expect = min_size == max_size
                                   ? std::to_string(min_size)
                                   : std::to_string(min_size) + " to " + std::to_string(max_size);
    if (!n.node.IsSequence())
      fail(n, "expected a list of " + expect + " numbers for " + what + ", got " + kind_of(n.node));
    if (n.node.size() < min_size || n.node.size() > max_size)
      fail(n, "expected " + expect + " numbers for " + what + ", got " +
                  std::to_string(n.node.size()));
    std::vector<double> out;
    for (std::size_t i = 0; i < n.node.size(); ++i)
      out.push_back(number(n.child(n.node[i]), what + "[" + std::to_string(i) + "]"));
    return out;
  }

  Vec3 vec3(const Located& n, const std::string& what) {
    const std::vector<double> v = numbers(n, what, 3, 3);
    return Vec3(v[0], v[1], v[2]);
  }

  static std::string format(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  }

  /// Rotation from `rpy` (radians, URDF convention R = Rz(yaw) Ry(pitch) Rx(roll)), `rpy_deg`,
  /// or `quat` [w, x, y, z]; identity if none is given.
  Eigen::Matrix3d rotation(const MapReader& m) {
    std::vector<std::string> present;
    for (const char* k : {"rpy", "rpy_deg", "quat"})
      if (m.has(k)) present.push_back(k);
    if (present.empty()) return Eigen::Matrix3d::Identity();
    if (present.size() > 1)
      fail(m.key_node(present[1]),
           "keys " + join(present, " and ") + " exclude each other in " + m.what());
    if (present[0] == "quat") {
      const std::vector<double> q = numbers(m.get("quat"), "'quat' [w, x, y, z]", 4, 4);
      const Eigen::Quaterniond quat(q[0], q[1], q[2], q[3]);
      if (quat.norm() < 1e-9) fail(m.get("quat"), "'quat' must not be zero");
      return quat.normalized().toRotationMatrix();
    }
    Vec3 rpy = vec3(m.get(present[0]), in_quotes(present[0]));
    if (present[0] == "rpy_deg") rpy *= M_PI / 180.0;
    return (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
            Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
        .toRotationMatrix();
  }

  /// Pose map {xyz, rpy | rpy_deg | quat}.
  Isometry3 pose(const Located& n, const std::string& what) {
    const MapReader m(n, what, {"xyz", "rpy", "rpy_deg", "quat"});
    return pose_from(m);
  }

  /// Reads xyz/rotation keys from an already checked map.
  Isometry3 pose_from(const MapReader& m) {
    Isometry3 X = Isometry3::Identity();
    if (m.has("xyz")) X.translation() = vec3(m.get("xyz"), "'xyz'");
    X.linear() = rotation(m);
    return X;
  }

  Eigen::Vector4f color(const Located& n, const std::string& what) {
    const std::vector<double> c = numbers(n, what, 3, 4);
    for (std::size_t i = 0; i < c.size(); ++i)
      if (c[i] < 0 || c[i] > 1)
        fail(n.child(n.node[i]), what + " components must lie in [0, 1], got " + format(c[i]));
    return Eigen::Vector4f(static_cast<float>(c[0]), static_cast<float>(c[1]),
                           static_cast<float>(c[2]),
                           c.size() == 4 ? static_cast<float>(c[3]) : 1.f);
  }

  // ----- names -----

  static bool is_identifier(const std::string& s) {
    if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0]))) return false;
    return std::all_of(s.begin(), s.end(), [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
    });
  }

  /// Object and place names share one namespace: they all become PDDL objects.
  std::string claim_name(const Located& n, const std::string& what) {
    const std::string name = string_value(n, "the name of " + what);
    if (!is_identifier(name))
      fail(n, "name " + in_quotes(name) + " of " + what +
                  " is not an identifier (letters, digits, '_' and '-', starting with a letter)");
    auto [it, inserted] = names_.emplace(lower(name), n);
    if (!inserted)
      fail(n, "duplicate name " + in_quotes(name) + " (first used at " + where(it->second).str() +
                  "; names of objects and places are case-insensitive and share one namespace)");
    return name;
  }

  // ----- geometry -----

  GeometryResult geometry(const Located& n, const std::string& what) {
    const MapReader m(n, "the geometry of " + what,
                      {"box", "cylinder", "sphere", "capsule", "mesh", "scale"});
    const std::string kind = m.require_one_of({"box", "cylinder", "sphere", "capsule", "mesh"});
    if (kind != "mesh" && m.has("scale"))
      fail(m.key_node("scale"), "'scale' applies to mesh geometry only (in " + what + ")");
    const Located v = m.get(kind);
    GeometryResult out;
    if (kind == "box") {
      const Vec3 size = vec3(v, "box size [x, y, z]");
      for (int i = 0; i < 3; ++i)
        if (!(size[i] > 0)) fail(v, "box size must be positive, got " + format(size[i]));
      out.mesh = make_box(size);
      out.base_offset = size.z() / 2;
    } else if (kind == "cylinder") {
      const MapReader c(v, "the cylinder of " + what, {"radius", "length", "segments"});
      const double r = positive(c.require("radius"), "cylinder radius");
      const double len = positive(c.require("length"), "cylinder length");
      const int seg = c.has("segments")
                          ? integer(c.get("segments"), "cylinder segments", 3, kMaxTessellation)
                          : kDefaultCylinderSegments;
      out.mesh = make_cylinder(r, len, seg);
      out.base_offset = len / 2;
    } else if (kind == "sphere") {
      double r = 0;
      int seg = kDefaultSphereSegments, rings = kDefaultSphereRings;
      if (v.node.IsScalar()) {
        r = positive(v, "sphere radius");
      } else {
        const MapReader s(v, "the sphere of " + what, {"radius", "segments", "rings"});
        r = positive(s.require("radius"), "sphere radius");
        if (s.has("segments"))
          seg = integer(s.get("segments"), "sphere segments", 3, kMaxTessellation);
        if (s.has("rings")) rings = integer(s.get("rings"), "sphere rings", 2, kMaxTessellation);
      }
      out.mesh = make_sphere(r, seg, rings);
      out.base_offset = r;
    } else if (kind == "capsule") {
      const MapReader c(v, "the capsule of " + what, {"radius", "length", "segments", "rings"});
      const double r = positive(c.require("radius"), "capsule radius");
      const double len = non_negative(c.require("length"), "capsule length");
      const int seg = c.has("segments")
                          ? integer(c.get("segments"), "capsule segments", 3, kMaxTessellation)
                          : kDefaultCylinderSegments;
      const int rings = c.has("rings")
                            ? integer(c.get("rings"), "capsule rings", 1, kMaxTessellation)
                            : kDefaultCapsuleRings;
      out.mesh = make_capsule(r, len, seg, rings);
      out.base_offset = len / 2 + r;
    } else {
      const std::string path = resolve(v, "mesh file");
      Vec3 scale = Vec3::Ones();
      if (m.has("scale")) {
        const Located s = m.get("scale");
        if (s.node.IsScalar()) {
          scale = Vec3::Constant(positive(s, "mesh scale"));
        } else {
          scale = vec3(s, "mesh scale [x, y, z]");
          if (!(scale.array() > 0).all()) fail(s, "mesh scale must be positive");
        }
      }
      out.mesh = cached_mesh(v, path, scale);
    }
    return out;
  }

  const TriangleMesh& cached_mesh(const Located& at, const std::string& path, const Vec3& scale) {
    const auto key = std::make_tuple(path, scale.x(), scale.y(), scale.z());
    auto it = mesh_cache_.find(key);
    if (it != mesh_cache_.end()) return it->second;
    TriangleMesh mesh;
    try {
      mesh = load_mesh(path, scale);
    } catch (const Error& e) {
      fail(at, std::string("cannot load mesh file: ") + e.what());
    }
    return mesh_cache_.emplace(key, std::move(mesh)).first->second;
  }

  /// `geometry:` or `parts:` of an object. Movable primitives stand on their frame's xy plane
  /// unless `origin: center` says otherwise; statics are centred unless `origin: base`.
  TriangleMesh object_mesh(const MapReader& m, const std::string& what, bool movable) {
    const std::string kind = m.require_one_of({"geometry", "parts"});
    const bool default_base = movable;
    if (kind == "geometry") return seated(geometry(m.get("geometry"), what), m, default_base, what);
    const Located parts = m.get("parts");
    if (!parts.node.IsSequence() || parts.node.size() == 0)
      fail(parts, "expected a non-empty list of {geometry, pose} parts for " + what);
    TriangleMesh out;
    for (std::size_t i = 0; i < parts.node.size(); ++i) {
      const std::string part_what = "part " + std::to_string(i) + " of " + what;
      const MapReader p(parts.child(parts.node[i]), part_what, {"geometry", "pose", "origin"});
      const TriangleMesh mesh =
          seated(geometry(p.require("geometry"), part_what), p, default_base, part_what);
      const Isometry3 X =
          p.has("pose") ? pose(p.get("pose"), "the pose of " + part_what) : Isometry3::Identity();
      out.append(mesh, X);
    }
    return out;
  }

  TriangleMesh seated(GeometryResult g, const MapReader& m, bool default_base,
                      const std::string& what) {
    bool base = default_base;
    if (m.has("origin")) {
      const std::string o = string_value(m.get("origin"), "'origin'");
      if (o != "base" && o != "center")
        fail(m.get("origin"),
             "'origin' of " + what + " must be 'base' or 'center', got " + in_quotes(o));
      base = o == "base";
    }
    if (!base || g.base_offset == 0) return std::move(g.mesh);
    Isometry3 up = Isometry3::Identity();
    up.translation().z() = g.base_offset;
    return g.mesh.transformed(up);
  }

  // ----- sections -----

  void read_robot(Scene& scene) {
    const Located* anchor = nullptr;
    for (const auto& kv : robot_keys_) anchor = &kv.second.first;
    if (!anchor) {
      const Located root{documents_.front()->root, documents_.front().get()};
      fail(root, "missing key 'robot' in the scene file");
    }
    auto get = [&](const std::string& k) -> const Located* {
      auto it = robot_keys_.find(k);
      return it == robot_keys_.end() ? nullptr : &it->second.second;
    };
    const Located* urdf = get("urdf");
    if (!urdf) fail(*anchor, "missing key 'urdf' in 'robot'");
    scene.robot_urdf_path = resolve(*urdf, "robot URDF");
    std::string tool;
    if (const Located* t = get("tool_link")) tool = string_value(*t, "'tool_link'");
    try {
      scene.robot = RobotModel::from_urdf_file(scene.robot_urdf_path, tool);
    } catch (const Error& e) {
      fail(*urdf, std::string("cannot load robot: ") + e.what());
    }
    const RobotModel& robot = *scene.robot;
    // A URDF without actuated joints up to the tool (a typo'd joint type, the wrong file) would
    // load as a robot that can never move; planning would then report every goal unreachable.
    int chain_dof = 0;
    for (int link = robot.tool_link(); robot.links()[link].parent_joint >= 0;) {
      const Joint& j = robot.joints()[robot.links()[link].parent_joint];
      chain_dof += j.q_index >= 0;
      link = j.parent_link;
    }
    if (chain_dof == 0)
      fail(*urdf, "robot " + in_quotes(robot.name()) + " has no actuated joint between its root " +
                      "link " + in_quotes(robot.links().front().name) + " and its tool link " +
                      in_quotes(robot.links()[robot.tool_link()].name) +
                      " (the planner needs an arm: a chain of revolute or prismatic joints)");
    if (const Located* b = get("base_pose")) scene.X_WR = pose(*b, "'base_pose'");
    scene.q_initial = Eigen::VectorXd::Zero(robot.dof());
    if (const Located* q = get("initial_configuration")) {
      const std::vector<double> v =
          numbers(*q, "'initial_configuration'", 0, std::numeric_limits<std::size_t>::max());
      if (static_cast<int>(v.size()) != robot.dof())
        fail(*q, "'initial_configuration' has " + std::to_string(v.size()) + " values, robot " +
                     in_quotes(robot.name()) + " has " + std::to_string(robot.dof()) + " DOF");
      for (int i = 0; i < robot.dof(); ++i) scene.q_initial[i] = v[i];
    } else {
      // Zero may lie outside the limits of an asymmetric joint; start at the nearest valid value.
      scene.q_initial =
          scene.q_initial.cwiseMax(robot.lower_limits()).cwiseMin(robot.upper_limits());
    }
    for (int i = 0; i < robot.dof(); ++i) {
      const double qi = scene.q_initial[i];
      if (qi < robot.lower_limits()[i] - kJointLimitTolerance ||
          qi > robot.upper_limits()[i] + kJointLimitTolerance) {
        const Located* q = get("initial_configuration");
        fail(q ? q->child(q->node[i]) : *anchor,
             "initial configuration of joint " +
                 in_quotes(robot.joints()[robot.joint_of_q(i)].name) + " is " + format(qi) +
                 ", outside its limits [" + format(robot.lower_limits()[i]) + ", " +
                 format(robot.upper_limits()[i]) + "]");
      }
    }
  }

  void read_statics(Scene& scene) {
    for (std::size_t i = 0; i < statics_.size(); ++i) {
      const std::string what = "statics[" + std::to_string(i) + "]";
      const MapReader m(statics_[i], what,
                        {"name", "geometry", "parts", "origin", "pose", "color"});
      SceneObject o;
      o.name = claim_name(m.require("name"), "a static object");
      const std::string w = "static object " + in_quotes(o.name);
      o.mesh_O = object_mesh(m, w, /*movable=*/false);
      if (m.has("pose")) o.X_WO = pose(m.get("pose"), "the pose of " + w);
      if (m.has("color")) o.rgba = color(m.get("color"), "the color of " + w);
      scene.statics.push_back(std::move(o));
    }
  }

  void read_places(Scene& scene) {
    for (std::size_t i = 0; i < places_.size(); ++i) {
      const std::string what = "places[" + std::to_string(i) + "]";
      const MapReader m(places_[i], what,
                        {"name", "support", "frame", "xyz", "rpy", "rpy_deg", "quat"});
      Place p;
      p.name = claim_name(m.require("name"), "a place");
      const std::string w = "place " + in_quotes(p.name);
      const Located sup = m.require("support");
      p.support = string_value(sup, "the support of " + w);
      const SceneObject* support = scene.find_static(p.support);
      if (!support) fail(sup, w + " refers to unknown static object " + in_quotes(p.support));
      p.support = support->name;
      std::string frame = "support";
      if (m.has("frame")) frame = string_value(m.get("frame"), "the frame of " + w);
      if (frame != "support" && frame != "world")
        fail(m.get("frame"),
             "'frame' of " + w + " must be 'support' or 'world', got " + in_quotes(frame));
      const Isometry3 X = pose_from(m);
      p.X_WP = frame == "world" ? X : support->X_WO * X;
      const Aabb box = support->mesh_O.aabb().transformed(support->X_WO);
      Aabb at;
      at.extend(p.X_WP.translation());
      const double gap = box.distance(at);
      if (gap > kPlaceSupportTolerance)
        fail(m.node(), w + " lies " + format(gap) + " m from its support " + in_quotes(p.support) +
                           " (wrong support, or 'frame' should be " +
                           (frame == "world" ? "'support'" : "'world'") + "?)");
      scene.places.push_back(std::move(p));
    }
  }

  void read_movables(Scene& scene) {
    std::map<std::string, std::string> occupied;  // place → movable
    for (std::size_t i = 0; i < movables_.size(); ++i) {
      const std::string what = "movables[" + std::to_string(i) + "]";
      const MapReader m(
          movables_[i], what,
          {"name", "geometry", "parts", "origin", "pose", "place", "color", "grasps"});
      MovableObject o;
      o.name = claim_name(m.require("name"), "a movable object");
      const std::string w = "movable object " + in_quotes(o.name);
      o.mesh_O = object_mesh(m, w, /*movable=*/true);
      if (m.require_one_of({"pose", "place"}) == "place") {
        const Located pl = m.get("place");
        const std::string place = string_value(pl, "the place of " + w);
        const Place* p = scene.find_place(place);
        if (!p) fail(pl, w + " stands on unknown place " + in_quotes(place));
        auto [it, fresh] = occupied.emplace(p->name, o.name);
        if (!fresh)
          fail(pl, w + " and movable object " + in_quotes(it->second) + " both start on place " +
                       in_quotes(p->name));
        o.initial_place = p->name;
        o.X_WO = p->X_WP;
      } else {
        o.X_WO = pose(m.get("pose"), "the pose of " + w);
      }
      if (m.has("color")) o.rgba = color(m.get("color"), "the color of " + w);
      if (!m.has("grasps"))
        fail(m.node(), "missing key 'grasps' in " + w +
                           " (an object that cannot be grasped "
                           "belongs in 'statics')");
      read_grasps(m.get("grasps"), o, w, 0);
      if (o.grasps.empty()) fail(m.get("grasps"), w + " ends up with no grasps");
      scene.movables.push_back(std::move(o));
    }
  }

  // ----- grasps -----

  void add_grasp(MovableObject& o, Grasp g, const Located& at, const std::string& w) {
    if (!is_identifier(g.name))
      fail(at, "grasp name " + in_quotes(g.name) + " of " + w + " is not an identifier");
    for (const Grasp& other : o.grasps)
      if (lower(other.name) == lower(g.name))
        fail(at, "duplicate grasp " + in_quotes(g.name) + " in " + w);
    o.grasps.push_back(std::move(g));
  }

  /// `grasps:` is a list whose entries are explicit grasps, generators, or names of grasp sets.
  void read_grasps(const Located& list, MovableObject& o, const std::string& w, int depth) {
    if (depth > kMaxExtendsDepth) fail(list, "grasp sets nested too deeply (a cycle?)");
    if (list.node.IsScalar()) return use_grasp_set(list, o, w, depth);
    if (!list.node.IsSequence())
      fail(list, "expected a list of grasps, generators or grasp set names for the grasps of " + w +
                     ", got " + kind_of(list.node));
    for (std::size_t i = 0; i < list.node.size(); ++i) {
      const Located e = list.child(list.node[i]);
      if (e.node.IsScalar()) {
        use_grasp_set(e, o, w, depth);
        continue;
      }
      if (!e.node.IsMap())
        fail(e, "expected a grasp, a generator or a grasp set name, got " +
                    std::string(kind_of(e.node)));
      if (e.node["generate"].IsDefined()) {
        generate_grasps(e, o, w);
      } else if (e.node["use"].IsDefined()) {
        const MapReader u(e, "a grasp set reference", {"use"});
        use_grasp_set(u.get("use"), o, w, depth);
      } else {
        const MapReader g(
            e, "a grasp of " + w,
            {"name", "xyz", "rpy", "rpy_deg", "quat", "approach", "approach_distance"});
        Grasp grasp;
        const Located name = g.require("name");
        grasp.name = string_value(name, "the grasp name");
        grasp.X_OG = pose_from(g);
        read_approach(g, grasp);
        add_grasp(o, std::move(grasp), name, w);
      }
    }
  }

  void use_grasp_set(const Located& ref, MovableObject& o, const std::string& w, int depth) {
    const std::string name = string_value(ref, "a grasp set name");
    auto it = grasp_sets_.find(name);
    if (it == grasp_sets_.end()) {
      std::vector<std::string> known;
      for (const auto& kv : grasp_sets_) known.push_back(kv.first);
      fail(ref, "unknown grasp set " + in_quotes(name) + " in the grasps of " + w +
                    (known.empty() ? " (no 'grasp_sets' defined)"
                                   : " (known: " + join(known, ", ") + ")"));
    }
    read_grasps(it->second, o, w, depth + 1);
  }

  void read_approach(const MapReader& g, Grasp& grasp) {
    if (g.has("approach")) {
      const Vec3 a = vec3(g.get("approach"), "'approach'");
      if (a.norm() < 1e-9) fail(g.get("approach"), "'approach' must not be zero");
      grasp.approach_G = a.normalized();
    }
    if (g.has("approach_distance"))
      grasp.approach_distance = non_negative(g.get("approach_distance"), "'approach_distance'");
  }

  /// Top grasps: tool z points down (-z_O), `count` yaw angles about z_O, the tool point `depth`
  /// below the top of the object's box. Side grasps: tool z horizontal pointing into the object,
  /// tool x up, `count` directions around z_O at `height` (or `height_fraction` of the object's
  /// height); with `depth` the tool point sits that far inside the near face instead of on the
  /// axis (for objects deeper than the fingers). `max_width` drops directions whose finger-closing
  /// width (object extent along tool y) exceeds it.
  void generate_grasps(const Located& e, MovableObject& o, const std::string& w) {
    const MapReader g(e, "a grasp generator of " + w,
                      {"generate", "name", "count", "angle_offset", "depth", "height",
                       "height_fraction", "max_width", "approach_distance"});
    const std::string type = string_value(g.get("generate"), "'generate'");
    if (type != "top" && type != "side")
      fail(g.get("generate"), "'generate' must be 'top' or 'side', got " + in_quotes(type));
    if (type == "top" && (g.has("height") || g.has("height_fraction")))
      fail(g.key_node(g.has("height") ? "height" : "height_fraction"),
           "top grasps take 'depth', not a height");
    const std::string prefix = g.has("name") ? string_value(g.get("name"), "'name'") : type;
    const int count = g.has("count") ? integer(g.get("count"), "'count'", 1, kMaxGeneratedGrasps)
                                     : kDefaultGeneratedGrasps;
    const double offset =
        g.has("angle_offset") ? number(g.get("angle_offset"), "'angle_offset'") : 0.0;
    const Aabb box = o.mesh_O.aabb();
    const double height = box.max.z() - box.min.z();
    std::optional<double> max_width;
    if (g.has("max_width")) max_width = positive(g.get("max_width"), "'max_width'");
    double depth = 0;
    bool has_depth = g.has("depth");
    if (has_depth) depth = non_negative(g.get("depth"), "'depth'");
    double z = 0;
    if (type == "top") {
      if (!has_depth) depth = std::min(kDefaultTopGraspDepth, height / 2);
      if (depth > height)
        fail(g.get("depth"), "top grasp depth " + format(depth) + " m exceeds the height " +
                                 format(height) + " m of " + w);
      z = box.max.z() - depth;
    } else if (g.has("height") && g.has("height_fraction")) {
      fail(g.key_node("height_fraction"), "keys height and height_fraction exclude each other");
    } else if (g.has("height")) {
      z = number(g.get("height"), "'height'");
      if (z < box.min.z() || z > box.max.z())
        fail(g.get("height"), "side grasp height " + format(z) + " m lies outside " + w +
                                  " (z from " + format(box.min.z()) + " to " + format(box.max.z()) +
                                  ")");
    } else {
      const double f = g.has("height_fraction")
                           ? number(g.get("height_fraction"), "'height_fraction'")
                           : kDefaultSideGraspHeightFraction;
      if (f < 0 || f > 1) fail(g.get("height_fraction"), "'height_fraction' must lie in [0, 1]");
      z = box.min.z() + f * height;
    }
    const Vec3 axis(box.center().x(), box.center().y(), z);
    std::size_t made = 0;
    for (int k = 0; k < count; ++k) {
      const double angle = offset + 2 * M_PI * k / count;
      const Vec3 d(std::cos(angle), std::sin(angle), 0);
      Eigen::Matrix3d R;
      if (type == "top")  // x = d, z = down, y = z × x
        R << d.x(), d.y(), 0, d.y(), -d.x(), 0, 0, 0, -1;
      else  // z = d (into the object), x = up, y = z × x
        R << 0, d.y(), d.x(), 0, -d.x(), d.y(), 1, 0, 0;
      const Vec3 y_G = R.col(1), z_G = R.col(2);
      double lo = std::numeric_limits<double>::infinity(), hi = -lo, near = lo;
      for (const Vec3& v : o.mesh_O.vertices()) {
        lo = std::min(lo, v.dot(y_G));
        hi = std::max(hi, v.dot(y_G));
        near = std::min(near, (v - axis).dot(z_G));
      }
      if (max_width && hi - lo > *max_width + kWidthTolerance) continue;
      Grasp grasp;
      grasp.name = prefix + "_" + std::to_string(k);
      grasp.X_OG.linear() = R;
      grasp.X_OG.translation() = axis;
      if (type == "side" && has_depth && near + depth < 0)
        grasp.X_OG.translation() += z_G * (near + depth);
      if (g.has("approach_distance"))
        grasp.approach_distance = non_negative(g.get("approach_distance"), "'approach_distance'");
      add_grasp(o, std::move(grasp), e, w);
      ++made;
    }
    if (made == 0)
      fail(e, "no " + type + " grasp of " + w + " fits 'max_width' " + format(*max_width) +
                  " m (the object is wider in every direction)");
  }

  // ----- cameras and options -----

  void read_cameras(Scene& scene) {
    std::set<std::string> seen;
    for (std::size_t i = 0; i < cameras_.size(); ++i) {
      const std::string what = "cameras[" + std::to_string(i) + "]";
      const MapReader m(cameras_[i], what, {"name", "eye", "target", "up", "fov"});
      CameraPreset c;
      const Located name = m.require("name");
      c.name = string_value(name, "the camera name");
      if (!seen.insert(c.name).second) fail(name, "duplicate camera " + in_quotes(c.name));
      c.eye_W = vec3(m.require("eye"), "'eye'");
      c.target_W = vec3(m.require("target"), "'target'");
      if ((c.eye_W - c.target_W).norm() < 1e-9)
        fail(m.get("target"), "camera eye and target coincide");
      if (m.has("up")) c.up_W = vec3(m.get("up"), "'up'");
      if (c.up_W.cross(c.target_W - c.eye_W).norm() < 1e-9)
        fail(m.has("up") ? m.get("up") : m.node(), "camera 'up' is parallel to its view direction");
      c.fov_y_deg = kDefaultCameraFovDeg;
      if (m.has("fov")) {
        c.fov_y_deg = number(m.get("fov"), "'fov' [deg]");
        if (!(c.fov_y_deg > 0 && c.fov_y_deg < 180))
          fail(m.get("fov"), "'fov' must lie in (0, 180) degrees");
      }
      scene.cameras.push_back(std::move(c));
    }
  }

  void read_options(Scene& scene) {
    if (auto it = option_keys_.find("safety_distance"); it != option_keys_.end())
      scene.options.safety_distance = non_negative(it->second.second, "'safety_distance'");
    if (auto it = option_keys_.find("default_goal"); it != option_keys_.end()) {
      const Located g = it->second.second;
      scene.options.default_goal = string_value(g, "'default_goal'");
      check_goal(g, scene.options.default_goal);
    }
  }

  /// The goal is PDDL; the loader knows no predicates, but it can check the parentheses and that
  /// every argument names something in the scene, which catches the usual typos early.
  void check_goal(const Located& at, const std::string& goal) {
    int depth = 0;
    bool head = false;
    std::size_t i = 0;
    while (i < goal.size()) {
      const char c = goal[i];
      if (std::isspace(static_cast<unsigned char>(c))) {
        ++i;
      } else if (c == '(') {
        ++depth;
        head = true;
        ++i;
      } else if (c == ')') {
        if (--depth < 0) fail(at, "'default_goal' has an unmatched ')'");
        ++i;
      } else {
        std::size_t j = i;
        while (j < goal.size() && !std::isspace(static_cast<unsigned char>(goal[j])) &&
               goal[j] != '(' && goal[j] != ')')
          ++j;
        const std::string atom = goal.substr(i, j - i);
        const bool variable_or_number = atom[0] == '?' || atom[0] == ':' ||
                                        std::isdigit(static_cast<unsigned char>(atom[0])) ||
                                        atom[0] == '-' || atom[0] == '.';
        if (!head && !variable_or_number && !names_.count(lower(atom)))
          fail(at, "'default_goal' mentions " + in_quotes(atom) +
                       ", which is no object or place of the scene");
        head = false;
        i = j;
      }
    }
    if (depth != 0) fail(at, "'default_goal' has an unmatched '('");
    if (goal.find('(') == std::string::npos) fail(at, "'default_goal' must be a PDDL formula");
  }

  // ----- assembly -----

  Scene build() {
    // Evaluate every parameter once, so a broken but unused one is still reported.
    try {
      expressions_.evaluate_all();
    } catch (const ExpressionError& e) {
      throw ParseError(e.where(), e.what());
    }
    Scene scene;
    const Document& main = *documents_.front();
    scene.source_path = main.file;
    scene.name =
        name_.defined() ? string_value(name_, "'name'") : fs::path(main.file).stem().string();
    read_robot(scene);
    read_statics(scene);
    read_places(scene);
    read_movables(scene);
    read_cameras(scene);
    read_options(scene);
    return scene;
  }

  std::vector<std::unique_ptr<Document>> documents_;  // the file asked for first, then its bases
  Located name_{YAML::Node(YAML::NodeType::Undefined),
                nullptr};  // undefined unless a file names it
  ExpressionTable expressions_;
  std::map<std::string, const Document*> params_doc_;
  std::map<std::string, std::pair<Located, Located>> robot_keys_, option_keys_;
  std::map<std::string, Located> grasp_sets_;
  std::vector<Located> statics_, movables_, places_, cameras_;
  std::map<std::string, Located> names_;  // lower-case name → where it was defined
  std::map<std::tuple<std::string, double, double, double>, TriangleMesh> mesh_cache_;
};

}  // namespace

Scene load_scene(const std::string& path) {
  return SceneReader().load_file(path);
}

Scene load_scene_from_string(const std::string& yaml, const std::string& source,
                             const std::string& base_dir) {
  return SceneReader().load_string(yaml, source, base_dir.empty() ? "." : base_dir);
}

}  // namespace attache
