#include "core/inverse_kinematics.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <random>

namespace attache {

namespace {

/// Levenberg–Marquardt damping schedule (Nielsen-style: shrink after a good step, grow after a
/// rejected one). The floor keeps J J^T + lambda I well conditioned at singular configurations.
constexpr double kInitialDamping = 1e-3;
constexpr double kMinDamping = 1e-12;
constexpr double kMaxDamping = 1e6;
constexpr double kDampingDecrease = 0.2;
constexpr double kDampingIncrease = 8.0;
/// Largest joint step per iteration [rad or m]; keeps the linearisation honest far from a solution.
constexpr double kMaxStep = 0.6;
/// An attempt is abandoned when the error fails to shrink by this factor over kStallWindow
/// iterations: it has run into a joint limit or a local minimum, and a restart is cheaper.
constexpr int kStallWindow = 12;
constexpr double kStallFactor = 0.95;
/// A joint origin closer than this to the previous revolute axis counts as lying on it [m].
constexpr double kOnAxisTolerance = 1e-12;

/// The root→tool chain of actuated joints with the fixed transforms between them folded in,
/// so each iteration is a handful of small products and no tree walk.
struct Chain {
  struct Element {
    Isometry3 X_prev_J;  ///< previous actuated joint's child frame (or root) → this joint's frame
    Vec3 axis_J;
    bool revolute = true;
    int q_index = -1;
    double lower = 0, upper = 0;
  };
  std::vector<Element> elements;
  Isometry3 X_last_L = Isometry3::Identity();  ///< last actuated child frame → tool link

  Chain(const RobotModel& model, int tool_link) {
    std::vector<int> joints;  // tool → root
    for (int l = tool_link; model.links()[l].parent_joint >= 0;) {
      const int j = model.links()[l].parent_joint;
      joints.push_back(j);
      l = model.joints()[j].parent_link;
    }
    std::reverse(joints.begin(), joints.end());
    Isometry3 pending = Isometry3::Identity();
    for (int j : joints) {
      const Joint& joint = model.joints()[j];
      pending = pending * joint.X_PJ;
      if (joint.type == JointType::Fixed) continue;
      elements.push_back({pending, joint.axis_J, joint.type == JointType::Revolute, joint.q_index,
                          joint.lower, joint.upper});
      pending = Isometry3::Identity();
    }
    X_last_L = pending;
    compute_reach();
  }

  /// The tool position stays within `reach` of `anchor_R`, a point no joint can move: the chain
  /// origin, then each next joint origin that lies on the previous revolute axis (the iiwa's
  /// shoulder sits on joint 1's axis). Lets unreachable targets fail without any descent.
  void compute_reach() {
    Isometry3 X = Isometry3::Identity();
    std::size_t first_moving = 0;
    for (; first_moving < elements.size(); ++first_moving) {
      const Element& e = elements[first_moving];
      X = X * e.X_prev_J;
      if (!e.revolute) break;
      const Vec3 next = first_moving + 1 < elements.size()
                            ? Vec3(elements[first_moving + 1].X_prev_J.translation())
                            : Vec3(X_last_L.translation());
      if (next.cross(e.axis_J).norm() > kOnAxisTolerance) break;
    }
    anchor_R = X.translation();
    reach = 0;
    for (std::size_t i = first_moving + 1; i < elements.size(); ++i)
      reach += elements[i].X_prev_J.translation().norm();
    for (std::size_t i = first_moving; i < elements.size(); ++i)
      if (!elements[i].revolute)
        reach += std::max(std::abs(elements[i].lower), std::abs(elements[i].upper));
    reach += X_last_L.translation().norm();
  }

  Vec3 anchor_R = Vec3::Zero();
  double reach = std::numeric_limits<double>::infinity();
  int size() const { return static_cast<int>(elements.size()); }
};

using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

/// Pose of the tool link in the root frame for chain coordinates x; also fills the Jacobian when
/// J is non-null. No allocation: J and x are pre-sized by the caller.
Isometry3 chain_fk(const Chain& chain, const Eigen::VectorXd& x, Jacobian* J) {
  const int n = chain.size();
  Isometry3 X = Isometry3::Identity();
  // Joint origins and world axes for the Jacobian; the chain is short, so keep them on the stack.
  constexpr int kStackJoints = 32;
  Vec3 origin[kStackJoints], axis[kStackJoints];
  assert(n <= kStackJoints);
  for (int i = 0; i < n; ++i) {
    const Chain::Element& e = chain.elements[i];
    X = X * e.X_prev_J;
    const Vec3 a = X.linear() * e.axis_J;
    if (e.revolute)
      X.linear() = X.linear() * Eigen::AngleAxisd(x[i], e.axis_J).toRotationMatrix();
    else
      X.translation() += x[i] * a;
    origin[i] = X.translation();
    axis[i] = a;
  }
  X = X * chain.X_last_L;
  if (J != nullptr) {
    const Vec3 p = X.translation();
    for (int i = 0; i < n; ++i) {
      if (chain.elements[i].revolute) {
        J->col(i).head<3>() = axis[i].cross(p - origin[i]);
        J->col(i).tail<3>() = axis[i];
      } else {
        J->col(i).head<3>() = axis[i];
        J->col(i).tail<3>().setZero();
      }
    }
  }
  return X;
}

/// Twist-like error taking X to the target: translation difference and rotation vector of
/// R_target * R^T, both in the root frame.
Vec6 pose_error(const Isometry3& X_RT, const Isometry3& X) {
  Vec6 e;
  e.head<3>() = X_RT.translation() - X.translation();
  Eigen::Quaterniond dq(X_RT.linear() * X.linear().transpose());
  if (dq.w() < 0) dq.coeffs() = -dq.coeffs();  // shortest rotation
  const double s = dq.vec().norm();
  // angle = 2 atan2(s, w); the rotation vector is angle * v / s (-> 2 v as s -> 0).
  const double scale = s > 1e-12 ? 2.0 * std::atan2(s, dq.w()) / s : 2.0;
  e.tail<3>() = scale * dq.vec();
  return e;
}

struct Tolerances {
  double position, orientation;
  bool met(const Vec6& e) const {
    return e.head<3>().norm() <= position && e.tail<3>().norm() <= orientation;
  }
};

/// Per-solve scratch, sized once so the iterations do not allocate.
struct Workspace {
  explicit Workspace(int n) : x_trial(n), step(n), J(6, n), J_free(6, n) {}
  Eigen::VectorXd x_trial, step;
  Jacobian J, J_free;  ///< J_free: J with the columns of joints blocked at a limit zeroed
};

/// Damped least-squares step for error e. Joints sitting at a limit whose step would push them
/// further out are taken out of the solve (active set), so the remaining joints absorb the
/// motion instead of the clamp silently discarding part of it.
void dls_step(const Chain& chain, const Eigen::VectorXd& x, const Vec6& e, double lambda,
              Workspace& w) {
  const int n = chain.size();
  constexpr double kAtLimit = 1e-12;
  w.J_free = w.J;
  for (int pass = 0; pass <= n; ++pass) {
    const Eigen::Matrix<double, 6, 6> A =
        w.J_free * w.J_free.transpose() + lambda * Eigen::Matrix<double, 6, 6>::Identity();
    const Vec6 y = A.ldlt().solve(e);
    w.step.noalias() = w.J_free.transpose() * y;
    bool blocked_more = false;
    for (int i = 0; i < n; ++i) {
      const Chain::Element& el = chain.elements[i];
      const bool pushes_out = (x[i] <= el.lower + kAtLimit && w.step[i] < 0) ||
                              (x[i] >= el.upper - kAtLimit && w.step[i] > 0);
      if (pushes_out && w.J_free.col(i).squaredNorm() > 0) {
        w.J_free.col(i).setZero();
        blocked_more = true;
      }
    }
    if (!blocked_more) return;
  }
}

/// One Levenberg–Marquardt descent from x (in place). True when the tolerances are met.
bool descend(const Chain& chain, const Isometry3& X_RT, const Tolerances& tol, int max_iterations,
             Eigen::VectorXd& x, Workspace& w) {
  const int n = chain.size();
  Isometry3 X = chain_fk(chain, x, &w.J);
  Vec6 e = pose_error(X_RT, X);
  double err = e.squaredNorm();
  double lambda = kInitialDamping;
  double err_window_start = err;
  for (int it = 0; it < max_iterations; ++it) {
    if (tol.met(e)) return true;
    dls_step(chain, x, e, lambda, w);
    const double step_norm = w.step.lpNorm<Eigen::Infinity>();
    const double shrink = step_norm > kMaxStep ? kMaxStep / step_norm : 1.0;
    for (int i = 0; i < n; ++i) {
      const Chain::Element& el = chain.elements[i];
      w.x_trial[i] = std::clamp(x[i] + shrink * w.step[i], el.lower, el.upper);
    }
    const Vec6 e_trial = pose_error(X_RT, chain_fk(chain, w.x_trial, nullptr));
    const double err_trial = e_trial.squaredNorm();
    if (err_trial < err) {
      x.swap(w.x_trial);
      e = e_trial;
      err = err_trial;
      chain_fk(chain, x, &w.J);
      lambda = std::max(kMinDamping, lambda * kDampingDecrease);
    } else {
      lambda *= kDampingIncrease;
      if (lambda > kMaxDamping) return false;  // no descent direction left inside the limits
    }
    if ((it + 1) % kStallWindow == 0) {
      if (err > kStallFactor * err_window_start) return tol.met(e);
      err_window_start = err;
    }
  }
  return tol.met(e);
}

}  // namespace

std::vector<Eigen::VectorXd> solve_ik(const RobotModel& model, const Isometry3& X_WR,
                                      const Isometry3& X_WT, const Eigen::VectorXd& q_seed,
                                      const IkOptions& options, const Isometry3& X_LT) {
  assert(q_seed.size() == model.dof());
  assert(model.tool_link() >= 0);
  const Chain chain(model, model.tool_link());
  const int n = chain.size();
  // Target for the tool *link* frame in the robot root frame.
  const Isometry3 X_RL_target = X_WR.inverse() * X_WT * X_LT.inverse();
  const Tolerances tol{options.position_tolerance, options.orientation_tolerance};

  Eigen::VectorXd x(n), x_seed(n);
  Workspace workspace(n);
  for (int i = 0; i < n; ++i) {
    const Chain::Element& e = chain.elements[i];
    x_seed[i] = std::clamp(q_seed[e.q_index], e.lower, e.upper);
  }

  if ((X_RL_target.translation() - chain.anchor_R).norm() > chain.reach + tol.position) return {};

  std::mt19937_64 rng(options.seed);
  std::vector<Eigen::VectorXd> found;  // chain coordinates
  const int max_solutions = std::max(1, options.max_solutions);
  for (int attempt = 0; attempt < options.max_attempts; ++attempt) {
    if (options.stop && options.stop()) break;
    if (attempt == 0) {
      x = x_seed;
    } else {
      for (int i = 0; i < n; ++i) {
        const Chain::Element& e = chain.elements[i];
        x[i] = std::uniform_real_distribution<double>(e.lower, e.upper)(rng);
      }
    }
    if (!descend(chain, X_RL_target, tol, options.max_iterations, x, workspace)) continue;
    const bool distinct = std::none_of(found.begin(), found.end(), [&](const Eigen::VectorXd& s) {
      return (s - x).lpNorm<Eigen::Infinity>() < options.distinct_threshold;
    });
    if (!distinct) continue;
    found.push_back(x);
    if (static_cast<int>(found.size()) >= max_solutions) break;
  }

  std::sort(found.begin(), found.end(), [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    return (a - x_seed).squaredNorm() < (b - x_seed).squaredNorm();
  });
  std::vector<Eigen::VectorXd> solutions;
  solutions.reserve(found.size());
  for (const Eigen::VectorXd& s : found) {
    Eigen::VectorXd q = q_seed;
    for (int i = 0; i < n; ++i) q[chain.elements[i].q_index] = s[i];
    solutions.push_back(std::move(q));
  }
  return solutions;
}

}  // namespace attache
