#pragma once
// Forward kinematics of the configurations a thread evaluated last, shared by the evaluators
// that ask for the same robot, root pose and configuration one after another: a query checks
// every configuration in each of its geometry groups (the static group and one dynamic factor
// per movable, 9-17 in the tables scene), each with its own ClearanceQuery, and each used to
// compute the same link poses again.

#include <Eigen/Core>
#include <cstdint>

#include "core/kinematics.h"
#include "core/robot_model.h"

namespace attache::motion {

/// Thread-local memo of forward_kinematics(). Stateless API over per-thread entries.
class RecentKinematics {
 public:
  /// A key for one robot model and root pose, never handed out twice in a process, so a model
  /// freed and another allocated at its address never share entries. Thread-safe.
  static std::uint64_t new_owner();

  /// forward_kinematics(model, X_WR, q) bit for bit (an entry is filled by exactly that call):
  /// this thread's entry of `owner` for this very q (compared bitwise) if one of the last
  /// kEntries configurations was it, else computed into the oldest entry. The reference is valid
  /// until this thread's next call. Precondition: every call with one owner passes the same
  /// model and X_WR, and q.size() == model.dof().
  static const KinematicsData& get(std::uint64_t owner, const RobotModel& model,
                                   const Isometry3& X_WR, const Eigen::VectorXd& q);

  /// Entries per thread: a certified segment's bisection in one group evaluates a few
  /// midpoints before the next group evaluates the same ones.
  static constexpr int kEntries = 8;

  /// The key comparison of get(), for memos keyed like it: bitwise, so -0.0 and 0.0 differ
  /// (their kinematics could differ in the sign of a zero) and a NaN never matches.
  static bool same_configuration(const Eigen::VectorXd& a, const Eigen::VectorXd& b);
};

}  // namespace attache::motion
