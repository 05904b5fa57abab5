#include "planner/motion/motion_bounds.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>

#include "planner/motion/recent_kinematics.h"

namespace attache::motion {

namespace {

/// Distance of p from the line through the origin with unit direction a.
double axis_distance(const Vec3& p, const Vec3& a) {
  return (p - a * a.dot(p)).norm();
}

/// Bodies with at most this many vertices keep them as their hull points; larger meshes are
/// replaced by the 8 corners of their bounding box in the link frame (a looser hull, but radii
/// at a configuration then cost 8 points per body and joint).
constexpr std::size_t kMaxExactHullPoints = 16;

/// [m] Added to every radius computed at a configuration: rounding in the forward kinematics
/// and the distance computation is ~1e-15 m; this keeps R an upper bound with a wide margin.
constexpr double kRadiusSlack = 1e-9;

std::vector<Vec3> hull_points(const std::vector<Vec3>& points) {
  if (points.size() <= kMaxExactHullPoints) return points;
  Aabb box;
  for (const Vec3& p : points) box.extend(p);
  std::vector<Vec3> corners;
  for (int c = 0; c < 8; ++c) {
    corners.emplace_back(c & 1 ? box.max.x() : box.min.x(), c & 2 ? box.max.y() : box.min.y(),
                         c & 4 ? box.max.z() : box.min.z());
  }
  return corners;
}

/// max over t in [0, 1] of min(r_a + t s, r_b + (1 - t) s): the largest radius a segment can
/// reach when it starts at r_a, ends at r_b and changes by at most s over its length (at a
/// uniform rate). r_b < 0: only the start is known.
double largest_radius_on_segment(double r_a, double r_b, double s) {
  if (r_b < 0) return r_a + s;
  if (!(s > 0)) return std::min(r_a, r_b);
  const double t = std::clamp((r_b - r_a + s) / (2 * s), 0.0, 1.0);
  return std::min(r_a + t * s, r_b + (1 - t) * s);
}

/// Rows of radii and speeds computed at the configurations a thread evaluated last, per
/// MotionBounds (its RecentKinematics owner key, never reused). A segment is certified in each
/// geometry group of a query in turn — the static group and one dynamic factor per movable, the
/// movables' factors sharing one MotionBounds — and every group computed the radii and speeds
/// of the same bodies at the same ends and midpoints again (tables queries of bench_motion: 53 %
/// of the radius rows were repeats). Every row depends on its own body, q (and dq) alone, so a
/// row taken from here is the one the computation gives, bit for bit.
struct RecentPoint {
  std::uint64_t owner = 0;  ///< 0: empty (owners start at 1)
  Eigen::VectorXd q;
  RadiusTable R;  ///< rows with have_R set are radii_at's rows at q
  std::vector<char> have_R;
  Eigen::VectorXd dq;  ///< the velocity the rows of V are for
  Eigen::VectorXd V;   ///< rows with have_V set are speeds at q for dq
  std::vector<char> have_V;
};

/// Entries per thread: a group's bisection evaluates several midpoints before the next group
/// evaluates the same ones.
constexpr int kRecentPoints = 16;

/// This thread's entry of `owner` for exactly q; a fresh one (no rows) in the oldest slot if
/// none. Valid until the thread's next call.
RecentPoint& recent_point(std::uint64_t owner, const Eigen::VectorXd& q, int slots, int dof) {
  thread_local std::array<RecentPoint, kRecentPoints> entries;
  thread_local int next = 0;
  for (RecentPoint& e : entries) {
    if (e.owner == owner && RecentKinematics::same_configuration(e.q, q)) return e;
  }
  RecentPoint& e = entries[next];
  next = (next + 1) % kRecentPoints;
  e.owner = owner;
  e.q = q;
  e.R.resize(slots, dof);
  e.have_R.assign(slots, 0);
  e.dq.resize(0);
  e.V.resize(slots);
  e.have_V.assign(slots, 0);
  return e;
}

}  // namespace

MotionBounds::MotionBounds(const RobotModel& robot, const std::optional<Attachment>& attachment,
                           const TriangleMesh* attached_mesh_O)
    : robot_(robot), attachment_(attachment), kinematics_owner_(RecentKinematics::new_owner()) {
  const int n_links = static_cast<int>(robot.links().size());
  link_radii_ = Eigen::MatrixXd::Zero(n_links, robot.dof());
  for (int l = 0; l < n_links; ++l) {
    const auto& vertices = robot.links()[l].collision_L.vertices();
    if (!vertices.empty()) link_radii_.row(l) = radii_for(l, vertices).transpose();
  }
  attached_radii_ = Eigen::VectorXd::Zero(robot.dof());
  if (attachment_) {
    assert(attached_mesh_O && attachment_->link >= 0 && attachment_->link < n_links);
    std::vector<Vec3> points_L;
    points_L.reserve(attached_mesh_O->num_vertices());
    for (const Vec3& v : attached_mesh_O->vertices()) points_L.push_back(attachment_->X_LO * v);
    if (!points_L.empty()) attached_radii_ = radii_for(attachment_->link, points_L);
  }
  for (int l = 0; l < n_links; ++l) add_slot(l, robot.links()[l].collision_L.vertices());
  range_weights_ = RadiusTable::Zero(n_links + 1, robot.dof());
  range_weights_.topRows(n_links) = link_radii_;
  if (attachment_) {
    std::vector<Vec3> points_L;
    for (const Vec3& v : attached_mesh_O->vertices()) points_L.push_back(attachment_->X_LO * v);
    add_slot(attachment_->link, points_L);
    range_weights_.row(n_links) = attached_radii_.transpose();
  } else {
    add_slot(-1, {});
  }
}

void MotionBounds::add_slot(int link, const std::vector<Vec3>& points_L) {
  Slot slot;
  slot.link = link;
  slot.hull_L = hull_points(points_L);
  for (int l = link; l >= 0 && robot_.links()[l].parent_joint >= 0;) {
    const int j = robot_.links()[l].parent_joint;
    if (robot_.joints()[j].q_index >= 0) slot.chain.push_back(j);
    l = robot_.joints()[j].parent_link;
  }
  slots_.push_back(std::move(slot));
}

int MotionBounds::slot(const BodyId& body) const {
  switch (body.kind) {
    case BodyKind::Link:
      return body.index;
    case BodyKind::Attached:
      return attachment_ ? static_cast<int>(robot_.links().size()) : -1;
    case BodyKind::Static:
    case BodyKind::Movable:
      break;
  }
  return -1;
}

void MotionBounds::radii_at(const Eigen::VectorXd& q, KinematicsData& kin, RadiusTable& R,
                            const std::vector<int>* slots) const {
  // Distances from axes do not depend on where the robot stands: the identity root will do.
  // The groups of a query evaluate the same configurations in turn (RecentKinematics).
  kin = RecentKinematics::get(kinematics_owner_, robot_, Isometry3::Identity(), q);
  // Rows left out keep the whole-range weights, which bound the radii everywhere: a body missing
  // from `slots` costs looser bounds, never an unsound one.
  R = range_weights_;
  RecentPoint& recent = recent_point(kinematics_owner_, q, num_slots(), robot_.dof());
  const int n_rows = slots ? static_cast<int>(slots->size()) : num_slots();
  for (int row = 0; row < n_rows; ++row) {
    const int b = slots ? (*slots)[row] : row;
    if (!recent.have_R[b]) {
      radii_row(b, kin, recent.R);
      recent.have_R[b] = 1;
    }
    R.row(b) = recent.R.row(b);
  }
}

void MotionBounds::radii_row(int b, const KinematicsData& kin, RadiusTable& R) const {
  const Slot& slot = slots_[b];
  R.row(b).setZero();
  if (slot.hull_L.empty()) return;
  Vec3 points_W[kMaxExactHullPoints];
  const Isometry3& X_WL = kin.X_WL[slot.link];
  const std::size_t n = slot.hull_L.size();
  for (std::size_t i = 0; i < n; ++i) points_W[i] = X_WL * slot.hull_L[i];
  for (int j : slot.chain) {
    const Joint& joint = robot_.joints()[j];
    const int k = joint.q_index;
    if (joint.type != JointType::Revolute) {
      R(b, k) = range_weights_(b, k);
      continue;
    }
    // The child frame holds the joint's axis at its origin (kinematics.cpp).
    const Isometry3& X_WC = kin.X_WL[joint.child_link];
    const Vec3 a = (X_WC.linear() * joint.axis_J).normalized();
    const Vec3 o = X_WC.translation();
    // Squared distances, one square root: this loop is most of the bound's cost.
    double r2 = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 d = points_W[i] - o;
      r2 = std::max(r2, (d - a * a.dot(d)).squaredNorm());
    }
    R(b, k) = std::min(std::sqrt(r2) + kRadiusSlack, range_weights_(b, k));
  }
}

void MotionBounds::segment_weights(const RadiusTable& R_a, const RadiusTable* R_b,
                                   const Eigen::VectorXd& abs_dq, RadiusTable& W,
                                   const std::vector<int>* slots) const {
  W = range_weights_;  // rows left out: the weights that hold everywhere (as in radii_at)
  const int n_rows = slots ? static_cast<int>(slots->size()) : num_slots();
  for (int row = 0; row < n_rows; ++row) {
    const int b = slots ? (*slots)[row] : row;
    W.row(b).setZero();
    // Distal joints first: S is how far the body's points can move relative to the next
    // joint's axis, from the weights already bounded.
    double s = 0;
    for (int j : slots_[b].chain) {
      const int k = robot_.joints()[j].q_index;
      const double range = range_weights_(b, k);
      double w = range;
      if (robot_.joints()[j].type == JointType::Revolute) {
        const double r_b = R_b ? (*R_b)(b, k) : -1.0;
        w = std::min(range, largest_radius_on_segment(R_a(b, k), r_b, s));
      }
      W(b, k) = w;
      s += w * abs_dq[k];
    }
  }
}

void MotionBounds::speeds_at(const KinematicsData& kin, const Eigen::VectorXd& dq,
                             Eigen::VectorXd& V, const std::vector<int>* slots) const {
  // Rows left out: no speed bound (the weight sums then decide, as in radii_at).
  V.setConstant(num_slots(), kNoSpeedBound);
  const int n_rows = slots ? static_cast<int>(slots->size()) : num_slots();
  for (int row = 0; row < n_rows; ++row) {
    const int b = slots ? (*slots)[row] : row;
    V[b] = speed_row(b, kin, dq);
  }
}

double MotionBounds::speed_row(int b, const KinematicsData& kin, const Eigen::VectorXd& dq) const {
  const Slot& slot = slots_[b];
  if (slot.hull_L.empty()) return 0;
  // v(p) = Ω × p + c: Ω = Σ a_j dq_j, c = Σ (o_j × a_j) dq_j (+ a_j dq_j when prismatic).
  Vec3 omega = Vec3::Zero(), c = Vec3::Zero();
  for (int j : slot.chain) {
    const Joint& joint = robot_.joints()[j];
    const Isometry3& X_WC = kin.X_WL[joint.child_link];
    const Vec3 a = (X_WC.linear() * joint.axis_J).normalized();
    const double rate = dq[joint.q_index];
    if (joint.type == JointType::Revolute) {
      omega += rate * a;
      c += rate * X_WC.translation().cross(a);
    } else {
      c += rate * a;
    }
  }
  const Isometry3& X_WL = kin.X_WL[slot.link];
  double v2 = 0;
  for (const Vec3& p_L : slot.hull_L) {
    v2 = std::max(v2, (omega.cross(X_WL * p_L) + c).squaredNorm());
  }
  return std::sqrt(v2) + kRadiusSlack;
}

void MotionBounds::segment_rates(const RadiusTable& W, const Eigen::VectorXd& abs_dq,
                                 const Eigen::VectorXd& V_a, const Eigen::VectorXd* V_b,
                                 Eigen::VectorXd& lambda, const std::vector<int>* slots) const {
  lambda.setConstant(num_slots(), kNoSpeedBound);  // rows left out: no bound
  const int n_rows = slots ? static_cast<int>(slots->size()) : num_slots();
  for (int row = 0; row < n_rows; ++row) {
    const int b = slots ? (*slots)[row] : row;
    const std::vector<int>& chain = slots_[b].chain;
    // Θ for the proximal-most joint is the sum over the whole chain; walking distal first,
    // Θ_j = total - (revolute |Δq| strictly distal to j).
    double theta_total = 0;
    for (int j : chain) {
      if (robot_.joints()[j].type == JointType::Revolute)
        theta_total += abs_dq[robot_.joints()[j].q_index];
    }
    double s = 0, distal_turn = 0, growth = 0, sum = 0;
    for (int j : chain) {
      const int k = robot_.joints()[j].q_index;
      const double theta = theta_total - distal_turn;
      growth += abs_dq[k] * (s + theta * W(b, k));
      s += W(b, k) * abs_dq[k];
      if (robot_.joints()[j].type == JointType::Revolute) distal_turn += abs_dq[k];
    }
    sum = s;
    const double speed = largest_radius_on_segment(V_a[b], V_b ? (*V_b)[b] : -1.0, growth);
    lambda[b] = std::min(sum, speed);
  }
}

void MotionBounds::edge_point(const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                              KinematicsData& kin, EdgePointBounds& out,
                              const std::vector<int>* slots) const {
  radii_at(q, kin, out.R, slots);
  // The speeds for this dq at q: other groups certify the same segment (RecentPoint).
  RecentPoint& recent = recent_point(kinematics_owner_, q, num_slots(), robot_.dof());
  if (!RecentKinematics::same_configuration(recent.dq, dq)) {
    recent.dq = dq;
    std::fill(recent.have_V.begin(), recent.have_V.end(), 0);
  }
  out.V.setConstant(num_slots(), kNoSpeedBound);
  const int n_rows = slots ? static_cast<int>(slots->size()) : num_slots();
  for (int row = 0; row < n_rows; ++row) {
    const int b = slots ? (*slots)[row] : row;
    if (!recent.have_V[b]) {
      recent.V[b] = speed_row(b, kin, dq);
      recent.have_V[b] = 1;
    }
    out.V[b] = recent.V[b];
  }
}

void MotionBounds::sub_segment(const EdgePointBounds& start, const EdgePointBounds& end,
                               const Eigen::VectorXd& abs_dq_edge, double share,
                               SubSegmentBounds& out, const std::vector<int>* slots) const {
  out.abs_dq = share * abs_dq_edge;
  segment_weights(start.R, &end.R, out.abs_dq, out.W, slots);
  const Eigen::VectorXd V_start = share * start.V;
  const Eigen::VectorXd V_end = share * end.V;
  segment_rates(out.W, out.abs_dq, V_start, &V_end, out.rates, slots);
}

void MotionBounds::bisect(const EdgePointBounds& at_t0, const EdgePointBounds& at_mid,
                          const EdgePointBounds& at_t1, const Eigen::VectorXd& abs_dq_edge,
                          double t0, double t1, SubSegmentBounds& left, SubSegmentBounds& right,
                          const std::vector<int>* slots) const {
  const double share = 0.5 * (t1 - t0);
  sub_segment(at_t0, at_mid, abs_dq_edge, share, left, slots);
  sub_segment(at_mid, at_t1, abs_dq_edge, share, right, slots);
}

Eigen::VectorXd MotionBounds::radii_for(int link, const std::vector<Vec3>& points_L) const {
  // Walk from the link to the root. While only fixed joints were crossed the points are known
  // exactly in the current frame F; past the first actuated joint they are bounded by a ball
  // (centre c fixed in F, radius rho) that contains every position they can take.
  Eigen::VectorXd radii = Eigen::VectorXd::Zero(robot_.dof());
  std::vector<Vec3> points = points_L;
  bool exact = true;
  Vec3 c = Vec3::Zero();
  double rho = 0;
  for (int l = link; robot_.links()[l].parent_joint >= 0;) {
    const Joint& joint = robot_.joints()[robot_.links()[l].parent_joint];
    const Vec3 a = joint.axis_J.normalized();
    if (joint.q_index < 0) {
      if (exact) {
        for (Vec3& p : points) p = joint.X_PJ * p;
      } else {
        c = joint.X_PJ * c;
      }
    } else if (joint.type == JointType::Revolute) {
      // Rotation about the axis through F's origin: a point moves at most its axis distance per
      // radian. The swept set lies in the ball about the axis point nearest the old centre.
      double r = 0;
      Vec3 centre_on_axis;
      if (exact) {
        Aabb box;
        for (const Vec3& p : points) box.extend(p);
        centre_on_axis = a * a.dot(box.center());
        double reach = 0;
        for (const Vec3& p : points) {
          r = std::max(r, axis_distance(p, a));
          reach = std::max(reach, (p - centre_on_axis).norm());
        }
        rho = reach;
        exact = false;
      } else {
        r = axis_distance(c, a) + rho;
        centre_on_axis = a * a.dot(c);
        rho = (c - centre_on_axis).norm() + rho;
      }
      radii[joint.q_index] = r;
      c = joint.X_PJ * centre_on_axis;
    } else {
      // Prismatic: every point translates by |Δq| along a unit axis; the swept set is the ball
      // about the centre of the travel range.
      radii[joint.q_index] = 1.0;
      const double half_range = 0.5 * std::abs(joint.upper - joint.lower);
      const Vec3 shift = a * 0.5 * (joint.lower + joint.upper);
      if (exact) {
        Aabb box;
        for (const Vec3& p : points) box.extend(p);
        const Vec3 m = box.center();
        double reach = 0;
        for (const Vec3& p : points) reach = std::max(reach, (p - m).norm());
        c = m;
        rho = reach;
        exact = false;
      }
      rho += half_range;
      c = joint.X_PJ * (c + shift);
    }
    l = joint.parent_link;
  }
  return radii;
}

std::vector<bool> MotionBounds::chain_mask(const BodyId& body) const {
  std::vector<bool> mask(robot_.dof(), false);
  int link = -1;
  if (body.kind == BodyKind::Link) link = body.index;
  if (body.kind == BodyKind::Attached && attachment_) link = attachment_->link;
  for (int l = link; l >= 0 && robot_.links()[l].parent_joint >= 0;) {
    const Joint& joint = robot_.joints()[robot_.links()[l].parent_joint];
    if (joint.q_index >= 0) mask[joint.q_index] = true;
    l = joint.parent_link;
  }
  return mask;
}

Eigen::VectorXd MotionBounds::body_weights(const BodyId& body) const {
  switch (body.kind) {
    case BodyKind::Link:
      return link_radii_.row(body.index).transpose();
    case BodyKind::Attached:
      assert(attachment_);
      return attached_radii_;
    case BodyKind::Static:
    case BodyKind::Movable:
      break;
  }
  return Eigen::VectorXd::Zero(robot_.dof());
}

Eigen::VectorXd MotionBounds::pair_weights(const BodyPair& pair) const {
  Eigen::VectorXd w = body_weights(pair.a) + body_weights(pair.b);
  const std::vector<bool> mask_a = chain_mask(pair.a), mask_b = chain_mask(pair.b);
  for (int j = 0; j < robot_.dof(); ++j) {
    if (mask_a[j] && mask_b[j]) w[j] = 0;  // moves both bodies rigidly together
  }
  return w;
}

}  // namespace attache::motion
