#pragma once
// Occupancy of places, decided geometrically and much cheaper than a motion query: would the held
// object, put at a place, come closer than the safety distance to another movable where that one
// stands now? Then no put-down there can succeed, and the module refuses it without motion
// planning — that is how a class II blocker is discovered through the geometric module, in
// microseconds instead of a failed motion query.
//
// The answer is certified the way the motion planner certifies: a distance lower bound of the
// clearance world (planner/motion/clearance_model.h), so "blocked" means the true distance is
// below the safety distance, never a bounding-box guess.

#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/scene.h"
#include "planner/motion/clearance_model.h"

namespace attache::manipulation {

struct KnowledgeStats {
  long occupancy_checks = 0;  ///< held object at a place vs. one other movable
  double seconds = 0;
};

/// Not thread-safe (keeps per-call scratch and a cache); one per session.
class GeometricKnowledge {
 public:
  /// The world (and the scene it was made for) must outlive this.
  GeometricKnowledge(std::shared_ptr<const Scene> scene,
                     std::shared_ptr<const motion::ClearanceWorld> world);
  ~GeometricKnowledge();

  /// True iff movable `held`, standing at X_WO, is closer than the safety distance to movable
  /// `other` at X_WK (certified: a lower bound below the safety distance less the bound's
  /// tolerance). Results are cached by the exact poses.
  bool blocks(int held, const Isometry3& X_WO, int other, const Isometry3& X_WK);

  const KnowledgeStats& stats() const { return stats_; }

 private:
  std::shared_ptr<const Scene> scene_;
  std::shared_ptr<const motion::ClearanceWorld> world_;
  std::unordered_map<std::string, bool> blocks_cache_;
  KnowledgeStats stats_;
};

}  // namespace attache::manipulation
