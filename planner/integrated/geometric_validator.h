#pragma once
// Independent geometric validation of a manipulation plan: every trajectory is sampled densely
// and checked with the FCL reference engine (proximity/, EngineKind::Fcl — not the distance
// engine the planner certified its edges with) against the world as the previous steps left it.
//
// Rules, per sample (the motion planner's contract, planner/motion/motion_planner.h):
//  * every robot–environment and robot self pair keeps the safety distance (less kTolerance);
//  * the gripper may come closer to the object it grasps or has just released, but not touch it;
//  * a held object may touch its support only within kContactZone of where it was lifted from or
//    is placed; everywhere else it keeps the safety distance too.

#include <memory>
#include <string>
#include <vector>

#include "core/scene.h"
#include "planner/integrated/plan_geometry.h"
#include "planner/modules/domain_encoding.h"

namespace attache::proximity {
class DistanceEngine;
}

namespace attache::integrated {

struct GeometricValidation {
  bool valid = true;
  int failed_step = -1;        ///< 0-based; -1 if none
  std::string reason;          ///< "step 3 (put-down ...) t=1.23 s: link_4 and table2 ..."
  double min_clearance = 1e9;  ///< smallest distance of a pair held to the safety distance [m]
  long samples = 0;
  long pair_distances = 0;
  double seconds = 0;
};

class GeometricValidator {
 public:
  /// Largest joint change between two samples [rad].
  static constexpr double kMaxJointStep = 0.005;
  /// Slack on the safety distance for sampling and engine differences [m].
  static constexpr double kTolerance = 1e-3;
  /// Held object vs. support: contact allowed this close to the lift-off or placing pose [m].
  static constexpr double kContactZone = 0.08;
  /// Pairs up to this much beyond the safety distance are measured (for min_clearance) [m].
  static constexpr double kClearanceRange = 0.005;

  /// `scene` (its safety distance is the one the plan was made with) must outlive the validator.
  GeometricValidator(std::shared_ptr<const Scene> scene);
  ~GeometricValidator();

  GeometricValidation validate(const PlanGeometry& plan) const;

 private:
  std::shared_ptr<const Scene> scene_;
  manipulation::DomainEncoding encoding_;
  std::unique_ptr<proximity::DistanceEngine> engine_;
  std::vector<int> gripper_links_;
};

}  // namespace attache::integrated
