#pragma once
// Upper bounds on how far any point of a body can travel along a straight joint-space segment
// (Schwarzer, Saha & Latombe 2005): λ(q_a, q_b) = Σ_j w_j |q_b,j - q_a,j|, where w_j bounds the
// distance of the body's points from the axis of joint j over the whole joint range (revolute) or
// is 1 (prismatic). For a pair of bodies the weights are those of the *relative* motion: joints
// both bodies hang from move them rigidly together and contribute nothing.
//
// Configuration-dependent bounds (radii_at, segment_weights) replace the whole-range w_j by a
// bound that holds along one segment only, from the radii at the segment's ends. Why they are
// exact (docs/motion.md, "Configuration-dependent motion bounds"):
//
//  1. A point p of body B moves, while the joints move along q(t) = q_a + t (q_b - q_a), at
//     speed |dp/dt| <= Σ_j d_j(p, q(t)) |Δq_j| (d_j: distance of p from the axis of revolute
//     joint j at q(t); 1 for a prismatic joint), so if W_j >= d_j(p, q(t)) for all t in [0, 1],
//     p moves at most t λ from q_a and (1 - t) λ to q_b, λ = Σ_j W_j |Δq_j| — what the
//     certifier's two-end test needs (edge_certifier.h).
//  2. d_j(p, q) depends only on the joints between j and B (joint j's own rotation keeps the
//     distance). In the frame of joint j's child link, p moves at most t S_j from q_a and
//     (1 - t) S_j to q_b, S_j = Σ_{k distal to j on B's chain} W_k |Δq_k| (by 1, for the shorter
//     chain), and the axis is fixed there, so d_j(p, q(t)) <= min(R_j(q_a) + t S_j,
//     R_j(q_b) + (1 - t) S_j), R_j(q) >= max_p d_j(p, q). Its maximum over t is W_j.
//  3. The distal-most actuated joint of B's chain has S = 0 (its radius is constant); the
//     recursion runs from there towards the root. R_j(q) is the largest distance from the axis
//     of a few points whose convex hull contains the body (distance from a line is convex, so
//     the maximum over the hull is at a vertex). Every W_j is also capped by the whole-range w_j,
//     which holds everywhere.
//  4. Σ_j W_j |Δq_j| loses the directions (triangle inequality over the joints). The velocity
//     itself, v(t) = Σ_j u_j(t) Δq_j with u_j = a_j × (p - o_j) (a_j for a prismatic joint),
//     changes little on a short segment: in joint j's child frame u_j changes by at most the
//     motion of p there (t S_j), and that frame turns by at most t Θ_j, Θ_j = Σ of |Δq_k| over
//     the revolute joints from the root to j (inclusive), which moves |u_j| <= W_j by at most
//     t Θ_j W_j. So |v(t)| <= |v(0)| + t G and <= |v(1)| + (1 - t) G with
//     G = Σ_j |Δq_j| (S_j + Θ_j W_j), and |v| at the ends is exact up to the hull (speeds_at).
//     G shrinks with |Δq|², |v| with |Δq|: the speed bound wins on the short halves of a
//     bisection.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/kinematics.h"
#include "core/robot_model.h"
#include "planner/motion/clearance_model.h"

namespace attache::motion {

/// Radii or weights of every moving body: row = body slot (MotionBounds::slot), column =
/// configuration coordinate.
using RadiusTable = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// What speeds_at and segment_rates hold for a body left out of their `slots` subset: no bound.
/// Finite, so that the sum of two, scaling by a share of an edge and min(V_a + t G,
/// V_b + (1 - t) G) stay finite; far above any weight sum, which then decides the pair's λ.
inline constexpr double kNoSpeedBound = 1e100;

/// What a bisection keeps of one evaluated configuration q(t) = q_a + t dq of an edge
/// (MotionBounds::edge_point): radii there and point speeds for the whole edge's dq.
struct EdgePointBounds {
  RadiusTable R;      ///< radii about the joint axes (MotionBounds::radii_at)
  Eigen::VectorXd V;  ///< point speeds for the edge's dq (MotionBounds::speeds_at)
};

/// Per-body bounds of one sub-segment of an edge (MotionBounds::bisect).
struct SubSegmentBounds {
  Eigen::VectorXd abs_dq;  ///< |Δq| of the sub-segment
  RadiusTable W;           ///< body weights along it (segment_weights)
  Eigen::VectorXd rates;   ///< per-body λ (segment_rates: min of W · abs_dq and the speed bound)
};

/// Per-body motion radii of one robot, optionally with an attached object. Immutable,
/// thread-safe.
class MotionBounds {
 public:
  /// Precondition: attachment (if any) refers to a link of `robot`; `attached_mesh_O` is the
  /// attached object's mesh in its own frame O.
  MotionBounds(const RobotModel& robot, const std::optional<Attachment>& attachment = std::nullopt,
               const TriangleMesh* attached_mesh_O = nullptr);

  /// Weights w (size dof) for a body: λ = w · |Δq|. Static and movable bodies have w = 0.
  Eigen::VectorXd body_weights(const BodyId& body) const;

  /// Weights of the pair's relative motion (see file comment).
  Eigen::VectorXd pair_weights(const BodyPair& pair) const;

  /// Robot link radii: row = link index, column = configuration coordinate.
  const Eigen::MatrixXd& link_radii() const { return link_radii_; }

  const RobotModel* robot_model() const { return &robot_; }

  /// Rows of a RadiusTable: one per robot link (slot = link index), then the attached object.
  int num_slots() const { return static_cast<int>(slots_.size()); }
  /// Row of a body in radius tables, or -1 for bodies that do not move (static, movable).
  int slot(const BodyId& body) const;
  /// Whole-range weights as a table (row slot(b) = body_weights(b)).
  const RadiusTable& range_weights() const { return range_weights_; }

  /// Radii at configuration q: R(slot, j) >= the distance of every point of the body from the
  /// axis of configuration coordinate j at q (revolute joints on the body's chain; 1 for
  /// prismatic ones, 0 off the chain), at most the whole-range weight. `kin`: scratch made from
  /// this robot. R is resized. `slots`: if given, only these rows are computed; the rest hold the
  /// whole-range weights (range_weights()), which bound them everywhere, so a body missing from
  /// `slots` loosens bounds but never breaks them. Rows this thread computed at exactly this q
  /// (bitwise) with this MotionBounds lately are taken over, bit for bit (a segment is certified
  /// in each geometry group of a query in turn).
  void radii_at(const Eigen::VectorXd& q, KinematicsData& kin, RadiusTable& R,
                const std::vector<int>* slots = nullptr) const;

  /// Speeds at the configuration of the last radii_at(kin): V[slot] >= |dp/dt| of every point
  /// of the body when the joints move at velocity dq (the rows `slots`, others kNoSpeedBound). The
  /// velocity field of a rigid body is affine in the point, so its norm is largest at a hull point.
  void speeds_at(const KinematicsData& kin, const Eigen::VectorXd& dq, Eigen::VectorXd& V,
                 const std::vector<int>* slots = nullptr) const;

  /// Uniform-rate bounds per body for a segment with body weights W (segment_weights) and
  /// |Δq| = abs_dq: lambda[slot] = min(W.row(slot) · abs_dq, the speed bound), the speed bound
  /// being the largest of min(V_a + t G, V_b + (1 - t) G) over t, with G bounding how much the
  /// velocity of a point can change along the segment (file comment, 4). V_a, V_b: speeds_at
  /// the ends for the segment's own dq; V_b == nullptr: only the start is known. Rows not in
  /// `slots` hold kNoSpeedBound.
  void segment_rates(const RadiusTable& W, const Eigen::VectorXd& abs_dq,
                     const Eigen::VectorXd& V_a, const Eigen::VectorXd* V_b,
                     Eigen::VectorXd& lambda, const std::vector<int>* slots = nullptr) const;

  /// Radii and speeds (for the edge's whole dq) at configuration q of an edge, into `out`. Rows
  /// computed lately at exactly this q and dq are taken over, as in radii_at.
  void edge_point(const Eigen::VectorXd& q, const Eigen::VectorXd& dq, KinematicsData& kin,
                  EdgePointBounds& out, const std::vector<int>* slots = nullptr) const;

  /// Bounds of the sub-segment [q(t0), q(t1)] of an edge q(t) = q_a + t dq, |dq| = abs_dq_edge,
  /// from edge_point() at its start and end: every point of body B (slot b) moves, at a uniform
  /// rate, at most out.rates[b] along it (no more than out.rates[b] |t' - t| / (t1 - t0)
  /// between any q(t), q(t') of it), and at most out.W.row(b) · out.abs_dq. share = t1 - t0:
  /// the ends' speeds scale with it (they are linear in dq). What certify() uses for each half
  /// of a bisection; `slots` as for radii_at.
  void sub_segment(const EdgePointBounds& start, const EdgePointBounds& end,
                   const Eigen::VectorXd& abs_dq_edge, double share, SubSegmentBounds& out,
                   const std::vector<int>* slots = nullptr) const;

  /// Both halves of the bisection of the sub-segment [q(t0), q(t1)] of an edge at its midpoint
  /// t_m, from edge_point() at q(t0), q(t_m) and q(t1): left = [t0, t_m], right = [t_m, t1]
  /// (sub_segment with share (t1 - t0) / 2 each).
  void bisect(const EdgePointBounds& at_t0, const EdgePointBounds& at_mid,
              const EdgePointBounds& at_t1, const Eigen::VectorXd& abs_dq_edge, double t0,
              double t1, SubSegmentBounds& left, SubSegmentBounds& right,
              const std::vector<int>* slots = nullptr) const;

  /// Weights that hold along the whole straight segment between two configurations with radii
  /// R_a and R_b and |q_b - q_a| = abs_dq (file comment): λ_B = W.row(slot(B)) · abs_dq bounds
  /// how far any point of B moves, at a uniform rate, along it. R_b == nullptr: weights that hold
  /// on every segment from the configuration of R_a with that |Δq|. Never above the whole-range
  /// weights. W is resized; `slots` as for radii_at (rows left out: the whole-range weights).
  void segment_weights(const RadiusTable& R_a, const RadiusTable* R_b,
                       const Eigen::VectorXd& abs_dq, RadiusTable& W,
                       const std::vector<int>* slots = nullptr) const;

 private:
  /// A moving body as the configuration-dependent bounds see it.
  struct Slot {
    int link = -1;             ///< the link whose frame the points are fixed in
    std::vector<Vec3> hull_L;  ///< points whose convex hull contains the body, in that frame
    std::vector<int> chain;    ///< actuated joints of the link's chain, distal first
  };
  void add_slot(int link, const std::vector<Vec3>& points_L);
  /// Row b of radii_at() at the configuration of `kin`, into R.row(b).
  void radii_row(int b, const KinematicsData& kin, RadiusTable& R) const;
  /// Entry b of speeds_at() at the configuration of `kin` for velocity dq.
  double speed_row(int b, const KinematicsData& kin, const Eigen::VectorXd& dq) const;

  /// Radii of a point set rigidly fixed in `link`'s frame, given as the maximum distance of the
  /// points from the link origin (`reach`) and the points themselves (for the exact case).
  Eigen::VectorXd radii_for(int link, const std::vector<Vec3>& points_L) const;
  /// Configuration coordinates on the root→link chain.
  std::vector<bool> chain_mask(const BodyId& body) const;

  const RobotModel& robot_;
  std::optional<Attachment> attachment_;
  Eigen::MatrixXd link_radii_;
  Eigen::VectorXd attached_radii_;
  std::vector<Slot> slots_;
  RadiusTable range_weights_;
  /// RecentKinematics key of the identity-rooted kinematics radii_at() uses.
  std::uint64_t kinematics_owner_;
};

}  // namespace attache::motion
