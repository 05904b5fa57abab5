#include "planner/modules/domain_encoding.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cctype>
#include <map>

#include "core/error.h"

namespace attache::manipulation {
namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

int find_name(const std::vector<std::string>& names, const std::string& name) {
  const std::string key = lower(name);
  const auto it = std::find(names.begin(), names.end(), key);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

[[noreturn]] void bad_scene(const Scene& scene, const std::string& message) {
  const std::string file = scene.source_path.empty() ? scene.name : scene.source_path;
  throw Error(ExitCode::DataError, file + ": error: " + message);
}

}  // namespace

bool is_pddl_name(const std::string& name) {
  if (name.empty() || !std::isalpha(static_cast<unsigned char>(name[0]))) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
}

DomainEncoding::DomainEncoding(const Scene& scene) {
  dof_ = scene.robot ? scene.robot->dof() : static_cast<int>(scene.q_initial.size());
  // Every PDDL object shares one namespace; remember who claimed a name for the message.
  std::map<std::string, std::string> claimed;
  auto claim = [&](const std::string& raw, const std::string& what) {
    if (!is_pddl_name(raw))
      bad_scene(scene, what + " '" + raw +
                           "' is not a PDDL name (use a letter, then letters, digits, '_' or '-')");
    const std::string name = lower(raw);
    const auto [it, fresh] = claimed.emplace(name, what);
    if (!fresh)
      bad_scene(scene, what + " '" + raw + "' has the same PDDL name as " + it->second + " '" +
                           name + "' (PDDL names are case-insensitive and share one namespace)");
    return name;
  };

  for (const MovableObject& m : scene.movables) movables_.push_back(claim(m.name, "movable"));
  for (std::size_t i = 0; i < scene.places.size(); ++i) {
    const Place& p = scene.places[i];
    EncodedPlace e;
    e.name = claim(p.name, "place");
    e.X_WP = p.X_WP;
    for (std::size_t s = 0; s < scene.statics.size(); ++s)
      if (scene.statics[s].name == p.support) e.support = static_cast<int>(s);
    e.scene_place = static_cast<int>(i);
    places_.push_back(e);
  }
  for (std::size_t m = 0; m < scene.movables.size(); ++m) {
    const MovableObject& o = scene.movables[m];
    int place = -1;
    if (!o.initial_place.empty()) place = find_place(o.initial_place);
    if (place < 0) {
      EncodedPlace e;
      e.name = claim(o.name + "_start", "implicit start place of '" + o.name + "'");
      e.X_WP = o.X_WO;
      places_.push_back(e);
      place = static_cast<int>(places_.size()) - 1;
    }
    initial_place_.push_back(place);
  }
  grasp_ids_.resize(scene.movables.size());
  for (std::size_t m = 0; m < scene.movables.size(); ++m) {
    for (const Grasp& g : scene.movables[m].grasps) {
      int id = find_grasp(g.name);
      if (id < 0) {
        grasps_.push_back(claim(g.name, "grasp"));
        id = static_cast<int>(grasps_.size()) - 1;
      }
      grasp_ids_[m].push_back(id);
    }
  }
}

int DomainEncoding::find_movable(const std::string& name) const {
  return find_name(movables_, name);
}

int DomainEncoding::find_place(const std::string& name) const {
  const std::string key = lower(name);
  for (std::size_t i = 0; i < places_.size(); ++i)
    if (places_[i].name == key) return static_cast<int>(i);
  return -1;
}

int DomainEncoding::find_grasp(const std::string& name) const {
  return find_name(grasps_, name);
}

int DomainEncoding::grasp_of(int m, int grasp_id) const {
  const std::vector<int>& ids = grasp_ids_[m];
  const auto it = std::find(ids.begin(), ids.end(), grasp_id);
  return it == ids.end() ? -1 : static_cast<int>(it - ids.begin());
}

std::vector<std::string> DomainEncoding::arm_fluents() const {
  std::vector<std::string> names;
  for (int i = 0; i < dof_; ++i) names.push_back("q" + std::to_string(i));
  return names;
}

std::string pose_fluent(int k) {
  return "p" + std::to_string(k);
}

std::array<double, kPoseFluents> encode_pose(const Isometry3& X) {
  std::array<double, kPoseFluents> v{};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) v[4 * r + c] = X.linear()(r, c);
    v[4 * r + 3] = X.translation()(r);
  }
  return v;
}

Isometry3 decode_pose(const double* v) {
  Eigen::Matrix3d R;
  Vec3 t;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) R(r, c) = v[4 * r + c];
    t(r) = v[4 * r + 3];
  }
  Isometry3 X = Isometry3::Identity();
  // Nearest rotation in the Frobenius norm: U Vᵀ of the SVD (with the sign fixed to det +1).
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d U = svd.matrixU();
  if ((U * svd.matrixV().transpose()).determinant() < 0) U.col(2) = -U.col(2);
  X.linear() = U * svd.matrixV().transpose();
  X.translation() = t;
  return X;
}

}  // namespace attache::manipulation
