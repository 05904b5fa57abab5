#include "tests/planner/motion/support/fcl_clearance_world.h"

#include <fcl/fcl.h>

#include <algorithm>
#include <cmath>

#include "core/kinematics.h"
#include "planner/motion/scene_bodies.h"

namespace attache::motion::testing {

namespace {

using Bvh = fcl::BVHModel<fcl::OBBRSSd>;

struct BodyGeometry {
  std::shared_ptr<Bvh> bvh;
  const TriangleMesh* mesh = nullptr;
  Aabb box_M;  ///< in the mesh frame
  bool closed = false;
};

BodyGeometry make_geometry(const TriangleMesh& mesh) {
  BodyGeometry g;
  g.mesh = &mesh;
  g.box_M = mesh.aabb();
  g.closed = mesh.is_closed();
  if (mesh.empty()) return g;
  std::vector<fcl::Vector3d> points(mesh.vertices().begin(), mesh.vertices().end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.num_triangles());
  for (const Triangle& t : mesh.triangles()) triangles.emplace_back(t[0], t[1], t[2]);
  g.bvh = std::make_shared<Bvh>();
  g.bvh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(points.size()));
  g.bvh->addSubModel(points, triangles);
  g.bvh->endModel();
  return g;
}

/// Ray parity: is p (mesh frame) inside the closed mesh? The ray direction is irrational-ish
/// so hits on edges and vertices are (practically) never exact.
bool inside(const TriangleMesh& mesh, const Vec3& p) {
  const Vec3 dir = Vec3(0.5773502691, 0.5773861, 0.5772990).normalized();
  int crossings = 0;
  for (std::size_t t = 0; t < mesh.num_triangles(); ++t) {
    const Vec3& a = mesh.corner(t, 0);
    const Vec3 e1 = mesh.corner(t, 1) - a, e2 = mesh.corner(t, 2) - a;
    const Vec3 h = dir.cross(e2);
    const double det = e1.dot(h);
    if (std::abs(det) < 1e-300) continue;
    const double inv = 1.0 / det;
    const Vec3 s = p - a;
    const double u = inv * s.dot(h);
    if (u < 0 || u > 1) continue;
    const Vec3 q = s.cross(e1);
    const double v = inv * dir.dot(q);
    if (v < 0 || u + v > 1) continue;
    if (inv * e2.dot(q) > 0) ++crossings;
  }
  return crossings % 2 == 1;
}

bool box_contains(const Aabb& outer, const Aabb& inner) {
  return (outer.min.array() <= inner.min.array()).all() &&
         (outer.max.array() >= inner.max.array()).all();
}

}  // namespace

struct FclClearanceWorld::Impl {
  const Scene* scene;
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

class FclModel;

class FclQuery : public ClearanceQuery {
 public:
  explicit FclQuery(const FclModel& model);
  void set_configuration(const Eigen::VectorXd& q) override;
  double lower_bound(std::size_t i, double want) override;
  bool all_at_least(double d) override;
  double tolerance() const override { return 2 * FclClearanceWorld::kSlack; }

 private:
  double box_distance(std::size_t i) const;
  double exact(std::size_t i) const;
  /// Distance of pair i if it is below `bound`, else `bound` (FCL prunes every bounding-volume
  /// pair at least `bound` apart, so far pairs cost a few BV tests instead of a full descent).
  double bounded(std::size_t i, double bound) const;
  bool contained(std::size_t i) const;

  /// A body's pose and world box at the current configuration; bodies appear in many pairs, so
  /// each is placed once per configuration (statics and movables once per query object).
  struct BodyFrame {
    Isometry3 X = Isometry3::Identity();
    Aabb box;
    long stamp = -1;
  };
  const BodyFrame& frame(const BodyId& b);

  const FclModel& model_;
  KinematicsData kin_;
  std::vector<Isometry3> X_a_, X_b_;
  std::vector<Aabb> box_a_, box_b_;
  std::vector<BodyFrame> frames_[4];  ///< per BodyKind, by index
  long generation_ = 0;
};

class FclModel : public ClearanceModel {
 public:
  FclModel(const FclClearanceWorld::Impl& world, std::vector<BodyPair> pairs, GeometryState state)
      : world_(world), pairs_(std::move(pairs)), state_(std::move(state)) {}
  std::size_t num_pairs() const override { return pairs_.size(); }
  const BodyPair& pair(std::size_t i) const override { return pairs_[i]; }
  std::unique_ptr<ClearanceQuery> new_query() const override {
    return std::make_unique<FclQuery>(*this);
  }
  const FclClearanceWorld::Impl& world() const { return world_; }
  const GeometryState& state() const { return state_; }

 private:
  const FclClearanceWorld::Impl& world_;
  std::vector<BodyPair> pairs_;
  GeometryState state_;
};

FclQuery::FclQuery(const FclModel& model)
    : model_(model),
      kin_(*model.world().scene->robot),
      X_a_(model.num_pairs()),
      X_b_(model.num_pairs()),
      box_a_(model.num_pairs()),
      box_b_(model.num_pairs()) {
  const Scene& scene = *model.world().scene;
  frames_[static_cast<int>(BodyKind::Link)].resize(scene.robot->links().size());
  frames_[static_cast<int>(BodyKind::Static)].resize(scene.statics.size());
  frames_[static_cast<int>(BodyKind::Movable)].resize(scene.movables.size());
  frames_[static_cast<int>(BodyKind::Attached)].resize(1);
}

const FclQuery::BodyFrame& FclQuery::frame(const BodyId& b) {
  const bool moves = b.kind == BodyKind::Link || b.kind == BodyKind::Attached;
  BodyFrame& f = frames_[static_cast<int>(b.kind)][b.kind == BodyKind::Attached ? 0 : b.index];
  if (f.stamp == (moves ? generation_ : 0)) return f;
  const Scene& scene = *model_.world().scene;
  f.X = body_pose(scene, model_.state(), kin_, b);
  f.box = model_.world().geometry(b, model_.state()).box_M.transformed(f.X);
  f.stamp = moves ? generation_ : 0;
  return f;
}

void FclQuery::set_configuration(const Eigen::VectorXd& q) {
  const Scene& scene = *model_.world().scene;
  forward_kinematics(*scene.robot, scene.X_WR, q, kin_);
  ++generation_;  // starts at 1, so stamp 0 marks the bodies q does not move
  for (std::size_t i = 0; i < model_.num_pairs(); ++i) {
    const BodyPair& p = model_.pair(i);
    const BodyFrame& a = frame(p.a);
    X_a_[i] = a.X;
    box_a_[i] = a.box;
    const BodyFrame& b = frame(p.b);
    X_b_[i] = b.X;
    box_b_[i] = b.box;
  }
}

double FclQuery::box_distance(std::size_t i) const {
  if (box_a_[i].empty() || box_b_[i].empty()) return std::numeric_limits<double>::infinity();
  return box_a_[i].distance(box_b_[i]);
}

double FclQuery::exact(std::size_t i) const {
  return bounded(i, std::numeric_limits<double>::infinity());
}

double FclQuery::bounded(std::size_t i, double bound) const {
  const BodyPair& p = model_.pair(i);
  const BodyGeometry& a = model_.world().geometry(p.a, model_.state());
  const BodyGeometry& b = model_.world().geometry(p.b, model_.state());
  if (!a.bvh || !b.bvh) return std::numeric_limits<double>::infinity();
  fcl::DistanceRequestd request;
  // FCL's traversal only lowers min_distance and prunes BV pairs at least min_distance apart:
  // starting it at the bound makes the query answer "closer than bound?" with an early out.
  fcl::DistanceResultd result(bound + FclClearanceWorld::kSlack);
  double d = fcl::distance(a.bvh.get(), X_a_[i], b.bvh.get(), X_b_[i], request, result);
  d = std::min(d, result.min_distance);
  if (d <= FclClearanceWorld::kSlack) {
    fcl::CollisionRequestd creq;
    fcl::CollisionResultd cres;
    fcl::collide(a.bvh.get(), X_a_[i], b.bvh.get(), X_b_[i], creq, cres);
    if (cres.isCollision()) return 0.0;
    d = std::max(d, 0.0);
  }
  // Surfaces apart: one solid may still contain the other.
  if (contained(i)) return 0.0;
  return std::min(bound, std::max(0.0, d - FclClearanceWorld::kSlack));
}

bool FclQuery::contained(std::size_t i) const {
  const BodyPair& p = model_.pair(i);
  const BodyGeometry& a = model_.world().geometry(p.a, model_.state());
  const BodyGeometry& b = model_.world().geometry(p.b, model_.state());
  if (b.closed && box_contains(box_b_[i], box_a_[i]) &&
      inside(*b.mesh, X_b_[i].inverse() * (X_a_[i] * a.mesh->vertices().front()))) {
    return true;
  }
  return a.closed && box_contains(box_a_[i], box_b_[i]) &&
         inside(*a.mesh, X_a_[i].inverse() * (X_b_[i] * b.mesh->vertices().front()));
}

double FclQuery::lower_bound(std::size_t i, double want) {
  const double box = box_distance(i);
  if (box >= want) return box;  // the boxes contain the meshes: a valid lower bound
  // bounded() returns min(want, d - slack): within tolerance() of min(d, want), never above d.
  return bounded(i, want);
}

bool FclQuery::all_at_least(double d) {
  for (std::size_t i = 0; i < model_.num_pairs(); ++i) {
    if (box_distance(i) >= d) continue;
    if (bounded(i, d) < d) return false;  // d - slack < d: as the exact check
  }
  return true;
}

}  // namespace

FclClearanceWorld::FclClearanceWorld(const Scene& scene) : impl_(std::make_unique<Impl>()) {
  impl_->scene = &scene;
  for (const Link& l : scene.robot->links()) impl_->links.push_back(make_geometry(l.collision_L));
  for (const SceneObject& s : scene.statics) impl_->statics.push_back(make_geometry(s.mesh_O));
  for (const MovableObject& m : scene.movables) impl_->movables.push_back(make_geometry(m.mesh_O));
}

FclClearanceWorld::~FclClearanceWorld() = default;

std::unique_ptr<ClearanceModel> FclClearanceWorld::make_model(std::vector<BodyPair> pairs,
                                                              const GeometryState& state) const {
  return std::make_unique<FclModel>(*impl_, std::move(pairs), state);
}

}  // namespace attache::motion::testing
