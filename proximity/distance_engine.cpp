#include "proximity/distance_engine.h"

#include "proximity/fcl_distance_engine.h"
#include "proximity/our_distance_engine.h"

namespace attache::proximity {

std::vector<PairDistance> DistanceEngine::all_distances(const SceneState& state, PairSet set,
                                                        double max_distance) const {
  const auto ws = make_workspace();
  std::vector<PairDistance> out;
  all_distances(state, set, max_distance, *ws, out);
  return out;
}

MinimumDistance DistanceEngine::minimum_distance(const SceneState& state, PairSet set,
                                                 const QueryRequest& request) const {
  const auto ws = make_workspace();
  return minimum_distance(state, set, request, *ws);
}

SceneState SceneState::initial(const Scene& scene) {
  SceneState s;
  s.q = scene.q_initial;
  if (scene.robot && s.q.size() != scene.robot->dof())
    s.q = Eigen::VectorXd::Zero(scene.robot->dof());
  for (const MovableObject& m : scene.movables) s.X_WO.push_back(m.X_WO);
  return s;
}

const char* engine_name(EngineKind kind) {
  return kind == EngineKind::Ours ? "ours" : "fcl";
}

std::optional<EngineKind> parse_engine_kind(const std::string& name) {
  if (name == "ours") return EngineKind::Ours;
  if (name == "fcl") return EngineKind::Fcl;
  return std::nullopt;
}

std::unique_ptr<DistanceEngine> make_distance_engine(EngineKind kind,
                                                     std::shared_ptr<const Scene> scene,
                                                     const EngineOptions& options) {
  if (kind == EngineKind::Fcl) return make_fcl_distance_engine(std::move(scene));
  return make_our_distance_engine(std::move(scene), options.mesh);
}

}  // namespace attache::proximity
