#pragma once
// How a scene appears in the manipulation domain (scenes/domains/manipulation.pddl): the PDDL
// objects a scene contributes, and how geometric state is encoded in numeric fluents.
//
// Both sides of the module boundary use this one definition — the problem generator writes the
// fluents, the module library reads them back through the planner's callbacks — so the encoding
// cannot drift apart.
//
//  * movables → objects of type `movable` (their scene names, lower-cased);
//  * places   → objects of type `place`: the scene's places, then one implicit place
//               `<object>_start` for each movable that starts at an explicit pose rather than on
//               a place (so it can be picked up from there);
//  * grasps   → objects of type `grasp`: the union of the grasp names of all movables; the static
//               fact (graspable o g) says which ones object o has;
//  * (q0)…(q<dof-1>) the arm configuration, (p0 o)…(p11 o) the first three rows of X_WO row-major.

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "core/scene.h"

namespace attache::manipulation {

/// Numeric fluents per object pose: a 3×4 matrix [R | t], row-major.
constexpr int kPoseFluents = 12;

/// A place a movable can stand on, with its PDDL name.
struct EncodedPlace {
  std::string name;  ///< PDDL object name (lower case)
  Isometry3 X_WP = Isometry3::Identity();
  int support = -1;      ///< index into Scene::statics, -1 when it stands on nothing static
  int scene_place = -1;  ///< index into Scene::places, -1 for an implicit start place
};

/// Immutable after construction; thread-safe to read. Indices match the Scene it was made from
/// (movable i of the encoding is Scene::movables[i]).
class DomainEncoding {
 public:
  /// Throws attache::Error (ExitCode::DataError) when scene names are not usable as PDDL objects:
  /// invalid characters, or two objects of the task that would get the same name.
  explicit DomainEncoding(const Scene& scene);

  int dof() const { return dof_; }
  const std::vector<std::string>& movables() const { return movables_; }
  const std::vector<EncodedPlace>& places() const { return places_; }
  const std::vector<std::string>& grasps() const { return grasps_; }
  /// grasp_ids(m)[k]: index into grasps() of Scene::movables[m].grasps[k].
  const std::vector<int>& grasp_ids(int m) const { return grasp_ids_[m]; }
  /// Index into places() the movable starts on (its scene place or its implicit start place).
  int initial_place(int m) const { return initial_place_[m]; }

  /// Look-ups by PDDL name (case-insensitive); -1 if unknown.
  int find_movable(const std::string& name) const;
  int find_place(const std::string& name) const;
  int find_grasp(const std::string& name) const;
  /// Position of grasp `grasp_id` (index into grasps()) in Scene::movables[m].grasps, or -1.
  int grasp_of(int m, int grasp_id) const;

  /// Fluent names in the order the modules request them: q0..q<dof-1>.
  std::vector<std::string> arm_fluents() const;

 private:
  int dof_ = 0;
  std::vector<std::string> movables_;
  std::vector<EncodedPlace> places_;
  std::vector<std::string> grasps_;
  std::vector<std::vector<int>> grasp_ids_;
  std::vector<int> initial_place_;
};

/// PDDL name of pose fluent k (0..11): "p0".."p11".
std::string pose_fluent(int k);

/// The 12 fluent values of a pose.
std::array<double, kPoseFluents> encode_pose(const Isometry3& X);
/// Inverse of encode_pose. The rotation is re-orthonormalised (the nearest rotation), because
/// values that went through text or arithmetic are not exactly orthonormal.
Isometry3 decode_pose(const double* values);

/// True iff `name` is usable as a PDDL object name as written: a letter, then letters, digits,
/// '_' or '-'.
bool is_pddl_name(const std::string& name);

}  // namespace attache::manipulation
