#include "core/robot_model.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <numeric>
#include <sstream>

#include "core/error.h"
#include "core/mesh_io.h"
#include "core/primitives.h"

namespace attache {

namespace {

namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979323846;
/// Tessellation of URDF primitive collision elements: fine enough that the facetting error of a
/// 5 cm radius (r * (1 - cos(pi / n))) stays below 0.5 mm, coarse enough for fast proximity.
constexpr int kCylinderSegments = 24;
constexpr int kSphereSegments = 16;
constexpr int kSphereRings = 10;
/// Continuous joints get one full turn each way so samplers and IK have a finite range.
constexpr double kContinuousLimit = kPi;
constexpr const char* kDefaultToolLink = "tool0";

/// Records urdfdom's error messages (it reports through console_bridge, not exceptions).
/// console_bridge's handler is process-global, so parsing is serialised by a mutex.
class ErrorCapture : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
      if (!errors_.empty()) errors_ += "; ";
      errors_ += text;
    }
  }
  const std::string& errors() const { return errors_; }

 private:
  std::string errors_;
};

std::mutex& urdf_parse_mutex() {
  static std::mutex m;
  return m;
}

Isometry3 to_isometry(const urdf::Pose& p) {
  Isometry3 X = Isometry3::Identity();
  X.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  X.translation() = Vec3(p.position.x, p.position.y, p.position.z);
  return X;
}

/// Line numbers of the URDF's elements, so semantic errors can point into the file.
class XmlIndex {
 public:
  explicit XmlIndex(const TiXmlElement* robot) : robot_(robot) {
    int order = 0;
    for (const TiXmlElement* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
      const char* name = e->Attribute("name");
      if (name == nullptr) continue;
      const std::string tag = e->ValueStr();
      elements_[{tag, name}] = e;
      if (tag == "joint") joint_order_[name] = order++;
    }
  }

  const TiXmlElement* find(const std::string& tag, const std::string& name) const {
    auto it = elements_.find({tag, name});
    return it == elements_.end() ? nullptr : it->second;
  }
  int row(const std::string& tag, const std::string& name) const {
    const TiXmlElement* e = find(tag, name);
    return e ? e->Row() : 0;
  }
  /// Row of <link name=link><element>[index]<geometry><mesh> (element: "collision" or
  /// "visual"), else the closest ancestor's.
  int geometry_row(const std::string& link, const char* element, std::size_t index) const {
    const TiXmlElement* e = find("link", link);
    if (e == nullptr) return 0;
    const TiXmlElement* c = e->FirstChildElement(element);
    for (std::size_t i = 0; c && i < index; ++i) c = c->NextSiblingElement(element);
    if (c == nullptr) return e->Row();
    const TiXmlElement* g = c->FirstChildElement("geometry");
    if (g == nullptr) return c->Row();
    const TiXmlElement* shape = g->FirstChildElement();
    return shape ? shape->Row() : g->Row();
  }
  /// File position of a joint, for deterministic child order (urdfdom sorts by name).
  int joint_order(const std::string& name) const {
    auto it = joint_order_.find(name);
    return it == joint_order_.end() ? std::numeric_limits<int>::max() : it->second;
  }
  /// Best guess at the element a urdfdom message is about: the first "[name]" it mentions.
  int row_for_message(const std::string& message) const {
    std::size_t open = message.find('[');
    while (open != std::string::npos) {
      const std::size_t close = message.find(']', open);
      if (close == std::string::npos) break;
      const std::string name = message.substr(open + 1, close - open - 1);
      for (const char* tag : {"joint", "link", "material"})
        if (const int r = row(tag, name)) return r;
      open = message.find('[', close);
    }
    return robot_->Row();
  }

 private:
  const TiXmlElement* robot_;
  std::map<std::pair<std::string, std::string>, const TiXmlElement*> elements_;
  std::map<std::string, int> joint_order_;
};

}  // namespace

/// Turns a parsed urdfdom model into a RobotModel (kept out of the header with urdfdom itself).
class RobotModelBuilder {
 public:
  RobotModelBuilder(const urdf::ModelInterface& urdf, const XmlIndex& xml, std::string base_dir,
                    std::string source)
      : urdf_(urdf), xml_(xml), base_dir_(std::move(base_dir)), source_(std::move(source)) {}

  std::shared_ptr<RobotModel> build(const std::string& tool_link) {
    auto model = std::make_shared<RobotModel>();
    model->name_ = urdf_.getName();
    const urdf::LinkConstSharedPtr root = urdf_.getRoot();
    if (!root) throw error(xml_.row_for_message(""), "robot has no root link");
    add_link(*model, *root, -1);
    order_configuration(*model);
    finish_limits(*model);
    compute_adjacency(*model);
    model->tool_link_ = choose_tool(*model, tool_link);
    return model;
  }

 private:
  ParseError error(int line, const std::string& message) const {
    return ParseError(SourceLocation{source_, line, 0}, message);
  }

  void add_link(RobotModel& model, const urdf::Link& ulink, int parent_joint) {
    Link link;
    link.name = ulink.name;
    link.parent_joint = parent_joint;
    link.collision_L = collision_mesh(ulink);
    link.visual_L = visual_mesh(ulink);
    if (ulink.visual && ulink.visual->material) {
      const urdf::Material& m = *ulink.visual->material;
      const urdf::Color& c = m.color;
      // A textured material without <color> leaves urdfdom's default black: keep our grey.
      const bool default_color = c.r == 0 && c.g == 0 && c.b == 0 && c.a == 1;
      if (m.texture_filename.empty() || !default_color) link.rgba = {c.r, c.g, c.b, c.a};
    }
    const int link_index = static_cast<int>(model.links_.size());
    model.links_.push_back(std::move(link));

    std::vector<urdf::JointSharedPtr> children = ulink.child_joints;
    std::stable_sort(children.begin(), children.end(), [this](const auto& a, const auto& b) {
      return xml_.joint_order(a->name) < xml_.joint_order(b->name);
    });
    for (const urdf::JointSharedPtr& ujoint : children) {
      const int joint_index = add_joint(model, *ujoint, link_index);
      const urdf::LinkConstSharedPtr child = urdf_.getLink(ujoint->child_link_name);
      if (!child)
        throw error(
            xml_.row("joint", ujoint->name),
            "joint '" + ujoint->name + "': unknown child link '" + ujoint->child_link_name + "'");
      model.joints_[joint_index].child_link = static_cast<int>(model.links_.size());
      add_link(model, *child, joint_index);
    }
  }

  int add_joint(RobotModel& model, const urdf::Joint& ujoint, int parent_link) {
    const int line = xml_.row("joint", ujoint.name);
    Joint joint;
    joint.name = ujoint.name;
    joint.parent_link = parent_link;
    joint.X_PJ = to_isometry(ujoint.parent_to_joint_origin_transform);
    switch (ujoint.type) {
      case urdf::Joint::FIXED:
        joint.type = JointType::Fixed;
        break;
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS:
        joint.type = JointType::Revolute;
        break;
      case urdf::Joint::PRISMATIC:
        joint.type = JointType::Prismatic;
        break;
      default:
        throw error(line, "joint '" + ujoint.name +
                              "': unsupported joint type (only revolute, continuous, prismatic "
                              "and fixed are supported)");
    }
    if (joint.type != JointType::Fixed) {
      const Vec3 axis(ujoint.axis.x, ujoint.axis.y, ujoint.axis.z);
      if (!(axis.norm() > 1e-12)) throw error(line, "joint '" + ujoint.name + "': zero axis");
      joint.axis_J = axis.normalized();
      if (ujoint.type == urdf::Joint::CONTINUOUS) {
        joint.lower = -kContinuousLimit;
        joint.upper = kContinuousLimit;
      } else {
        if (!ujoint.limits)
          throw error(line, "joint '" + ujoint.name + "': missing <limit> for a " +
                                (joint.type == JointType::Prismatic ? "prismatic" : "revolute") +
                                " joint");
        joint.lower = ujoint.limits->lower;
        joint.upper = ujoint.limits->upper;
        if (!(joint.lower <= joint.upper) || !std::isfinite(joint.lower) ||
            !std::isfinite(joint.upper))
          throw error(line, "joint '" + ujoint.name + "': invalid limits [" +
                                std::to_string(joint.lower) + ", " + std::to_string(joint.upper) +
                                "]");
      }
      if (ujoint.limits) {
        if (ujoint.limits->velocity < 0)
          throw error(line, "joint '" + ujoint.name + "': negative velocity limit");
        joint.velocity_limit = ujoint.limits->velocity;
      }
      joint.q_index =
          static_cast<int>(model.q_joints_.size());  // renumbered by order_configuration()
      model.q_joints_.push_back(static_cast<int>(model.joints_.size()));
    }
    model.joints_.push_back(std::move(joint));
    return static_cast<int>(model.joints_.size()) - 1;
  }

  TriangleMesh collision_mesh(const urdf::Link& ulink) {
    return merged_mesh(ulink.collision_array, ulink.name, kCollision);
  }

  // A broken visual is reported like a broken collision element, although planning never uses
  // it: a view that silently showed the collision mesh instead would be a wrong answer too.
  TriangleMesh visual_mesh(const urdf::Link& ulink) {
    return merged_mesh(ulink.visual_array, ulink.name, kVisual);
  }

  /// The geometry of urdf::Collision or urdf::Visual elements, each at its origin, in one mesh.
  template <class Element>
  TriangleMesh merged_mesh(const std::vector<std::shared_ptr<Element>>& elements,
                           const std::string& link, const char* element) {
    TriangleMesh merged;
    for (std::size_t i = 0; i < elements.size(); ++i) {
      const Element& e = *elements[i];
      if (!e.geometry) continue;
      merged.append(geometry_mesh(*e.geometry, link, element, i), to_isometry(e.origin));
    }
    return merged;
  }

  static constexpr const char* kCollision = "collision";
  static constexpr const char* kVisual = "visual";

  TriangleMesh geometry_mesh(const urdf::Geometry& g, const std::string& link, const char* element,
                             std::size_t index) {
    const int line = xml_.geometry_row(link, element, index);
    switch (g.type) {
      case urdf::Geometry::BOX: {
        const auto& box = static_cast<const urdf::Box&>(g);
        return make_box(Vec3(box.dim.x, box.dim.y, box.dim.z));
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cyl = static_cast<const urdf::Cylinder&>(g);
        if (!(cyl.radius > 0) || !(cyl.length >= 0))
          throw error(line, "link '" + link + "': cylinder needs radius > 0 and length >= 0");
        return make_cylinder(cyl.radius, cyl.length, kCylinderSegments);
      }
      case urdf::Geometry::SPHERE: {
        const auto& sphere = static_cast<const urdf::Sphere&>(g);
        if (!(sphere.radius > 0)) throw error(line, "link '" + link + "': sphere needs radius > 0");
        return make_sphere(sphere.radius, kSphereSegments, kSphereRings);
      }
      case urdf::Geometry::MESH: {
        const auto& mesh = static_cast<const urdf::Mesh&>(g);
        const Vec3 scale(mesh.scale.x, mesh.scale.y, mesh.scale.z);
        const std::string path = resolve(mesh.filename);
        if (path.empty())
          throw error(line, "link '" + link + "': mesh file '" + mesh.filename + "' not found");
        const std::string key = path + "|" + std::to_string(scale.x()) + "," +
                                std::to_string(scale.y()) + "," + std::to_string(scale.z());
        auto cached = mesh_cache_.find(key);
        if (cached != mesh_cache_.end()) return cached->second;
        try {
          return mesh_cache_[key] = load_mesh(path, scale);
        } catch (const Error& e) {
          throw error(line, "link '" + link + "': " + e.what());
        }
      }
    }
    throw error(line, "link '" + link + "': unsupported " + element + " geometry");
  }

  /// Resolves a URDF mesh reference to an existing file, or "" if there is none.
  std::string resolve(const std::string& filename) const {
    std::vector<fs::path> candidates;
    const fs::path base = base_dir_.empty() ? fs::current_path() : fs::path(base_dir_);
    const std::string file_prefix = "file://", package_prefix = "package://";
    if (filename.rfind(file_prefix, 0) == 0) {
      const fs::path p = filename.substr(file_prefix.size());
      candidates.push_back(p.is_absolute() ? p : base / p);
    } else if (filename.rfind(package_prefix, 0) == 0) {
      // package://pkg/rest: we have no ROS package index, so look for `rest` beside the URDF and
      // for a folder named `pkg` in the URDF's folder or any of its ancestors.
      const std::string rest = filename.substr(package_prefix.size());
      const std::size_t slash = rest.find('/');
      const std::string package = rest.substr(0, slash);
      const std::string inner = slash == std::string::npos ? "" : rest.substr(slash + 1);
      candidates.push_back(base / inner);
      for (fs::path dir = fs::absolute(base); !dir.empty(); dir = dir.parent_path()) {
        if (dir.filename() == package) candidates.push_back(dir / inner);
        candidates.push_back(dir / package / inner);
        if (dir == dir.parent_path()) break;
      }
    } else {
      const fs::path p = filename;
      candidates.push_back(p.is_absolute() ? p : base / p);
    }
    std::error_code ec;
    for (const fs::path& c : candidates)
      if (fs::is_regular_file(c, ec)) return c.lexically_normal().string();
    return "";
  }

  /// q follows the file's joint order (what a user reads in the URDF), not the tree order.
  void order_configuration(RobotModel& model) const {
    std::stable_sort(model.q_joints_.begin(), model.q_joints_.end(), [&](int a, int b) {
      return xml_.joint_order(model.joints_[a].name) < xml_.joint_order(model.joints_[b].name);
    });
    for (std::size_t i = 0; i < model.q_joints_.size(); ++i)
      model.joints_[model.q_joints_[i]].q_index = static_cast<int>(i);
  }

  static void finish_limits(RobotModel& model) {
    const int n = model.dof();
    model.lower_.resize(n);
    model.upper_.resize(n);
    model.velocity_.resize(n);
    for (int i = 0; i < n; ++i) {
      const Joint& j = model.joints_[model.q_joints_[i]];
      model.lower_[i] = j.lower;
      model.upper_[i] = j.upper;
      model.velocity_[i] = j.velocity_limit;
    }
  }

  static void compute_adjacency(RobotModel& model) {
    const int n = static_cast<int>(model.links_.size());
    // Rigid groups: union-find over fixed joints.
    std::vector<int> group(n);
    std::iota(group.begin(), group.end(), 0);
    const auto find = [&group](int i) {
      while (group[i] != i) i = group[i] = group[group[i]];
      return i;
    };
    for (const Joint& j : model.joints_)
      if (j.type == JointType::Fixed) group[find(j.child_link)] = find(j.parent_link);
    std::vector<std::pair<int, int>> pairs;
    for (const Joint& j : model.joints_)
      pairs.emplace_back(std::min(j.parent_link, j.child_link),
                         std::max(j.parent_link, j.child_link));
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b)
        if (find(a) == find(b)) pairs.emplace_back(a, b);
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    model.adjacent_pairs_ = std::move(pairs);
  }

  int choose_tool(const RobotModel& model, const std::string& requested) const {
    if (!requested.empty()) {
      const int i = model.link_index(requested);
      if (i < 0)
        throw ParseError(
            SourceLocation{source_},
            "tool link '" + requested + "' is not a link of robot '" + model.name() + "'");
      return i;
    }
    if (const int i = model.link_index(kDefaultToolLink); i >= 0) return i;
    // Deepest link of the longest actuated chain (links are stored parents first).
    int best = 0;
    std::pair<int, int> best_key{-1, -1};
    std::vector<std::pair<int, int>> key(model.links_.size(), {0, 0});
    for (std::size_t l = 1; l < model.links_.size(); ++l) {
      const Joint& j = model.joints_[model.links_[l].parent_joint];
      key[l] = key[j.parent_link];
      key[l].first += j.type != JointType::Fixed;
      key[l].second += 1;
    }
    for (std::size_t l = 0; l < key.size(); ++l)
      if (key[l] > best_key) best_key = key[l], best = static_cast<int>(l);
    return best;
  }

  const urdf::ModelInterface& urdf_;
  const XmlIndex& xml_;
  std::string base_dir_;
  std::string source_;
  std::map<std::string, TriangleMesh> mesh_cache_;
};

std::shared_ptr<const RobotModel> RobotModel::from_urdf_file(const std::string& path,
                                                             const std::string& tool_link) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw FileNotFoundError(path, fs::exists(path, ec) ? "not a regular file" : "no such file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileNotFoundError(path, "permission denied");
  std::ostringstream text;
  text << in.rdbuf();
  const std::string base_dir = fs::absolute(fs::path(path)).parent_path().string();
  return from_urdf_string(text.str(), base_dir, path, tool_link);
}

std::shared_ptr<const RobotModel> RobotModel::from_urdf_string(const std::string& xml,
                                                               const std::string& base_dir,
                                                               const std::string& source,
                                                               const std::string& tool_link) {
  // Parse once ourselves: urdfdom reports malformed XML without a position, tinyxml has it.
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error())
    throw ParseError(SourceLocation{source, doc.ErrorRow(), doc.ErrorCol()},
                     std::string("malformed XML: ") + doc.ErrorDesc());
  const TiXmlElement* robot = doc.RootElement();
  if (robot == nullptr || robot->ValueStr() != "robot")
    throw ParseError(SourceLocation{source, robot ? robot->Row() : 0, robot ? robot->Column() : 0},
                     "expected a <robot> root element");
  const XmlIndex index(robot);

  urdf::ModelInterfaceSharedPtr urdf_model;
  std::string errors;
  {
    std::lock_guard<std::mutex> lock(urdf_parse_mutex());
    ErrorCapture capture;
    console_bridge::useOutputHandler(&capture);
    try {
      urdf_model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      // urdfdom throws from a few value parsers (e.g. bad numbers in "xyz").
      capture.log(e.what(), console_bridge::CONSOLE_BRIDGE_LOG_ERROR, nullptr, 0);
    }
    console_bridge::restorePreviousOutputHandler();
    errors = capture.errors();
  }
  // urdfdom logs some errors yet still returns a model (e.g. it drops a <collision> whose origin
  // does not parse), so any logged error rejects the file rather than silently losing geometry.
  if (!urdf_model || !errors.empty())
    throw ParseError(SourceLocation{source, index.row_for_message(errors), 0},
                     "invalid URDF" + (errors.empty() ? std::string() : ": " + errors));
  RobotModelBuilder builder(*urdf_model, index, base_dir, source);
  return builder.build(tool_link);
}

int RobotModel::link_index(const std::string& name) const {
  for (std::size_t i = 0; i < links_.size(); ++i)
    if (links_[i].name == name) return static_cast<int>(i);
  return -1;
}

bool RobotModel::within_limits(const Eigen::VectorXd& q, double tolerance) const {
  if (q.size() != dof()) return false;
  return ((q.array() >= lower_.array() - tolerance) && (q.array() <= upper_.array() + tolerance))
      .all();
}

bool RobotModel::adjacent(int a, int b) const {
  const std::pair<int, int> key(std::min(a, b), std::max(a, b));
  return std::binary_search(adjacent_pairs_.begin(), adjacent_pairs_.end(), key);
}

std::size_t RobotModel::total_triangles() const {
  std::size_t n = 0;
  for (const Link& l : links_) n += l.collision_L.num_triangles();
  return n;
}

}  // namespace attache
