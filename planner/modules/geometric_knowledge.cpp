#include "planner/modules/geometric_knowledge.h"

#include <chrono>
#include <cstring>

#include "planner/motion/scene_bodies.h"

namespace attache::manipulation {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void append_pose(std::string& key, const Isometry3& X) {
  const auto& m = X.matrix();  // column-major 4x4: the translation is the last column
  key.append(reinterpret_cast<const char*>(m.data()), sizeof(double) * 16);
}

}  // namespace

GeometricKnowledge::GeometricKnowledge(std::shared_ptr<const Scene> scene,
                                       std::shared_ptr<const motion::ClearanceWorld> world)
    : scene_(std::move(scene)), world_(std::move(world)) {}

GeometricKnowledge::~GeometricKnowledge() = default;

bool GeometricKnowledge::blocks(int held, const Isometry3& X_WO, int other, const Isometry3& X_WK) {
  std::string key(sizeof(int) * 2, '\0');
  std::memcpy(&key[0], &held, sizeof held);
  std::memcpy(&key[sizeof held], &other, sizeof other);
  append_pose(key, X_WO);
  append_pose(key, X_WK);
  auto it = blocks_cache_.find(key);
  if (it != blocks_cache_.end()) return it->second;
  const auto t0 = Clock::now();
  ++stats_.occupancy_checks;
  motion::GeometryState geometry = motion::initial_geometry(*scene_);
  geometry.X_WM[held] = X_WO;
  geometry.X_WM[other] = X_WK;
  const motion::BodyPair pair{{motion::BodyKind::Movable, held},
                              {motion::BodyKind::Movable, other}};
  const auto model = world_->make_model({pair}, geometry);
  const auto query = model->new_query();
  query->set_configuration(scene_->q_initial);
  const double safety = scene_->options.safety_distance;
  const double eta = query->lower_bound(0, safety);
  // η >= min(d, safety) - tolerance: below that, the true distance is below the safety distance.
  const bool blocked = eta < safety - query->tolerance();
  stats_.seconds += seconds_since(t0);
  blocks_cache_.emplace(std::move(key), blocked);
  return blocked;
}

}  // namespace attache::manipulation
