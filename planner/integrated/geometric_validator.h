#pragma once
// Independent geometric validation of a manipulation plan: every trajectory is checked densely
// with FCL (proximity::FclMeshModel, OBBRSS hierarchies — not the distance engine the planner
// certified its edges with) against the world as the previous steps left it.
//
// Rules, per configuration (the motion planner's contract, planner/motion/motion_planner.h):
//  * every robot–environment and robot self pair keeps the safety distance (less kTolerance);
//  * the gripper may come closer to the object it grasps or has just released, but not touch it;
//  * a held object may touch its support only within kContactZone of where it was lifted from or
//    is placed; everywhere else it keeps the safety distance too.
// Pairs are those of proximity::PairSet::Robot: links with geometry against statics and the
// movables not held, the held object against those, non-adjacent link pairs, and the held object
// against the links that do not grip it.
//
// Sampling: configurations are checked at most kMaxPointStep of point motion apart (the motion
// bound λ of planner/motion/motion_bounds.h for each pair's relative motion). A pair is measured
// again only when the motion since its last measurement could have used up its margin: a pair
// at distance d with limit L cannot get closer than L while its relative motion stays below
// d − L (its world AABB distance gives such a d without FCL; FCL measures up to kMeasureRange
// beyond the limit). So the check is never coarser than 1 mm steps; it only leaves out
// measurements that could not fail.

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/scene.h"
#include "planner/integrated/plan_geometry.h"
#include "planner/modules/domain_encoding.h"

namespace attache::proximity {
class FclMeshModel;
}

namespace attache::integrated {

struct GeometricValidation {
  bool valid = true;
  int failed_step = -1;  ///< 0-based; -1 if none
  std::string reason;    ///< "step 3 (put-down ...) t=1.23 s: link_4 and table2 ..."
  /// Smallest measured distance of a pair held to the safety distance [m]; exact below
  /// clearance_range_end, while a value at or above it (1e9 when no pair came that close) means
  /// "at least clearance_range_end".
  double min_clearance = 1e9;
  /// Where min_clearance stops being exact: every pair measured farther than this counted only
  /// as "beyond" (safety − kTolerance + kMeasureRange) [m].
  double clearance_range_end = 0;
  long samples = 0;          ///< configurations visited (some pair measured at each)
  long dense_samples = 0;    ///< configurations plain 1 mm sampling would have checked
  long pair_distances = 0;   ///< FCL distance queries
  long pair_aabb_skips = 0;  ///< pair measurements settled by their AABBs
  /// The caller's cancel flag went up before the check finished (valid is then false: an
  /// unfinished check proves nothing).
  bool cancelled = false;
  double seconds = 0;
};

class GeometricValidator {
 public:
  /// Largest motion of any point of a checked pair between two samples [m].
  static constexpr double kMaxPointStep = 1e-3;
  /// FCL measures a pair exactly up to this much beyond its limit; farther pairs count as this
  /// far (a certified lower bound) [m]. Small on purpose: FCL's cost grows with the cutoff it
  /// is seeded with (every bounding-volume pair closer than it is opened), and a pair whose
  /// margin runs out is cheaper to measure again than to measure far. 5 mm instead of 5 cm:
  /// 4–6x less CPU for the same plans (class1-01 0.155 → 0.026 s, class3-02 0.60 → 0.10 s;
  /// docs/benchmarks.md), at more but much cheaper queries.
  static constexpr double kMeasureRange = 0.005;
  /// Slack on the safety distance for sampling and engine differences [m].
  static constexpr double kTolerance = 1e-3;
  /// Held object vs. support: contact allowed this close to the lift-off or placing pose [m].
  static constexpr double kContactZone = 0.08;

  /// `scene` (its safety distance is the one the plan was made with) must outlive the validator.
  /// A body's FCL hierarchy is built the first time one of its pairs comes close enough to be
  /// measured (once, thread-safe): most plans never come near most of a scene's meshes, and
  /// building all of them was a third of a dexterity plan's validation.
  explicit GeometricValidator(std::shared_ptr<const Scene> scene);
  ~GeometricValidator();

  /// Thread-safe (const; scratch is local). `cancel` (may be null) is polled at every sample, so
  /// a cancel takes effect within one configuration's FCL queries.
  GeometricValidation validate(const PlanGeometry& plan,
                               const std::atomic<bool>* cancel = nullptr) const;

 private:
  enum class BodyKind { Link, Static, Movable };
  struct Body {
    std::string name;
    BodyKind kind = BodyKind::Static;
    int index = -1;  ///< into RobotModel::links(), Scene::statics or Scene::movables
    Aabb box_local;
    const TriangleMesh* mesh = nullptr;  ///< the scene's (or the robot's) collision mesh
  };
  /// A body's FCL hierarchy, built on first use.
  struct LazyModel {
    std::once_flag built;
    std::unique_ptr<proximity::FclMeshModel> model;
  };
  const proximity::FclMeshModel& model(int body) const;
  /// The pairs checked while `held` (movable index, -1: none) is attached: robot side first.
  std::vector<std::pair<int, int>> pairs(int held) const;

  std::shared_ptr<const Scene> scene_;
  manipulation::DomainEncoding encoding_;
  std::vector<Body> bodies_;
  std::unique_ptr<LazyModel[]> models_;  ///< per body (once_flag is not movable)
  std::vector<int> movable_body_;        ///< per movable: body index or -1
  std::vector<bool> grips_attached_;     ///< per body: a link the held object may touch
  std::vector<int> gripper_links_;
};

}  // namespace attache::integrated
