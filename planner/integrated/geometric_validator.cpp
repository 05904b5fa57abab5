#include "planner/integrated/geometric_validator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#include "core/kinematics.h"
#include "planner/motion/motion_bounds.h"
#include "planner/motion/scene_bodies.h"
#include "proximity/fcl_distance_engine.h"

namespace attache::integrated {
namespace {

using Clock = std::chrono::steady_clock;

/// A budget this small counts as used up (rounding of the consumption sums) [m].
constexpr double kExhausted = 1e-12;

std::string mm(double metres) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f mm", metres * 1000.0);
  return buf;
}

std::string step_label(std::size_t k, const StepGeometry& s) {
  std::string label = "step " + std::to_string(k + 1) + " (" + s.action;
  for (const std::string& a : s.args) label += " " + a;
  return label + ")";
}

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

GeometricValidator::GeometricValidator(std::shared_ptr<const Scene> scene)
    : scene_(std::move(scene)),
      encoding_(*scene_),
      gripper_links_(motion::gripper_links(*scene_->robot)) {
  const RobotModel& robot = *scene_->robot;
  const auto add = [&](const std::string& name, BodyKind kind, int index,
                       const TriangleMesh& mesh) {
    Body b;
    b.name = name;
    b.kind = kind;
    b.index = index;
    b.box_local = mesh.aabb();
    b.mesh = &mesh;
    bodies_.push_back(std::move(b));
  };
  for (std::size_t l = 0; l < robot.links().size(); ++l)
    if (!robot.links()[l].collision_L.empty())
      add(robot.links()[l].name, BodyKind::Link, static_cast<int>(l), robot.links()[l].collision_L);
  for (std::size_t i = 0; i < scene_->statics.size(); ++i)
    if (!scene_->statics[i].mesh_O.empty())
      add(scene_->statics[i].name, BodyKind::Static, static_cast<int>(i),
          scene_->statics[i].mesh_O);
  movable_body_.assign(scene_->movables.size(), -1);
  for (std::size_t i = 0; i < scene_->movables.size(); ++i) {
    if (scene_->movables[i].mesh_O.empty()) continue;
    movable_body_[i] = static_cast<int>(bodies_.size());
    add(scene_->movables[i].name, BodyKind::Movable, static_cast<int>(i),
        scene_->movables[i].mesh_O);
  }
  models_ = std::make_unique<LazyModel[]>(bodies_.size());
  // The held object sits between the fingers: links rigidly joined to (or directly connected
  // with) the tool link touch it by design.
  const int tool = robot.tool_link();
  grips_attached_.assign(bodies_.size(), false);
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    if (bodies_[b].kind != BodyKind::Link || tool < 0) continue;
    const int l = bodies_[b].index;
    grips_attached_[b] = l == tool || robot.adjacent(std::min(l, tool), std::max(l, tool));
  }
}

GeometricValidator::~GeometricValidator() = default;

const proximity::FclMeshModel& GeometricValidator::model(int body) const {
  LazyModel& m = models_[static_cast<std::size_t>(body)];
  std::call_once(m.built, [&] {
    m.model =
        std::make_unique<proximity::FclMeshModel>(*bodies_[static_cast<std::size_t>(body)].mesh);
  });
  return *m.model;
}

std::vector<std::pair<int, int>> GeometricValidator::pairs(int held_movable) const {
  const RobotModel& robot = *scene_->robot;
  const int held = held_movable >= 0 ? movable_body_[held_movable] : -1;
  const int n = static_cast<int>(bodies_.size());
  const auto is_link = [&](int b) { return bodies_[b].kind == BodyKind::Link; };
  const auto is_world = [&](int b) { return !is_link(b) && b != held; };
  std::vector<std::pair<int, int>> out;
  for (int a = 0; a < n; ++a)
    if (is_link(a))
      for (int b = 0; b < n; ++b)
        if (is_world(b)) out.emplace_back(a, b);
  if (held >= 0)
    for (int b = 0; b < n; ++b)
      if (is_world(b)) out.emplace_back(held, b);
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
  return out;
}

GeometricValidation GeometricValidator::validate(const PlanGeometry& plan,
                                                 const std::atomic<bool>* cancel) const {
  const auto t0 = Clock::now();
  GeometricValidation out;
  const Scene& scene = *scene_;
  const RobotModel& robot = *scene.robot;
  const double safety = scene.options.safety_distance;
  const double limit = safety - kTolerance;  // what every pair without an exception keeps
  out.clearance_range_end = limit + kMeasureRange;

  std::vector<Isometry3> world = plan.X_WM_initial;
  std::vector<int> last_place(scene.movables.size(), -1);
  for (std::size_t m = 0; m < scene.movables.size(); ++m)
    last_place[m] = encoding_.initial_place(static_cast<int>(m));
  std::string held_grasp;
  KinematicsData kin(robot);
  std::vector<Isometry3> X_WB(bodies_.size());
  std::vector<Aabb> box_W(bodies_.size());
  // Bodies are posed on demand: a sample usually measures one or two pairs of hundreds.
  std::vector<long> posed_at(bodies_.size(), -1);  // per body: the sample X_WB/box_W are of

  const auto is_gripper = [&](const Body& b) {
    return b.kind == BodyKind::Link &&
           std::find(gripper_links_.begin(), gripper_links_.end(), b.index) != gripper_links_.end();
  };
  const auto fail = [&](std::size_t k, const StepGeometry& s, double t, const std::string& why) {
    out.valid = false;
    out.failed_step = static_cast<int>(k);
    char buf[48];
    std::snprintf(buf, sizeof buf, " t=%.3f s: ", t);
    out.reason = step_label(k, s) + buf + why;
  };

  for (std::size_t k = 0; k < plan.steps.size() && out.valid; ++k) {
    const StepGeometry& s = plan.steps[k];
    if (s.args.size() != 3) {
      fail(k, s, 0, "malformed step");
      break;
    }
    const int m = encoding_.find_movable(s.args[0]);
    const int place = encoding_.find_place(s.args[1]);
    if (m < 0 || place < 0) {
      fail(k, s, 0, "names an object the scene does not have");
      break;
    }
    if (s.status != "success" || s.q.empty()) {
      fail(k, s, 0, "has no trajectory (" + s.status + ": " + s.message + ")");
      break;
    }
    const bool transfer = s.action == "put-down";
    const int last = static_cast<int>(s.q.size()) - 1;
    const int release =
        transfer ? std::min(last, s.release_index >= 0 ? s.release_index : last) : last;
    Isometry3 X_TO = Isometry3::Identity();
    if (transfer) {
      const Grasp* g = scene.movables[m].find_grasp(held_grasp);
      if (g == nullptr) {
        fail(k, s, 0, "puts down '" + s.args[0] + "' but the hand does not hold it");
        break;
      }
      X_TO = g->X_OG.inverse();
    }
    const Vec3 p_start = world[m].translation();
    const Vec3 p_goal =
        s.X_WM_after.size() > static_cast<std::size_t>(m) ? s.X_WM_after[m].translation() : p_start;
    const int support_from = encoding_.places()[last_place[m]].support;
    const int support_to = encoding_.places()[place].support;
    const auto time_at = [&](int i, double f) {
      const double ta = i < static_cast<int>(s.t.size()) ? s.t[i] : 0;
      const double tb = i + 1 < static_cast<int>(s.t.size()) ? s.t[i + 1] : ta;
      return ta + f * (tb - ta);
    };

    /// One stretch with a fixed attachment: its pairs, their motion bounds and margins.
    struct Phase {
      bool attached = false;
      std::vector<std::pair<int, int>> pairs;
      Eigen::MatrixXd W;           ///< per pair: relative motion bound weights (λ = W·|Δq|)
      std::vector<double> budget;  ///< per pair: relative motion left before measuring again
    };
    const auto body_id = [&](int b, bool attached) {
      const Body& body = bodies_[b];
      switch (body.kind) {
        case BodyKind::Link:
          return motion::BodyId{motion::BodyKind::Link, body.index};
        case BodyKind::Movable:
          return attached && body.index == m
                     ? motion::BodyId{motion::BodyKind::Attached, -1}
                     : motion::BodyId{motion::BodyKind::Movable, body.index};
        case BodyKind::Static:
          break;
      }
      return motion::BodyId{motion::BodyKind::Static, body.index};
    };
    const auto make_phase = [&](bool attached) {
      Phase ph;
      ph.attached = attached;
      std::optional<motion::Attachment> att;
      // The held object's points and its frame origin (the contact zone is about the origin).
      std::vector<Vec3> points_O = scene.movables[m].mesh_O.vertices();
      points_O.push_back(Vec3::Zero());
      const TriangleMesh held_points(std::move(points_O), {});
      if (attached) att = motion::Attachment{m, robot.tool_link(), X_TO};
      const motion::MotionBounds bounds(robot, att, attached ? &held_points : nullptr);
      ph.pairs = pairs(attached ? m : -1);
      ph.W.resize(static_cast<Eigen::Index>(ph.pairs.size()), robot.dof());
      for (std::size_t p = 0; p < ph.pairs.size(); ++p)
        ph.W.row(static_cast<Eigen::Index>(p)) =
            bounds
                .pair_weights(
                    {body_id(ph.pairs[p].first, attached), body_id(ph.pairs[p].second, attached)})
                .transpose();
      ph.budget.assign(ph.pairs.size(), 0.0);
      return ph;
    };

    // Poses every body at q and measures the pairs whose budget is used up (all if `all`).
    const auto measure = [&](Phase& ph, const Eigen::VectorXd& q, double t, bool all) -> bool {
      if (cancel != nullptr && cancel->load(std::memory_order_relaxed)) {
        out.valid = false;
        out.cancelled = true;
        out.reason = "validation cancelled";
        return false;
      }
      const bool attached = ph.attached;
      forward_kinematics(robot, scene.X_WR, q, kin);
      const long sample = out.samples++;
      const auto pose = [&](int b) {
        if (posed_at[b] == sample) return;
        posed_at[b] = sample;
        const Body& body = bodies_[b];
        switch (body.kind) {
          case BodyKind::Link:
            X_WB[b] = kin.X_WL[body.index];
            break;
          case BodyKind::Static:
            X_WB[b] = scene.statics[body.index].X_WO;
            break;
          case BodyKind::Movable:
            if (body.index == m)
              X_WB[b] = attached ? kin.X_WL[robot.tool_link()] * X_TO
                                 : (transfer ? s.X_WM_after[m] : world[m]);
            else
              X_WB[b] = world[body.index];
            break;
        }
        box_W[b] = world_box(body.box_local, X_WB[b]);
      };
      std::optional<Vec3> p_O;  // the target's origin, for the contact zone
      for (std::size_t p = 0; p < ph.pairs.size(); ++p) {
        if (!all && ph.budget[p] > kExhausted) continue;
        const auto [ia, ib] = ph.pairs[p];
        pose(ia);
        pose(ib);
        const Body& a = bodies_[ia];
        const Body& b = bodies_[ib];
        const bool a_is_target = a.kind == BodyKind::Movable && a.index == m;
        const bool b_is_target = b.kind == BodyKind::Movable && b.index == m;
        // The pair's rule: its limit, and (held object on its support) the zone it may touch in.
        double pair_limit = limit;
        double in_zone = -1;
        const bool grasped = !attached && is_gripper(a) && b_is_target;
        if (grasped) pair_limit = 0;  // may come closer, but not touch
        if (attached && (a_is_target || b_is_target)) {
          const Body& other = a_is_target ? b : a;
          if (other.kind == BodyKind::Static &&
              (other.index == support_from || other.index == support_to)) {
            if (!p_O) {
              pose(movable_body_[m]);
              p_O = X_WB[movable_body_[m]].translation();
            }
            in_zone = std::max(kContactZone - (*p_O - p_start).norm(),
                               kContactZone - (*p_O - p_goal).norm());
          }
        }
        // Clear while the distance keeps its limit, or (in the zone) until the object leaves it.
        const auto budget_for = [&](double d) { return std::max(in_zone, d - pair_limit); };
        const double lb = box_W[ia].distance(box_W[ib]);
        if (budget_for(lb) >= kMeasureRange) {
          ph.budget[p] = budget_for(lb);
          ++out.pair_aabb_skips;
          continue;
        }
        const proximity::DistanceResult r = model(ia).distance(
            X_WB[ia], model(ib), X_WB[ib],
            proximity::QueryRequest::exact().with_cutoff(pair_limit + kMeasureRange));
        ++out.pair_distances;
        const double d = std::max(lb, r.distance);
        ph.budget[p] = budget_for(d);
        if (in_zone >= 0) continue;  // touching allowed here
        if (grasped) {
          if (r.intersecting) {
            fail(k, s, t, a.name + " touches " + b.name + " it grasps or released");
            return false;
          }
          continue;
        }
        if (!r.beyond_cutoff) out.min_clearance = std::min(out.min_clearance, d);
        if (r.intersecting || d < limit) {
          fail(k, s, t,
               a.name + " and " + b.name +
                   (r.intersecting ? " collide" : " are " + mm(d) + " apart") +
                   " (safety distance " + mm(safety) + ")");
          return false;
        }
      }
      return true;
    };

    // Walks the waypoints [from, to] of one phase: everything measured at `from`, then each pair
    // again where its budget runs out (samples at least kMaxPointStep apart), and the pairs
    // whose budget ran out since the last sample at `to`.
    const auto walk = [&](Phase& ph, int from, int to) -> bool {
      if (!measure(ph, s.q[from], time_at(from, 0), true)) return false;
      const Eigen::Index n_pairs = ph.W.rows();
      int i = from;
      double f = 0;          // position in segment i (waypoint i → i + 1)
      double travelled = 0;  // largest pair motion since the last sample
      int rate_of = -1;      // the segment `rate` is for (several samples share a segment)
      Eigen::VectorXd rate;  // per pair, per unit of segment
      double rate_max = 0;
      while (i < to) {
        if (rate_of != i) {
          rate = ph.W * (s.q[i + 1] - s.q[i]).cwiseAbs();
          rate_max = n_pairs > 0 ? rate.maxCoeff() : 0.0;
          rate_of = i;
        }
        if (!(rate_max > 0)) {
          ++i, f = 0;
          continue;
        }
        if (f == 0) out.dense_samples += static_cast<long>(std::ceil(rate_max / kMaxPointStep));
        // Where in this segment the minimum step is done and the first budget runs out.
        const double f_min = f + std::max(0.0, kMaxPointStep - travelled) / rate_max;
        double f_budget = 1.0;
        for (Eigen::Index p = 0; p < n_pairs; ++p)
          if (rate[p] > 0)
            f_budget = std::min(
                f_budget, f + std::max(0.0, ph.budget[static_cast<std::size_t>(p)]) / rate[p]);
        const double f_next = std::max(f_min, f_budget);
        const double df = std::min(1.0, f_next) - f;
        for (Eigen::Index p = 0; p < n_pairs; ++p)
          ph.budget[static_cast<std::size_t>(p)] -= df * rate[p];
        if (f_next < 1.0) {
          f = f_next;
          travelled = 0;
          if (!measure(ph, s.q[i] + f * (s.q[i + 1] - s.q[i]), time_at(i, f), false)) return false;
        } else {
          travelled += df * rate_max;
          ++i, f = 0;
        }
      }
      const bool pending =
          std::any_of(ph.budget.begin(), ph.budget.end(), [](double b) { return b <= kExhausted; });
      return !pending || measure(ph, s.q[to], time_at(std::max(from, to - 1), 1.0), false);
    };

    bool ok = true;
    if (transfer) {
      Phase carried = make_phase(true);
      ok = walk(carried, 0, release);
      if (ok && release < last) {
        Phase retreat = make_phase(false);
        ok = walk(retreat, release, last);
      }
    } else {
      Phase reach = make_phase(false);
      ok = walk(reach, 0, last);
    }
    if (!ok) break;

    // The world as this step leaves it.
    if (s.X_WM_after.size() == world.size()) world = s.X_WM_after;
    held_grasp = s.held_grasp_after;
    if (transfer) last_place[m] = place;
  }
  out.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return out;
}

}  // namespace attache::integrated
