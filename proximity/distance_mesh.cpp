#include "proximity/distance_mesh.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <deque>
#include <numeric>

namespace attache::proximity {
namespace {

/// Nodes with fewer vertices get no hull: GJK scans them directly, and on sets this small a
/// hull would cost more to build than it saves (tests/bench/bench_proximity.cpp).
constexpr std::size_t kHullMinVertices = 32;

}  // namespace

void bound_vertices(const TriangleMesh& mesh, const std::uint32_t* vertices, std::size_t count,
                    Aabb& box, Vec3& center, double& radius) {
  box = Aabb();
  const std::vector<Vec3>& v = mesh.vertices();
  for (std::size_t i = 0; i < count; ++i) box.extend(v[vertices[i]]);
  center = box.empty() ? Vec3::Zero() : box.center();
  double r2 = 0;
  for (std::size_t i = 0; i < count; ++i)
    r2 = std::max(r2, (v[vertices[i]] - center).squaredNorm());
  radius = std::sqrt(r2);
}

int longest_axis(const Aabb& box) {
  const Vec3 e = box.extent();
  if (e.x() >= e.y() && e.x() >= e.z()) return 0;
  return e.y() >= e.z() ? 1 : 2;
}

void median_split(const TriangleMesh& mesh, std::uint32_t* triangles, std::size_t n, int axis) {
  const auto& tris = mesh.triangles();
  const auto& v = mesh.vertices();
  auto key = [&](std::uint32_t t) {
    const Triangle& tri = tris[t];
    return v[tri[0]][axis] + v[tri[1]][axis] + v[tri[2]][axis];
  };
  // Ties broken by index so the split is deterministic across runs and threads.
  std::nth_element(triangles, triangles + n / 2, triangles + n,
                   [&](std::uint32_t x, std::uint32_t y) {
                     const double kx = key(x), ky = key(y);
                     return kx < ky || (kx == ky && x < y);
                   });
}

namespace {

std::unique_ptr<DecompositionNode> make_node(const TriangleMesh& mesh,
                                             std::vector<std::uint32_t> triangles) {
  auto node = std::make_unique<DecompositionNode>();
  std::vector<std::uint32_t> verts;
  verts.reserve(triangles.size() * 3);
  for (std::uint32_t t : triangles)
    for (std::uint32_t i : mesh.triangles()[t]) verts.push_back(i);
  std::sort(verts.begin(), verts.end());
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
  node->triangles = std::move(triangles);
  node->vertices = std::move(verts);
  bound_vertices(mesh, node->vertices.data(), node->vertices.size(), node->box, node->center,
                 node->radius);
  return node;
}

}  // namespace

const DecompositionNode* DecompositionNode::child(int i, const TriangleMesh& mesh) const {
  assert(triangles.size() >= 2);
  std::call_once(split_once_, [&] {
    std::vector<std::uint32_t> order = triangles;
    median_split(mesh, order.data(), order.size(), longest_axis(box));
    const std::size_t half = order.size() / 2;
    children_[0] = make_node(mesh, std::vector<std::uint32_t>(order.begin(), order.begin() + half));
    children_[1] = make_node(mesh, std::vector<std::uint32_t>(order.begin() + half, order.end()));
    split_done_.store(true, std::memory_order_release);
  });
  return children_[i].get();
}

const ConvexHull* DecompositionNode::hull(const TriangleMesh& mesh) const {
  if (vertices.size() < kHullMinVertices) return nullptr;
  std::call_once(hull_once_, [&] {
    hull_ = std::make_unique<ConvexHull>(mesh.vertices().data(), vertices.data(),
                                         static_cast<std::uint32_t>(vertices.size()));
  });
  return hull_.get();
}

std::size_t DecompositionNode::built_nodes() const {
  if (!split_done_.load(std::memory_order_acquire)) return 1;
  return 1 + children_[0]->built_nodes() + children_[1]->built_nodes();
}

std::size_t DistanceMesh::warm_cache(const WarmLimits& limits,
                                     const std::function<bool()>& should_stop) const {
  constexpr std::size_t kNodesPerPoll = 256;
  const auto indices = [](const DecompositionNode& n) {
    return n.triangles.size() + n.vertices.size();
  };
  std::size_t held = indices(root_), visited = 0;
  std::deque<const DecompositionNode*> open{&root_};
  while (!open.empty()) {
    if (should_stop && ++visited % kNodesPerPoll == 0 && should_stop()) break;
    const DecompositionNode& node = *open.front();
    open.pop_front();
    if (node.vertices.size() <= limits.hull_max_vertices) node.hull(*mesh_);
    // Breadth-first, so a budget cut keeps the levels every query passes through.
    if (node.triangles.size() <= std::max<std::size_t>(limits.leaf_triangles, 1) ||
        held >= limits.max_indices)
      continue;
    for (int i = 0; i < 2; ++i) {
      const DecompositionNode* c = node.child(i, *mesh_);
      held += indices(*c);
      open.push_back(c);
    }
  }
  return held;
}

DistanceMesh::DistanceMesh(std::shared_ptr<const TriangleMesh> mesh_M) : mesh_(std::move(mesh_M)) {
  assert(mesh_);
  root_.triangles.resize(mesh_->num_triangles());
  std::iota(root_.triangles.begin(), root_.triangles.end(), 0u);
  // Only vertices that some triangle uses: stray vertices must not widen the hull.
  vertex_triangle_.assign(mesh_->num_vertices(), -1);
  for (std::size_t t = 0; t < mesh_->num_triangles(); ++t)
    for (std::uint32_t i : mesh_->triangles()[t])
      if (vertex_triangle_[i] < 0) vertex_triangle_[i] = static_cast<int>(t);
  for (std::uint32_t i = 0; i < vertex_triangle_.size(); ++i)
    if (vertex_triangle_[i] >= 0) root_.vertices.push_back(i);
  bound_vertices(*mesh_, root_.vertices.data(), root_.vertices.size(), root_.box, root_.center,
                 root_.radius);
}

}  // namespace attache::proximity
