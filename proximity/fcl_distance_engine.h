#pragma once
// Scene-level engine on FCL 0.7 (OBBRSS bounding volume hierarchies): the reference the
// benchmarks and tests compare ours with. FCL types stay inside fcl_distance_engine.cpp.
//
// Query modes map onto FCL as closely as it allows: Exact = fcl::distance with nearest points;
// the cutoff (and the bounded threshold) pre-seeds FCL's running minimum so its traversal prunes
// against it; LowerBound = fcl::distance with abs_err = tolerance, minus the tolerance. FCL's
// own triangle distance inherits PQP's nearly-parallel-edge error (GammaUNC/PQP issue 4), so its
// answers are a reference, not a referee (tests use brute force for that).

#include <memory>

#include "proximity/distance_engine.h"

namespace attache::proximity {

/// One mesh as an FCL OBBRSS hierarchy (built in the constructor), for pairwise reference
/// queries outside a scene (benchmarks, tests). Immutable; const methods are thread-safe.
class FclMeshModel {
 public:
  explicit FclMeshModel(const TriangleMesh& mesh_M);
  ~FclMeshModel();
  FclMeshModel(const FclMeshModel&) = delete;
  FclMeshModel& operator=(const FclMeshModel&) = delete;

  /// Distance to `b` with this mesh at X_WA and b at X_WB, following mesh_distance()'s contract
  /// for `request` as far as FCL allows (see above); points in world.
  DistanceResult distance(const Isometry3& X_WA, const FclMeshModel& b, const Isometry3& X_WB,
                          const QueryRequest& request) const;
  /// fcl::collide with one contact.
  bool collide(const Isometry3& X_WA, const FclMeshModel& b, const Isometry3& X_WB) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Precondition: scene->robot non-null.
std::unique_ptr<DistanceEngine> make_fcl_distance_engine(std::shared_ptr<const Scene> scene);

}  // namespace attache::proximity
