#include "planner/motion/proximity_clearance_world.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/kinematics.h"
#include "planner/motion/recent_kinematics.h"
#include "planner/motion/scene_bodies.h"
#include "proximity/distance_mesh.h"
#include "proximity/mesh_distance.h"

namespace attache::motion {

namespace px = attache::proximity;

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// A body's prepared geometry: null `mesh` for bodies without triangles (never closer than ∞).
struct BodyGeometry {
  std::unique_ptr<px::DistanceMesh> mesh;
  bool closed = false;
};

BodyGeometry prepare(const TriangleMesh& mesh) {
  BodyGeometry g;
  if (mesh.empty()) return g;
  // The scene owns the mesh and outlives the world: alias it without taking ownership.
  g.mesh = std::make_unique<px::DistanceMesh>(
      std::shared_ptr<const TriangleMesh>(std::shared_ptr<const TriangleMesh>(), &mesh));
  g.closed = mesh.is_closed();
  return g;
}

/// Ray parity: is p_M (mesh frame) inside the closed mesh? The ray direction is deliberately
/// not axis-aligned so that hits on edges and vertices of axis-aligned geometry do not occur.
bool inside_closed(const TriangleMesh& mesh, const Vec3& p_M) {
  static const Vec3 kDirection = Vec3(0.5773502691, 0.5773861, 0.5772990).normalized();
  constexpr double kParallel = 1e-300;
  int crossings = 0;
  for (std::size_t t = 0; t < mesh.num_triangles(); ++t) {
    const Vec3& a = mesh.corner(t, 0);
    const Vec3 e1 = mesh.corner(t, 1) - a, e2 = mesh.corner(t, 2) - a;
    const Vec3 h = kDirection.cross(e2);
    const double det = e1.dot(h);
    if (std::abs(det) < kParallel) continue;
    const double inv = 1.0 / det;
    const Vec3 s = p_M - a;
    const double u = inv * s.dot(h);
    if (u < 0 || u > 1) continue;
    const Vec3 q = s.cross(e1);
    const double v = inv * kDirection.dot(q);
    if (v < 0 || u + v > 1) continue;
    if (inv * e2.dot(q) > 0) ++crossings;
  }
  return crossings % 2 == 1;
}

/// Does closed `outer` (at X_WO) contain `inner` (at X_WI)? Only meaningful when their surfaces
/// do not touch: then one vertex of inner decides.
bool contains(const BodyGeometry& outer, const Isometry3& X_WO, const BodyGeometry& inner,
              const Isometry3& X_WI) {
  if (!outer.closed) return false;
  const TriangleMesh& inner_mesh = inner.mesh->mesh();
  const Vec3 p_O = X_WO.inverse() * (X_WI * inner_mesh.vertices()[inner_mesh.triangles()[0][0]]);
  const Aabb& box = outer.mesh->aabb();
  if ((p_O.array() < box.min.array()).any() || (p_O.array() > box.max.array()).any()) {
    return false;
  }
  return inside_closed(outer.mesh->mesh(), p_O);
}

}  // namespace

struct ProximityClearanceWorld::Impl {
  const Scene* scene = nullptr;
  /// RecentKinematics key of this world's robot and root pose: the queries of all its models
  /// (a query's static group and dynamic factors) share the link poses of a configuration.
  std::uint64_t kinematics_owner = RecentKinematics::new_owner();
  std::vector<BodyGeometry> links, statics, movables;

  const BodyGeometry& geometry(const BodyId& b, const GeometryState& state) const {
    switch (b.kind) {
      case BodyKind::Link:
        return links[b.index];
      case BodyKind::Static:
        return statics[b.index];
      case BodyKind::Movable:
        return movables[b.index];
      case BodyKind::Attached:
        break;
    }
    return movables[state.attached->movable];
  }
};

namespace {

class ProximityModel : public ClearanceModel {
 public:
  ProximityModel(const ProximityClearanceWorld::Impl& world, std::vector<BodyPair> pairs,
                 GeometryState state)
      : world_(world), pairs_(std::move(pairs)), state_(std::move(state)) {
    for (const BodyPair& p : pairs_) {
      a_.push_back(&world_.geometry(p.a, state_));
      b_.push_back(&world_.geometry(p.b, state_));
    }
  }
  std::size_t num_pairs() const override { return pairs_.size(); }
  const BodyPair& pair(std::size_t i) const override { return pairs_[i]; }
  std::unique_ptr<ClearanceQuery> new_query() const override;

  const ProximityClearanceWorld::Impl& world() const { return world_; }
  const GeometryState& state() const { return state_; }
  const BodyGeometry& a(std::size_t i) const { return *a_[i]; }
  const BodyGeometry& b(std::size_t i) const { return *b_[i]; }

 private:
  const ProximityClearanceWorld::Impl& world_;
  std::vector<BodyPair> pairs_;
  GeometryState state_;
  std::vector<const BodyGeometry*> a_, b_;
};

class ProximityQuery : public ClearanceQuery {
 public:
  explicit ProximityQuery(const ProximityModel& model)
      : model_(model),
        X_WA_(model.num_pairs()),
        X_WB_(model.num_pairs()),
        coherence_(model.num_pairs()) {}

  void set_configuration(const Eigen::VectorXd& q) override {
    // A validity pre-check (pair_hint.h) and the full check that follows it ask for the same q:
    // the poses depend on q alone, so they are computed once.
    if (posed_ && q.size() == q_.size() && q == q_) return;
    q_ = q;
    posed_ = true;
    const Scene& scene = *model_.world().scene;
    const KinematicsData& kin =
        RecentKinematics::get(model_.world().kinematics_owner, *scene.robot, scene.X_WR, q);
    for (std::size_t i = 0; i < model_.num_pairs(); ++i) {
      const BodyPair& p = model_.pair(i);
      X_WA_[i] = body_pose(scene, model_.state(), kin, p.a);
      X_WB_[i] = body_pose(scene, model_.state(), kin, p.b);
    }
  }

  double cheap_lower_bound(std::size_t i) override {
    if (!model_.a(i).mesh || !model_.b(i).mesh) return kInfinity;
    return sphere_bound(i);
  }

  double lower_bound(std::size_t i, double want) override {
    const BodyGeometry& a = model_.a(i);
    const BodyGeometry& b = model_.b(i);
    if (!a.mesh || !b.mesh) return kInfinity;
    // cheap_lower_bound() promises exactly this answer for every want at or below it.
    const double sphere = sphere_bound(i);
    if (sphere >= want) return sphere;
    px::DistanceResult r =
        px::mesh_distance(*a.mesh, X_WA_[i], *b.mesh, X_WB_[i], px::QueryRequest::bounded(want),
                          scratch_, &coherence_[i]);
    if (!r.at_least_threshold) {
      if (r.intersecting) return 0.0;
      r = px::mesh_distance(*a.mesh, X_WA_[i], *b.mesh, X_WB_[i],
                            px::QueryRequest::lower_bound(ProximityClearanceWorld::kTolerance),
                            scratch_, &coherence_[i]);
    }
    if (r.intersecting || !(r.distance > 0)) return 0.0;
    if (contained(i)) return 0.0;
    return std::max(0.0, std::max(sphere, r.distance - ProximityClearanceWorld::kRoundingSlack));
  }

  bool closer_than(std::size_t i, double d) override {
    const BodyGeometry& a = model_.a(i);
    const BodyGeometry& b = model_.b(i);
    if (!a.mesh || !b.mesh || sphere_bound(i) >= d) return false;
    // The probe runs on a copy of the pair's warm start: the full check that follows a probe
    // which proves nothing must see the warm start it would have seen without the probe, so it
    // returns the same bounds (pair_hint.h).
    probe_ = coherence_[i];
    const px::DistanceResult r = px::mesh_distance(*a.mesh, X_WA_[i], *b.mesh, X_WB_[i],
                                                   px::QueryRequest::bounded(d), scratch_, &probe_);
    // Bounded "no": r.distance is the length of a real connecting segment, shorter than d.
    if (!r.at_least_threshold || r.intersecting) return true;
    return contained(i);
  }

  bool all_at_least(double d) override {
    for (std::size_t i = 0; i < model_.num_pairs(); ++i) {
      const BodyGeometry& a = model_.a(i);
      const BodyGeometry& b = model_.b(i);
      if (!a.mesh || !b.mesh || sphere_bound(i) >= d) continue;
      const px::DistanceResult r =
          px::mesh_distance(*a.mesh, X_WA_[i], *b.mesh, X_WB_[i], px::QueryRequest::bounded(d),
                            scratch_, &coherence_[i]);
      if (!r.at_least_threshold || r.intersecting) return false;
      if (r.distance - ProximityClearanceWorld::kRoundingSlack < d || contained(i)) return false;
    }
    return true;
  }

  void reset_warm_start() override {
    std::fill(coherence_.begin(), coherence_.end(), px::PairCoherence{});
  }

  double tolerance() const override {
    return ProximityClearanceWorld::kTolerance + ProximityClearanceWorld::kRoundingSlack;
  }

 private:
  /// Distance of the decomposition roots' bounding spheres (a lower bound on the mesh distance).
  double sphere_bound(std::size_t i) const {
    const px::DecompositionNode& ra = model_.a(i).mesh->root();
    const px::DecompositionNode& rb = model_.b(i).mesh->root();
    const double centres = (X_WA_[i] * ra.center - X_WB_[i] * rb.center).norm();
    return centres - ra.radius - rb.radius - ProximityClearanceWorld::kRoundingSlack;
  }

  bool contained(std::size_t i) const {
    const BodyGeometry& a = model_.a(i);
    const BodyGeometry& b = model_.b(i);
    return contains(b, X_WB_[i], a, X_WA_[i]) || contains(a, X_WA_[i], b, X_WB_[i]);
  }

  const ProximityModel& model_;
  Eigen::VectorXd q_;  ///< configuration of the poses below (valid if posed_)
  bool posed_ = false;
  std::vector<Isometry3> X_WA_, X_WB_;
  std::vector<px::PairCoherence> coherence_;
  px::PairCoherence probe_;  ///< closer_than()'s warm start, copied from coherence_ per call
  px::MeshDistanceScratch scratch_;
};

std::unique_ptr<ClearanceQuery> ProximityModel::new_query() const {
  return std::make_unique<ProximityQuery>(*this);
}

/// Keeps the scene alive next to the world that refers to it.
class OwningProximityWorld : public ClearanceWorld {
 public:
  explicit OwningProximityWorld(std::shared_ptr<const Scene> scene)
      : scene_(std::move(scene)), world_(*scene_) {}
  std::unique_ptr<ClearanceModel> make_model(std::vector<BodyPair> pairs,
                                             const GeometryState& state) const override {
    return world_.make_model(std::move(pairs), state);
  }
  void precompute(const std::function<bool()>& should_stop) const override {
    world_.precompute(should_stop);
  }

 private:
  std::shared_ptr<const Scene> scene_;
  ProximityClearanceWorld world_;
};

}  // namespace

ProximityClearanceWorld::ProximityClearanceWorld(const Scene& scene)
    : impl_(std::make_unique<Impl>()) {
  impl_->scene = &scene;
  for (const Link& l : scene.robot->links()) impl_->links.push_back(prepare(l.collision_L));
  for (const SceneObject& s : scene.statics) impl_->statics.push_back(prepare(s.mesh_O));
  for (const MovableObject& m : scene.movables) impl_->movables.push_back(prepare(m.mesh_O));
}

ProximityClearanceWorld::~ProximityClearanceWorld() = default;

void ProximityClearanceWorld::precompute(const std::function<bool()>& should_stop) const {
  // What this world's queries can reach (they run with the default MeshDistanceOptions).
  const px::MeshDistanceOptions queries;
  px::DistanceMesh::WarmLimits limits;
  limits.max_indices = kWarmIndicesPerMesh;
  limits.leaf_triangles = queries.leaf_triangles;
  limits.hull_max_vertices = queries.gjk_max_vertices;
  for (const auto* bodies : {&impl_->links, &impl_->statics, &impl_->movables}) {
    for (const BodyGeometry& g : *bodies) {
      if (should_stop()) return;
      if (g.mesh) g.mesh->warm_cache(limits, should_stop);
    }
  }
}

std::unique_ptr<ClearanceModel> ProximityClearanceWorld::make_model(
    std::vector<BodyPair> pairs, const GeometryState& state) const {
  return std::make_unique<ProximityModel>(*impl_, std::move(pairs), state);
}

std::shared_ptr<const ClearanceWorld> make_proximity_clearance_world(
    std::shared_ptr<const Scene> scene) {
  return std::make_shared<OwningProximityWorld>(std::move(scene));
}

}  // namespace attache::motion
