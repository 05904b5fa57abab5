#include "planner/motion/factor_cache.h"

#include <algorithm>
#include <cstring>

#include "planner/motion/scene_bodies.h"

namespace attache::motion {

namespace {

void append(std::string& key, int v) {
  key.append(reinterpret_cast<const char*>(&v), sizeof v);
}

/// The pose's exact bits: equal keys mean identical geometry, never "close enough".
void append(std::string& key, const Isometry3& X) {
  const Eigen::Matrix<double, 3, 4> m = X.matrix().topRows<3>();
  key.append(reinterpret_cast<const char*>(m.data()), sizeof(double) * 12);
}

std::string attachment_key(const Attachment& a) {
  std::string key;
  append(key, a.movable);
  append(key, a.link);
  append(key, a.X_LO);
  return key;
}

}  // namespace

FactorCache::FactorCache(const Scene& scene, const ClearanceWorld& world,
                         std::shared_ptr<const MotionBounds> robot_bounds, double clearance_margin,
                         std::size_t capacity)
    : scene_(scene),
      world_(world),
      robot_bounds_(std::move(robot_bounds)),
      margin_(clearance_margin),
      capacity_(capacity) {}

void FactorCache::begin_query() {
  ++generation_;
  if (factors_.size() <= capacity_) return;
  // Evict the least recently used half (a query touches only a handful of factors).
  std::vector<std::pair<std::uint64_t, std::string>> order;
  order.reserve(factors_.size());
  for (const auto& [key, f] : factors_) order.emplace_back(f->last_used, key);
  std::sort(order.begin(), order.end());
  for (std::size_t i = 0; i < order.size() / 2; ++i) {
    const auto it = factors_.find(order[i].second);
    evicted_hits_ += it->second->cache_hits();
    evicted_queries_ += it->second->stats().pair_queries;
    evicted_configurations_ += it->second->stats().configurations;
    factors_.erase(it);
  }
}

DynamicFactor* FactorCache::get(const std::string& key, std::vector<BodyPair> pairs,
                                const GeometryState& geometry,
                                std::shared_ptr<const MotionBounds> bounds) {
  auto it = factors_.find(key);
  if (it == factors_.end()) {
    it = factors_.emplace(key, make(std::move(pairs), geometry, std::move(bounds))).first;
  }
  it->second->last_used = generation_;
  return it->second.get();
}

std::unique_ptr<DynamicFactor> FactorCache::make(std::vector<BodyPair> pairs,
                                                 const GeometryState& geometry,
                                                 std::shared_ptr<const MotionBounds> bounds) const {
  auto model = world_.make_model(moving_pairs(pairs, *bounds), geometry);
  return std::make_unique<DynamicFactor>(std::move(model), std::move(bounds),
                                         scene_.options.safety_distance, margin_);
}

DynamicFactor* FactorCache::movable(int m, const Isometry3& X_WM) {
  std::string key = "M";
  append(key, m);
  append(key, X_WM);
  GeometryState geometry;
  geometry.X_WM.assign(scene_.movables.size(), Isometry3::Identity());
  geometry.X_WM[m] = X_WM;
  return get(key, movable_pairs(scene_, m), geometry, robot_bounds_);
}

DynamicFactor* FactorCache::attached(const Attachment& attachment) {
  const std::string key = "A" + attachment_key(attachment);
  GeometryState geometry;
  geometry.X_WM.assign(scene_.movables.size(), Isometry3::Identity());
  geometry.attached = attachment;
  return get(key, attached_pairs(scene_), geometry, bounds_for(attachment));
}

DynamicFactor* FactorCache::attached_movable(const Attachment& attachment, int m,
                                             const Isometry3& X_WM) {
  std::string key = "AM" + attachment_key(attachment);
  append(key, m);
  append(key, X_WM);
  GeometryState geometry;
  geometry.X_WM.assign(scene_.movables.size(), Isometry3::Identity());
  geometry.X_WM[m] = X_WM;
  geometry.attached = attachment;
  return get(key, attached_movable_pairs(m), geometry, bounds_for(attachment));
}

std::shared_ptr<const MotionBounds> FactorCache::bounds_for(const Attachment& attachment) {
  const std::string key = attachment_key(attachment);
  auto it = bounds_.find(key);
  if (it == bounds_.end()) {
    auto b = std::make_shared<const MotionBounds>(*scene_.robot, attachment,
                                                  &scene_.movables[attachment.movable].mesh_O);
    it = bounds_.emplace(key, std::move(b)).first;
  }
  return it->second;
}

std::uint64_t FactorCache::total_cache_hits() const {
  std::uint64_t total = evicted_hits_;
  for (const auto& [key, f] : factors_) total += f->cache_hits();
  return total;
}

std::uint64_t FactorCache::total_configurations() const {
  std::uint64_t total = evicted_configurations_;
  for (const auto& [key, f] : factors_) total += f->stats().configurations;
  return total;
}

std::uint64_t FactorCache::total_pair_queries() const {
  std::uint64_t total = evicted_queries_;
  for (const auto& [key, f] : factors_) total += f->stats().pair_queries;
  return total;
}

}  // namespace attache::motion
