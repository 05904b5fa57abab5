#pragma once
// The static-certifier set-up several motion tests share: a world's model of a scene's static
// pairs that move (moving_pairs(static_pairs(scene), bounds)) at the scene's initial geometry,
// and an EdgeCertifier on that model. Test code only.

#include <memory>

#include "core/scene.h"
#include "planner/motion/clearance_model.h"
#include "planner/motion/edge_certifier.h"
#include "planner/motion/motion_bounds.h"
#include "planner/motion/proximity_clearance_world.h"

namespace attache::motion::testing {

/// The model and its certifier. Borrows scene, bounds and world: they must outlive it. Neither
/// copyable nor movable (the certifier refers to the model).
class StaticCertifier {
 public:
  StaticCertifier(const Scene& scene, const MotionBounds& bounds, const ClearanceWorld& world,
                  double safety_distance);
  StaticCertifier(const StaticCertifier&) = delete;
  StaticCertifier& operator=(const StaticCertifier&) = delete;

  const ClearanceModel& model() const { return *model_; }
  const EdgeCertifier& certifier() const { return certifier_; }

 private:
  std::unique_ptr<ClearanceModel> model_;  // declared before certifier_, which refers to it
  EdgeCertifier certifier_;
};

/// A scene with everything the certifier borrows: its MotionBounds, our ProximityClearanceWorld
/// and a StaticCertifier at the scene's safety distance. The members are declared (so built) in
/// the order they borrow from each other and destroyed in reverse; not copyable nor movable.
struct StaticCertifierScene {
  explicit StaticCertifierScene(Scene loaded);
  StaticCertifierScene(const StaticCertifierScene&) = delete;
  StaticCertifierScene& operator=(const StaticCertifierScene&) = delete;

  const Scene scene;
  const MotionBounds bounds;
  const ProximityClearanceWorld world;
  const StaticCertifier static_certifier;
};

}  // namespace attache::motion::testing
