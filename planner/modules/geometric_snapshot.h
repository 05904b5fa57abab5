#pragma once
// The geometric part of a planner state as the manipulation modules see it through the TFD/M
// callbacks: the arm fluents (q0)..(q6) and every movable's pose fluents (p0 ?o)..(p11 ?o), as the
// exact doubles the planner holds. Keeping the raw values (not decoded transforms) makes the
// checker's cache key identical to what the applicator and the exit replay compute.

#include <array>
#include <string>
#include <vector>

#include "planner/modules/domain_encoding.h"
#include "planner/motion/motion_types.h"

namespace attache::manipulation {

struct GeometricSnapshot {
  std::vector<double> q;                                ///< arm fluents, size dof
  std::vector<std::array<double, kPoseFluents>> poses;  ///< per movable (encoding order)
  int held = -1;                                        ///< movable index or -1
  std::string held_grasp;                               ///< scene grasp name of the held one

  /// Bytes identifying the call: kind, arguments and every value above.
  std::string key(char kind, int target, int place, int grasp) const;
  /// The motion planner's view (poses decoded, re-orthonormalised).
  motion::WorldState world_state() const;
};

/// The snapshot of the scene as loaded (the problem's initial fluents, bit-exact).
GeometricSnapshot initial_snapshot(const Scene& scene, const DomainEncoding& encoding);

/// FNV-1a of `bytes`, mixed with `seed`: a per-call seed that depends only on the call.
std::uint64_t call_seed(std::uint64_t seed, const std::string& bytes);

}  // namespace attache::manipulation
