#include "proximity/scene_pair_engine.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace attache::proximity {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
int set_index(PairSet set) {
  return static_cast<int>(set);
}

/// World AABB of a box given in frame B (tighter arithmetic than transforming 8 corners).
Aabb world_box(const Aabb& box_B, const Isometry3& X_WB) {
  Aabb out;
  if (box_B.empty()) return out;
  const Vec3 c = X_WB * box_B.center();
  const Vec3 h = X_WB.linear().cwiseAbs() * (0.5 * box_B.extent());
  out.min = c - h;
  out.max = c + h;
  return out;
}

}  // namespace

ScenePairEngine::BaseWorkspace::BaseWorkspace(const RobotModel& model, std::size_t bodies)
    : kin(model), X_WB(bodies, Isometry3::Identity()), box_W(bodies) {}

ScenePairEngine::ScenePairEngine(EngineKind kind, std::shared_ptr<const Scene> scene)
    : kind_(kind), scene_(std::move(scene)) {
  assert(scene_ && scene_->robot);
  const RobotModel& robot = *scene_->robot;
  link_body_.assign(robot.links().size(), -1);
  for (std::size_t l = 0; l < robot.links().size(); ++l) {
    const Link& link = robot.links()[l];
    if (link.collision_L.empty()) continue;
    link_body_[l] = static_cast<int>(bodies_.size());
    bodies_.push_back({link.name, BodyKind::RobotLink, static_cast<int>(l)});
    box_local_.push_back(link.collision_L.aabb());
  }
  const int tool = robot.tool_link();
  for (std::size_t i = 0; i < scene_->statics.size(); ++i) {
    if (scene_->statics[i].mesh_O.empty()) continue;
    bodies_.push_back({scene_->statics[i].name, BodyKind::Static, static_cast<int>(i)});
    box_local_.push_back(scene_->statics[i].mesh_O.aabb());
  }
  movable_body_.assign(scene_->movables.size(), -1);
  for (std::size_t i = 0; i < scene_->movables.size(); ++i) {
    if (scene_->movables[i].mesh_O.empty()) continue;
    movable_body_[i] = static_cast<int>(bodies_.size());
    bodies_.push_back({scene_->movables[i].name, BodyKind::Movable, static_cast<int>(i)});
    box_local_.push_back(scene_->movables[i].mesh_O.aabb());
  }
  // The held object sits between the fingers: links rigidly joined to (or directly connected
  // with) the tool link are expected to touch it and are not paired with it.
  grips_attached_.assign(bodies_.size(), false);
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    if (bodies_[b].kind != BodyKind::RobotLink || tool < 0) continue;
    const int l = bodies_[b].index;
    grips_attached_[b] = l == tool || robot.adjacent(std::min(l, tool), std::max(l, tool));
  }
  for (PairSet set : {PairSet::RobotEnvironment, PairSet::Robot, PairSet::All})
    build_pairs(set, -1, unattached_pairs_[set_index(set)]);
}

const TriangleMesh& ScenePairEngine::body_mesh(int body) const {
  const Body& b = bodies_[body];
  switch (b.kind) {
    case BodyKind::RobotLink:
      return scene_->robot->links()[b.index].collision_L;
    case BodyKind::Static:
      return scene_->statics[b.index].mesh_O;
    case BodyKind::Movable:
      break;
  }
  return scene_->movables[b.index].mesh_O;
}

void ScenePairEngine::build_pairs(PairSet set, int attached,
                                  std::vector<std::pair<int, int>>& out) const {
  out.clear();
  const RobotModel& robot = *scene_->robot;
  const int held = attached >= 0 ? movable_body_[attached] : -1;
  const int n = static_cast<int>(bodies_.size());
  auto is_link = [&](int b) { return bodies_[b].kind == BodyKind::RobotLink; };
  auto is_world = [&](int b) { return !is_link(b) && b != held; };
  // Robot side: links, then the held object.
  for (int a = 0; a < n; ++a) {
    if (!is_link(a)) continue;
    for (int b = 0; b < n; ++b)
      if (is_world(b)) out.emplace_back(a, b);
  }
  if (held >= 0)
    for (int b = 0; b < n; ++b)
      if (is_world(b)) out.emplace_back(held, b);
  if (set == PairSet::RobotEnvironment) return;
  for (int a = 0; a < n; ++a) {
    if (!is_link(a)) continue;
    for (int b = a + 1; b < n; ++b) {
      if (!is_link(b)) continue;
      const int la = bodies_[a].index, lb = bodies_[b].index;
      if (!robot.adjacent(std::min(la, lb), std::max(la, lb))) out.emplace_back(a, b);
    }
  }
  if (held >= 0)
    for (int a = 0; a < n; ++a)
      if (is_link(a) && !grips_attached_[a]) out.emplace_back(a, held);
  if (set == PairSet::Robot) return;
  for (int a = 0; a < n; ++a) {
    if (bodies_[a].kind != BodyKind::Movable || a == held) continue;
    for (int b = 0; b < n; ++b)
      if (is_world(b) && b != a && (bodies_[b].kind == BodyKind::Static || b > a))
        out.emplace_back(a, b);
  }
}

const std::vector<std::pair<int, int>>& ScenePairEngine::pair_list(PairSet set,
                                                                   const SceneState& state,
                                                                   BaseWorkspace& ws) const {
  if (state.attached < 0 || movable_body_[state.attached] < 0)
    return unattached_pairs_[set_index(set)];
  build_pairs(set, state.attached, ws.pairs);
  return ws.pairs;
}

std::vector<std::pair<int, int>> ScenePairEngine::pairs(PairSet set,
                                                        const SceneState& state) const {
  if (state.attached < 0 || movable_body_[state.attached] < 0)
    return unattached_pairs_[set_index(set)];
  std::vector<std::pair<int, int>> out;
  build_pairs(set, state.attached, out);
  return out;
}

void ScenePairEngine::pose_bodies(const SceneState& state, BaseWorkspace& ws) const {
  const RobotModel& robot = *scene_->robot;
  assert(state.q.size() == robot.dof());
  assert(state.X_WO.empty() || state.X_WO.size() == scene_->movables.size());
  assert(state.attached >= -1 && state.attached < static_cast<int>(scene_->movables.size()));
  forward_kinematics(robot, scene_->X_WR, state.q, ws.kin);
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const Body& body = bodies_[b];
    switch (body.kind) {
      case BodyKind::RobotLink:
        ws.X_WB[b] = ws.kin.X_WL[body.index];
        break;
      case BodyKind::Static:
        ws.X_WB[b] = scene_->statics[body.index].X_WO;
        break;
      case BodyKind::Movable:
        if (body.index == state.attached && robot.tool_link() >= 0)
          ws.X_WB[b] = ws.kin.X_WL[robot.tool_link()] * state.X_TO;
        else
          ws.X_WB[b] =
              state.X_WO.empty() ? scene_->movables[body.index].X_WO : state.X_WO[body.index];
        break;
    }
    ws.box_W[b] = world_box(box_local_[b], ws.X_WB[b]);
  }
}

const std::vector<std::pair<int, int>>& ScenePairEngine::prepare(const SceneState& state,
                                                                 PairSet set, BaseWorkspace& ws,
                                                                 bool sorted) const {
  pose_bodies(state, ws);
  const auto& list = pair_list(set, state, ws);
  ws.order.resize(list.size());
  for (std::size_t i = 0; i < list.size(); ++i)
    ws.order[i] = {static_cast<int>(i), ws.box_W[list[i].first].distance(ws.box_W[list[i].second])};
  if (sorted)
    std::sort(ws.order.begin(), ws.order.end(),
              [](const BaseWorkspace::Candidate& x, const BaseWorkspace::Candidate& y) {
                return x.lower_bound < y.lower_bound ||
                       (x.lower_bound == y.lower_bound && x.pair < y.pair);
              });
  return list;
}

void ScenePairEngine::all_distances(const SceneState& state, PairSet set, double max_distance,
                                    Workspace& workspace, std::vector<PairDistance>& out) const {
  auto& ws = static_cast<BaseWorkspace&>(workspace);
  out.clear();
  const auto& list = prepare(state, set, ws, false);
  const QueryRequest request = QueryRequest::exact().with_cutoff(max_distance);
  for (const BaseWorkspace::Candidate& c : ws.order) {
    if (c.lower_bound > max_distance) continue;
    const auto [a, b] = list[c.pair];
    const DistanceResult r = pair_distance(pair_key(a, b), a, b, request, ws);
    if (r.beyond_cutoff || !r.has_points) continue;
    out.push_back({a, b, r.distance, r.p_W, r.q_W, r.intersecting});
  }
}

MinimumDistance ScenePairEngine::minimum_distance(const SceneState& state, PairSet set,
                                                  const QueryRequest& request,
                                                  Workspace& workspace) const {
  auto& ws = static_cast<BaseWorkspace&>(workspace);
  const auto& list = prepare(state, set, ws, true);
  MinimumDistance m;
  m.pairs_total = static_cast<int>(list.size());
  DistanceResult& best = m.result;
  auto take = [&](const DistanceResult& r, int a, int b) {
    best.has_points = true;
    best.p_W = r.p_W;
    best.q_W = r.q_W;
    best.triangle_a = r.triangle_a;
    best.triangle_b = r.triangle_b;
    m.body_a = a;
    m.body_b = b;
  };
  switch (request.mode) {
    case QueryMode::Exact: {
      double upper = kInf;
      for (const BaseWorkspace::Candidate& c : ws.order) {
        if (c.lower_bound >= upper) break;  // sorted: every later pair is at least as far
        const auto [a, b] = list[c.pair];
        ++m.pairs_tested;
        const DistanceResult r =
            pair_distance(pair_key(a, b), a, b, request.with_cutoff(upper), ws);
        if (r.beyond_cutoff || !(r.distance < upper)) continue;
        upper = r.distance;
        take(r, a, b);
        if (upper == 0) break;
      }
      best.distance = upper;
      best.intersecting = upper == 0;
      best.at_least_threshold = upper >= request.threshold;
      break;
    }
    case QueryMode::Bounded: {
      // Every pair must be >= threshold; the first one below it decides.
      double lower = kInf;
      for (const BaseWorkspace::Candidate& c : ws.order) {
        if (c.lower_bound >= request.threshold) {
          lower = std::min(lower, c.lower_bound);
          break;
        }
        const auto [a, b] = list[c.pair];
        ++m.pairs_tested;
        const DistanceResult r = pair_distance(pair_key(a, b), a, b, request, ws);
        if (!r.at_least_threshold) {
          best = r;
          m.body_a = a;
          m.body_b = b;
          return m;
        }
        lower = std::min(lower, r.distance);
      }
      best.at_least_threshold = true;
      best.distance = lower;
      break;
    }
    case QueryMode::LowerBound: {
      // upper: the closest real pair so far. Each pair is pruned against it, so every pair's L
      // is >= upper_final - eps; their minimum is certified and within eps of the truth.
      const double eps = request.tolerance;
      double upper = kInf, lower = kInf;
      for (const BaseWorkspace::Candidate& c : ws.order) {
        if (c.lower_bound >= upper - eps) {
          lower = std::min(lower, c.lower_bound);
          break;
        }
        const auto [a, b] = list[c.pair];
        ++m.pairs_tested;
        const DistanceResult r =
            pair_distance(pair_key(a, b), a, b, request.with_cutoff(upper), ws);
        lower = std::min(lower, r.distance);
        if (r.has_points) {
          const double real = (r.q_W - r.p_W).norm();
          if (real < upper) {
            upper = real;
            take(r, a, b);
          }
        }
        // A real pair within eps: 0 is a certified lower bound within eps of the minimum, and
        // no further pair can improve on it.
        if (lower == 0 || upper <= eps) {
          lower = 0;
          break;
        }
      }
      best.distance = std::max(0.0, lower);
      best.intersecting = upper == 0;
      best.at_least_threshold = best.distance >= request.threshold;
      break;
    }
  }
  return m;
}

bool ScenePairEngine::in_collision(const SceneState& state, PairSet set,
                                   Workspace& workspace) const {
  auto& ws = static_cast<BaseWorkspace&>(workspace);
  const auto& list = prepare(state, set, ws, false);
  for (const BaseWorkspace::Candidate& c : ws.order) {
    if (c.lower_bound > 0) continue;
    const auto [a, b] = list[c.pair];
    if (pair_collide(a, b, ws)) return true;
  }
  return false;
}

}  // namespace attache::proximity
