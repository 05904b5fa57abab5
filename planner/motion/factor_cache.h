#pragma once
// Registry of dynamic factors keyed by the exact geometry they froze, so verdicts cached on
// roadmap nodes and edges carry over between queries whenever an object stands at bit-for-bit
// the same pose (or is held with the same grasp).

#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/scene.h"
#include "planner/motion/clearance_model.h"
#include "planner/motion/dynamic_factor.h"
#include "planner/motion/motion_bounds.h"

namespace attache::motion {

/// Not thread-safe (owned by one planner, used by one query at a time).
class FactorCache {
 public:
  /// Factors beyond this count are evicted (least recently used first) between queries.
  static constexpr std::size_t kDefaultCapacity = 4096;

  FactorCache(const Scene& scene, const ClearanceWorld& world,
              std::shared_ptr<const MotionBounds> robot_bounds, double clearance_margin,
              std::size_t capacity = kDefaultCapacity);

  /// Starts a query: evicts old factors if over capacity, then marks the new generation.
  void begin_query();

  /// Robot links vs. movable m at X_WM.
  DynamicFactor* movable(int m, const Isometry3& X_WM);
  /// Held object (attachment) vs. statics and non-gripper links.
  DynamicFactor* attached(const Attachment& attachment);
  /// Held object vs. movable m at X_WM.
  DynamicFactor* attached_movable(const Attachment& attachment, int m, const Isometry3& X_WM);

  /// An uncached factor over arbitrary pairs (for motions with exemptions, e.g. the fingers may
  /// touch the grasped object on the final approach).
  std::unique_ptr<DynamicFactor> make(std::vector<BodyPair> pairs, const GeometryState& geometry,
                                      std::shared_ptr<const MotionBounds> bounds) const;

  /// Motion bounds of the robot holding `attachment` (cached per attachment).
  std::shared_ptr<const MotionBounds> bounds_for(const Attachment& attachment);
  std::shared_ptr<const MotionBounds> robot_bounds() const { return robot_bounds_; }

  std::size_t size() const { return factors_.size(); }
  /// Sum of all live factors' cache hits and certifier statistics.
  std::uint64_t total_cache_hits() const;
  std::uint64_t total_pair_queries() const;
  std::uint64_t total_configurations() const;

 private:
  DynamicFactor* get(const std::string& key, std::vector<BodyPair> pairs,
                     const GeometryState& geometry, std::shared_ptr<const MotionBounds> bounds);

  const Scene& scene_;
  const ClearanceWorld& world_;
  std::shared_ptr<const MotionBounds> robot_bounds_;
  double margin_;
  std::size_t capacity_;
  std::uint64_t generation_ = 0;
  std::unordered_map<std::string, std::unique_ptr<DynamicFactor>> factors_;
  std::unordered_map<std::string, std::shared_ptr<const MotionBounds>> bounds_;
  std::uint64_t evicted_hits_ = 0, evicted_queries_ = 0, evicted_configurations_ = 0;
};

}  // namespace attache::motion
