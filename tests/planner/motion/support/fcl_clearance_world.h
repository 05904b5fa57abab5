#pragma once
// Reference ClearanceWorld on FCL 0.7 (OBBRSS bounding-volume hierarchies), written independently
// of our distance engine and of the planner's proximity adapter: the referee for certified edges
// and the collision checker of the OMPL baselines. Test/benchmark code only; FCL headers stay in
// the .cpp.

#include <memory>

#include "core/scene.h"
#include "planner/motion/clearance_model.h"

namespace attache::motion::testing {

/// Distances are FCL's exact mesh–mesh distance (closest triangle pair), reduced by kSlack so
/// they stay lower bounds despite rounding, and 0 when a closed mesh contains the other (FCL's
/// surface distance does not see containment; we add a ray-parity test). Immutable and
/// thread-safe; the scene must outlive it.
class FclClearanceWorld : public ClearanceWorld {
 public:
  static constexpr double kSlack = 1e-7;  ///< [m]

  explicit FclClearanceWorld(const Scene& scene);
  ~FclClearanceWorld() override;

  std::unique_ptr<ClearanceModel> make_model(std::vector<BodyPair> pairs,
                                             const GeometryState& state) const override;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace attache::motion::testing
