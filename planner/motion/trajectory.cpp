#include "planner/motion/trajectory.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace attache::motion {

TimingLimits timing_limits(const Eigen::VectorXd& velocity_limits, double default_velocity,
                           double acceleration_per_velocity) {
  TimingLimits limits;
  limits.velocity = velocity_limits;
  for (Eigen::Index j = 0; j < limits.velocity.size(); ++j) {
    if (!(limits.velocity[j] > 0)) limits.velocity[j] = default_velocity;
  }
  limits.acceleration = acceleration_per_velocity * limits.velocity;
  return limits;
}

Trajectory Trajectory::from_path(const std::vector<Eigen::VectorXd>& path,
                                 const TimingLimits& limits) {
  assert(!path.empty());
  Trajectory traj;
  traj.waypoints_.push_back({0.0, path.front()});
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Eigen::VectorXd dq = path[i] - traj.waypoints_.back().q;
    if (dq.cwiseAbs().maxCoeff() == 0.0) continue;
    // Path-parameter limits: every joint j moves dq_j * ds, so ds/dt <= v_j / |dq_j|.
    double v_max = std::numeric_limits<double>::infinity();
    double a_max = std::numeric_limits<double>::infinity();
    for (Eigen::Index j = 0; j < dq.size(); ++j) {
      const double d = std::abs(dq[j]);
      if (d == 0) continue;
      v_max = std::min(v_max, limits.velocity[j] / d);
      a_max = std::min(a_max, limits.acceleration[j] / d);
    }
    Profile p;
    p.a = a_max;
    p.v = std::min(v_max, std::sqrt(a_max));  // sqrt(a): triangular profile peak for s = 1
    const double t_acc = p.v / p.a;
    const double cruise = std::max(0.0, 1.0 - p.v * p.v / p.a);
    const double duration = 2 * t_acc + cruise / p.v;
    traj.profiles_.push_back(p);
    traj.waypoints_.push_back({traj.waypoints_.back().t + duration, path[i]});
  }
  return traj;
}

double Trajectory::length() const {
  double total = 0;
  for (std::size_t i = 1; i < waypoints_.size(); ++i) {
    total += (waypoints_[i].q - waypoints_[i - 1].q).norm();
  }
  return total;
}

void Trajectory::evaluate(std::size_t k, double tau, double& s, double& ds) const {
  const Profile& p = profiles_[k];
  const double total = waypoints_[k + 1].t - waypoints_[k].t;
  const double t_acc = p.v / p.a;
  tau = std::clamp(tau, 0.0, total);
  if (tau < t_acc) {
    s = 0.5 * p.a * tau * tau;
    ds = p.a * tau;
  } else if (tau <= total - t_acc) {
    s = 0.5 * p.v * t_acc + p.v * (tau - t_acc);
    ds = p.v;
  } else {
    const double r = total - tau;
    s = 1.0 - 0.5 * p.a * r * r;
    ds = p.a * r;
  }
  s = std::clamp(s, 0.0, 1.0);
}

std::size_t Trajectory::segment_at(double t) const {
  // First waypoint with time > t, minus one, within the segment range.
  const auto it = std::upper_bound(waypoints_.begin(), waypoints_.end(), t,
                                   [](double x, const TimedWaypoint& w) { return x < w.t; });
  const std::size_t idx = static_cast<std::size_t>(it - waypoints_.begin());
  return std::min(idx == 0 ? 0 : idx - 1, profiles_.size() - 1);
}

Eigen::VectorXd Trajectory::position(double t) const {
  assert(!waypoints_.empty());
  if (profiles_.empty() || t <= 0) return waypoints_.front().q;
  if (t >= duration()) return waypoints_.back().q;
  const std::size_t k = segment_at(t);
  double s, ds;
  evaluate(k, t - waypoints_[k].t, s, ds);
  return waypoints_[k].q + s * (waypoints_[k + 1].q - waypoints_[k].q);
}

Eigen::VectorXd Trajectory::velocity(double t) const {
  assert(!waypoints_.empty());
  if (profiles_.empty() || t <= 0 || t >= duration()) {
    return Eigen::VectorXd::Zero(waypoints_.front().q.size());
  }
  const std::size_t k = segment_at(t);
  double s, ds;
  evaluate(k, t - waypoints_[k].t, s, ds);
  return ds * (waypoints_[k + 1].q - waypoints_[k].q);
}

std::vector<TimedWaypoint> Trajectory::sample(double dt) const {
  std::vector<TimedWaypoint> out;
  if (waypoints_.empty()) return out;
  assert(dt > 0);
  const double end = duration();
  for (double t = 0; t < end; t += dt) out.push_back({t, position(t)});
  out.push_back({end, waypoints_.back().q});
  return out;
}

double Trajectory::max_velocity_ratio(const Eigen::VectorXd& velocity_limits) const {
  double ratio = 0;
  for (std::size_t k = 0; k < profiles_.size(); ++k) {
    const Eigen::VectorXd qdot = profiles_[k].v * (waypoints_[k + 1].q - waypoints_[k].q);
    for (Eigen::Index j = 0; j < qdot.size(); ++j) {
      if (velocity_limits[j] > 0) ratio = std::max(ratio, std::abs(qdot[j]) / velocity_limits[j]);
    }
  }
  return ratio;
}

}  // namespace attache::motion
