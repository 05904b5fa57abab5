#pragma once
// Scene-level engine on our narrow phase (proximity/mesh_distance.h): one DistanceMesh per body,
// per-thread MeshDistanceScratch and per-pair temporal coherence in the workspace.

#include <memory>

#include "proximity/distance_engine.h"

namespace attache::proximity {

/// Precondition: scene->robot non-null.
std::unique_ptr<DistanceEngine> make_our_distance_engine(std::shared_ptr<const Scene> scene,
                                                         const MeshDistanceOptions& options = {});

}  // namespace attache::proximity
