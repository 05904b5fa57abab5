#pragma once
// Re-use of a checker's trajectory in another state (docs/integration.md, "Trajectory re-use").
// A pick-up or put-down planned in one state is still valid in a state that differs only in where
// *other* movables stand (same arm start, same target pose, same held object and grasp), if the
// path keeps the safety distance to those movables at their new poses: everything else the path
// was certified against (statics, self pairs, the target with its finger exemptions, the held
// object against the statics and supports) is the same geometry. So only the pairs of the robot
// (and of the held object, up to the release) with the moved movables are certified again, with
// the motion planner's certified straight-segment test (motion::EdgeCertifier) — far cheaper than
// planning the motion again (dexterity-10: the same side_0 pick of a rear cube from two states
// that differ in the front cube's pose, ~0.3 s of CPU each).

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "core/scene.h"
#include "planner/motion/clearance_model.h"
#include "planner/motion/motion_types.h"
#include "planner/motion/plan_control.h"

namespace attache::manipulation {

/// Immutable after construction (the shared scene and the thread-safe ClearanceWorld only), so
/// certify() is const and thread-safe, as the project's const methods are: each call builds its
/// own clearance model, motion bounds and query on the stack and polls `control` on the calling
/// thread.
class PathRecertifier {
 public:
  PathRecertifier(std::shared_ptr<const Scene> scene,
                  std::shared_ptr<const motion::ClearanceWorld> world);

  enum class Outcome {
    Certified,  ///< every segment proven clear: the path may be re-used
    Refused,    ///< a segment is blocked or could not be proven clear
    Stopped     ///< `control` said stop, or `max_configurations` ran out: nothing proven
  };

  /// Certified iff every straight segment of `path` is certified to keep more than the scene's
  /// safety distance between the robot and each movable in `moved` (at its pose in `world.X_WM`),
  /// and — for segments before `release_index` while `world.held` >= 0 — between the held object
  /// (attached with `world.held_grasp`) and each of them. Segments from `release_index` on are
  /// checked with the hand empty (the retreat after a put-down). `release_index` < 0: the whole
  /// path carries what `world` holds. Precondition: `moved` excludes world.held; every index is
  /// a scene movable. `configurations` (if given) receives the evaluations spent.
  /// `control` is polled before each segment (cancellation, wall clock, work budget) and at most
  /// `max_configurations` evaluations are spent in all; either ends the call Stopped, which the
  /// caller must treat as "not re-used", never as a refusal of the call.
  Outcome certify(const std::vector<Eigen::VectorXd>& path, int release_index,
                  const motion::WorldState& world, const std::vector<int>& moved,
                  const motion::PlanControl& control, std::uint64_t max_configurations,
                  std::uint64_t* configurations = nullptr) const;

 private:
  /// Certifies path[begin..end] (segments between consecutive entries) against `pairs`;
  /// `configurations` holds the evaluations spent so far (of max_configurations) and grows.
  Outcome certify_range(const std::vector<Eigen::VectorXd>& path, std::size_t begin,
                        std::size_t end, std::vector<motion::BodyPair> pairs,
                        const motion::GeometryState& geometry, const motion::PlanControl& control,
                        std::uint64_t max_configurations, std::uint64_t& configurations) const;

  std::shared_ptr<const Scene> scene_;
  std::shared_ptr<const motion::ClearanceWorld> world_;
};

}  // namespace attache::manipulation
