#include "planner/motion/recent_kinematics.h"

#include <array>
#include <atomic>
#include <cstring>
#include <memory>

namespace attache::motion {

namespace {

struct Entry {
  std::uint64_t owner = 0;  ///< 0: empty (owners start at 1)
  Eigen::VectorXd q;
  const RobotModel* model = nullptr;  ///< what `kin` was sized for
  std::unique_ptr<KinematicsData> kin;
};

struct Entries {
  std::array<Entry, RecentKinematics::kEntries> entries;
  int next = 0;  ///< the oldest entry, overwritten on a miss
};

}  // namespace

bool RecentKinematics::same_configuration(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

std::uint64_t RecentKinematics::new_owner() {
  static std::atomic<std::uint64_t> counter{0};
  return ++counter;
}

const KinematicsData& RecentKinematics::get(std::uint64_t owner, const RobotModel& model,
                                            const Isometry3& X_WR, const Eigen::VectorXd& q) {
  thread_local Entries memo;
  for (Entry& e : memo.entries) {
    if (e.owner == owner && same_configuration(e.q, q)) return *e.kin;
  }
  Entry& e = memo.entries[memo.next];
  memo.next = (memo.next + 1) % kEntries;
  // The address alone could be a freed model's reused by another of a different size.
  if (e.model != &model || !e.kin || e.kin->X_WL.size() != model.links().size()) {
    e.kin = std::make_unique<KinematicsData>(model);
    e.model = &model;
  }
  e.owner = owner;
  e.q = q;
  forward_kinematics(model, X_WR, q, *e.kin);
  return *e.kin;
}

}  // namespace attache::motion
