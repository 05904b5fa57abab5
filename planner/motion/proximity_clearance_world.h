#pragma once
// ClearanceWorld on our distance engine (proximity/mesh_distance.h): the planner's production
// geometry backend. Proximity types stay in the .cpp; users see only the ClearanceWorld
// interface.
//
// Per pair, lower_bound(i, want) escalates only as far as `want` needs:
//   1. bounding spheres (the meshes' decomposition roots): |c_A - c_B| - r_A - r_B;
//   2. a bounded engine query "distance >= want?" (early exit either way);
//   3. a certified lower-bound query within kTolerance when (2) says no.
// Our engine measures surface distance; a closed mesh that lies wholly inside another closed
// mesh has positive surface distance but overlaps it, so every positive answer is checked for
// containment (one vertex, box test, then ray parity) and reported as 0 in that case.

#include <memory>

#include "core/scene.h"
#include "planner/motion/clearance_model.h"

namespace attache::motion {

class ProximityClearanceWorld : public ClearanceWorld {
 public:
  /// Slack of the certified lower-bound query (stage 3) [m]: ClearanceQuery::tolerance().
  static constexpr double kTolerance = 1e-4;
  /// Subtracted from every positive bound against floating-point rounding [m].
  static constexpr double kRoundingSlack = 1e-9;

  /// Prepares one distance mesh per link, static and movable. The scene must outlive the world
  /// and every model made from it. Thread-safe and immutable after construction.
  explicit ProximityClearanceWorld(const Scene& scene);
  ~ProximityClearanceWorld() override;

  std::unique_ptr<ClearanceModel> make_model(std::vector<BodyPair> pairs,
                                             const GeometryState& state) const override;
  /// Builds every mesh's decomposition and hulls (up to kWarmIndicesPerMesh indices per mesh;
  /// below that, nodes stay lazy); `should_stop` is asked between meshes. Answers are the same
  /// warm or cold.
  void precompute(const std::function<bool()>& should_stop) const override;
  /// Per mesh, the decomposition indices precompute() builds at most (4 M: 16 MB). The bundled
  /// scenes' meshes (a few thousand triangles) get their whole tree; bigger ones their upper
  /// levels.
  static constexpr std::size_t kWarmIndicesPerMesh = std::size_t{1} << 22;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

/// The world over `scene`, keeping the scene alive as long as the world lives.
std::shared_ptr<const ClearanceWorld> make_proximity_clearance_world(
    std::shared_ptr<const Scene> scene);

}  // namespace attache::motion
