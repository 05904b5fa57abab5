#include "planner/modules/geometric_snapshot.h"

#include <cstring>

namespace attache::manipulation {
namespace {

void append(std::string& out, const void* data, std::size_t n) {
  out.append(static_cast<const char*>(data), n);
}

}  // namespace

std::string GeometricSnapshot::key(char kind, int target, int place, int grasp) const {
  std::string k;
  k.reserve(16 + sizeof(double) * (q.size() + poses.size() * kPoseFluents));
  k.push_back(kind);
  const int ids[3] = {target, place, grasp};
  append(k, ids, sizeof ids);
  append(k, q.data(), q.size() * sizeof(double));
  for (const auto& p : poses) append(k, p.data(), p.size() * sizeof(double));
  return k;
}

motion::WorldState GeometricSnapshot::world_state() const {
  motion::WorldState s;
  s.q = Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size()));
  s.X_WM.reserve(poses.size());
  for (const auto& p : poses) s.X_WM.push_back(decode_pose(p.data()));
  s.held = held;
  s.held_grasp = held_grasp;
  return s;
}

GeometricSnapshot initial_snapshot(const Scene& scene, const DomainEncoding& encoding) {
  GeometricSnapshot s;
  s.q.assign(scene.q_initial.data(), scene.q_initial.data() + scene.q_initial.size());
  s.q.resize(static_cast<std::size_t>(encoding.dof()), 0.0);
  for (const MovableObject& m : scene.movables) s.poses.push_back(encode_pose(m.X_WO));
  return s;
}

std::uint64_t call_seed(std::uint64_t seed, const std::string& bytes) {
  constexpr std::uint64_t kOffset = 1469598103934665603ull;
  constexpr std::uint64_t kPrime = 1099511628211ull;
  std::uint64_t h = kOffset ^ (seed * 0x9E3779B97F4A7C15ull);
  for (unsigned char c : bytes) {
    h ^= c;
    h *= kPrime;
  }
  return h == 0 ? 1 : h;
}

}  // namespace attache::manipulation
