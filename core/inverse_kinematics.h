#pragma once
// Numerical inverse kinematics for a 6-D end-effector target.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/robot_model.h"

namespace attache {

struct IkOptions {
  int max_iterations = 100;       ///< per attempt
  int max_attempts = 64;          ///< first from the seed, then random restarts
  int max_solutions = 1;          ///< stop after this many distinct solutions
  double position_tolerance = 1e-9;      ///< [m]
  double orientation_tolerance = 1e-9;   ///< [rad]
  double distinct_threshold = 0.1;       ///< min max-norm |q_a - q_b| between returned solutions
  std::uint64_t seed = 0;                ///< random restarts are reproducible for a given seed
  /// Polled before each attempt (may be empty): true ends the search, which then returns the
  /// solutions found so far. A caller with a deadline or a cancel flag passes it here, since the
  /// attempts of an unreachable pose can take tens of ms (more under ASan).
  std::function<bool()> stop;
};

/// Solves FK(q) * X_LT = X_WT for the model's tool link (X_LT: optional tool offset in the link
/// frame) with damped least squares / Levenberg–Marquardt, clamped to joint limits. Returns up to
/// options.max_solutions distinct solutions, nearest to `q_seed` first; empty if none was found.
/// Thread-safe; deterministic for a given seed.
std::vector<Eigen::VectorXd> solve_ik(const RobotModel& model, const Isometry3& X_WR,
                                      const Isometry3& X_WT, const Eigen::VectorXd& q_seed,
                                      const IkOptions& options = {},
                                      const Isometry3& X_LT = Isometry3::Identity());

}  // namespace attache
