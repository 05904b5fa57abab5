#include "proximity/fcl_distance_engine.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <limits>

#include "proximity/scene_pair_engine.h"

namespace attache::proximity {

struct FclMeshModel::Impl {
  fcl::BVHModel<fcl::OBBRSSd> model;
};

FclMeshModel::FclMeshModel(const TriangleMesh& mesh) : impl_(std::make_unique<Impl>()) {
  std::vector<fcl::Vector3d> vertices(mesh.vertices().begin(), mesh.vertices().end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.num_triangles());
  for (const Triangle& t : mesh.triangles()) triangles.emplace_back(t[0], t[1], t[2]);
  impl_->model.beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size()));
  impl_->model.addSubModel(vertices, triangles);
  impl_->model.endModel();
}

FclMeshModel::~FclMeshModel() = default;

DistanceResult FclMeshModel::distance(const Isometry3& X_WA, const FclMeshModel& b,
                                      const Isometry3& X_WB, const QueryRequest& request) const {
  fcl::DistanceRequestd req(/*enable_nearest_points=*/true);
  double seed = request.cutoff;
  if (request.mode == QueryMode::Bounded) seed = request.threshold;
  if (request.mode == QueryMode::LowerBound) req.abs_err = request.tolerance;
  fcl::DistanceResultd res;
  // FCL prunes every bounding-volume pair against the running minimum it is given, and only
  // records a triangle pair below it: seeding it is FCL's way to a cutoff or threshold.
  if (seed < std::numeric_limits<double>::infinity()) res.min_distance = seed;
  fcl::distance(&impl_->model, X_WA, &b.impl_->model, X_WB, req, res);
  DistanceResult r;
  const bool found = res.b1 != fcl::DistanceResultd::NONE;
  if (found) {
    r.has_points = true;
    r.p_W = res.nearest_points[0];
    r.q_W = res.nearest_points[1];
    r.triangle_a = static_cast<int>(res.b1);
    r.triangle_b = static_cast<int>(res.b2);
  }
  const double d = std::max(0.0, res.min_distance);
  switch (request.mode) {
    case QueryMode::Exact:
      r.beyond_cutoff = !found;
      r.distance = d;
      break;
    case QueryMode::LowerBound:
      r.beyond_cutoff = !found;
      r.distance = std::max(0.0, d - request.tolerance);
      break;
    case QueryMode::Bounded:
      r.at_least_threshold = !found;
      r.distance = d;
      break;
  }
  if (request.mode != QueryMode::Bounded) r.at_least_threshold = r.distance >= request.threshold;
  r.intersecting = found && d == 0;
  return r;
}

bool FclMeshModel::collide(const Isometry3& X_WA, const FclMeshModel& b,
                           const Isometry3& X_WB) const {
  fcl::CollisionRequestd req;
  fcl::CollisionResultd res;
  fcl::collide(&impl_->model, X_WA, &b.impl_->model, X_WB, req, res);
  return res.isCollision();
}

namespace {

class FclDistanceEngine final : public ScenePairEngine {
 public:
  explicit FclDistanceEngine(std::shared_ptr<const Scene> scene)
      : ScenePairEngine(EngineKind::Fcl, std::move(scene)) {
    for (std::size_t b = 0; b < bodies().size(); ++b)
      models_.push_back(std::make_unique<FclMeshModel>(body_mesh(static_cast<int>(b))));
  }

  std::unique_ptr<Workspace> make_workspace() const override {
    return std::make_unique<BaseWorkspace>(*scene().robot, bodies().size());
  }

 private:
  DistanceResult pair_distance(int, int a, int b, const QueryRequest& request,
                               BaseWorkspace& ws) const override {
    return models_[a]->distance(ws.X_WB[a], *models_[b], ws.X_WB[b], request);
  }

  bool pair_collide(int a, int b, BaseWorkspace& ws) const override {
    return models_[a]->collide(ws.X_WB[a], *models_[b], ws.X_WB[b]);
  }

  std::vector<std::unique_ptr<FclMeshModel>> models_;
};

}  // namespace

std::unique_ptr<DistanceEngine> make_fcl_distance_engine(std::shared_ptr<const Scene> scene) {
  return std::make_unique<FclDistanceEngine>(std::move(scene));
}

}  // namespace attache::proximity
