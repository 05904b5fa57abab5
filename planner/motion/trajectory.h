#pragma once
// Timed joint-space trajectories along certified piecewise-straight paths.
//
// The robot must follow exactly the straight segments that were certified, so waypoints are not
// blended: each segment is traversed rest-to-rest with the time-optimal trapezoidal (or
// triangular) speed profile under per-joint velocity and acceleration limits.

#include <Eigen/Core>
#include <vector>

namespace attache::motion {

struct TimedWaypoint {
  double t = 0;  ///< [s] from the start of the trajectory
  Eigen::VectorXd q;
};

struct TimingLimits {
  Eigen::VectorXd velocity;      ///< per joint, > 0 [rad/s or m/s]
  Eigen::VectorXd acceleration;  ///< per joint, > 0 [rad/s² or m/s²]
};

/// Velocity limits from a model (0 = unknown gets `default_velocity`), and accelerations of
/// `acceleration_per_velocity` × velocity (URDF has no acceleration limits).
TimingLimits timing_limits(const Eigen::VectorXd& velocity_limits, double default_velocity = 1.0,
                           double acceleration_per_velocity = 2.0);

class Trajectory {
 public:
  Trajectory() = default;
  /// Times a path (>= 1 configuration). Zero-length segments are dropped.
  static Trajectory from_path(const std::vector<Eigen::VectorXd>& path, const TimingLimits& limits);

  const std::vector<TimedWaypoint>& waypoints() const { return waypoints_; }
  bool empty() const { return waypoints_.empty(); }
  double duration() const { return waypoints_.empty() ? 0.0 : waypoints_.back().t; }
  /// Joint-space length of the path (sum of segment lengths).
  double length() const;

  /// Position and velocity at time t (clamped to [0, duration]). Precondition: !empty().
  Eigen::VectorXd position(double t) const;
  Eigen::VectorXd velocity(double t) const;
  /// Positions every dt seconds, plus the final waypoint.
  std::vector<TimedWaypoint> sample(double dt) const;

  /// Largest |q̇_j| / v_j over the whole trajectory (<= 1 when within limits), checked at each
  /// segment's cruise speed.
  double max_velocity_ratio(const Eigen::VectorXd& velocity_limits) const;

 private:
  struct Profile {
    double v = 0;  ///< peak path speed ds/dt (s in [0, 1])
    double a = 0;  ///< path acceleration d²s/dt²
  };
  /// Path parameter s and its rate at time tau into segment k.
  void evaluate(std::size_t k, double tau, double& s, double& ds) const;
  std::size_t segment_at(double t) const;

  std::vector<TimedWaypoint> waypoints_;
  std::vector<Profile> profiles_;  ///< one per segment (waypoints_.size() - 1)
};

}  // namespace attache::motion
