#include "proximity/our_distance_engine.h"

#include <limits>

#include "proximity/scene_pair_engine.h"

namespace attache::proximity {
namespace {

/// Bounded threshold that only an exact zero distance fails: "touching or interpenetrating".
constexpr double kContact = std::numeric_limits<double>::denorm_min();

class OurDistanceEngine final : public ScenePairEngine {
 public:
  OurDistanceEngine(std::shared_ptr<const Scene> scene, const MeshDistanceOptions& options)
      : ScenePairEngine(EngineKind::Ours, std::move(scene)), options_(options) {
    // The meshes stay owned by the scene (shared for the engine's lifetime); aliasing
    // shared_ptrs avoid copying them.
    const std::shared_ptr<const Scene>& owner = scene_ptr();
    for (std::size_t b = 0; b < bodies().size(); ++b)
      meshes_.push_back(std::make_unique<DistanceMesh>(
          std::shared_ptr<const TriangleMesh>(owner, &body_mesh(static_cast<int>(b)))));
  }

  std::unique_ptr<Workspace> make_workspace() const override {
    return std::make_unique<OurWorkspace>(*scene().robot, bodies().size());
  }

 private:
  class OurWorkspace final : public BaseWorkspace {
   public:
    OurWorkspace(const RobotModel& model, std::size_t bodies)
        : BaseWorkspace(model, bodies), coherence(bodies * bodies) {}
    MeshDistanceScratch scratch;
    std::vector<PairCoherence> coherence;  ///< per ordered body pair (pair_key)
  };

  DistanceResult pair_distance(int key, int a, int b, const QueryRequest& request,
                               BaseWorkspace& base) const override {
    auto& ws = static_cast<OurWorkspace&>(base);
    return mesh_distance(*meshes_[a], ws.X_WB[a], *meshes_[b], ws.X_WB[b], request, ws.scratch,
                         &ws.coherence[key], options_);
  }

  bool pair_collide(int a, int b, BaseWorkspace& base) const override {
    auto& ws = static_cast<OurWorkspace&>(base);
    const DistanceResult r = mesh_distance(*meshes_[a], ws.X_WB[a], *meshes_[b], ws.X_WB[b],
                                           QueryRequest::bounded(kContact), ws.scratch,
                                           &ws.coherence[pair_key(a, b)], options_);
    return !r.at_least_threshold;
  }

  MeshDistanceOptions options_;
  std::vector<std::unique_ptr<DistanceMesh>> meshes_;
};

}  // namespace

std::unique_ptr<DistanceEngine> make_our_distance_engine(std::shared_ptr<const Scene> scene,
                                                         const MeshDistanceOptions& options) {
  return std::make_unique<OurDistanceEngine>(std::move(scene), options);
}

}  // namespace attache::proximity
