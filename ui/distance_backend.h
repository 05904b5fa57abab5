#pragma once
// Scene-level distance queries for the live distance lines, behind an interface so the
// renderer and the widgets do not depend on the proximity engine's types.

#include <memory>
#include <string>
#include <vector>

#include "core/scene.h"
#include "ui/distance_overlay.h"
#include "ui/world_state.h"

namespace attache::ui {

class DistanceBackend {
 public:
  virtual ~DistanceBackend() = default;

  virtual bool available() const = 0;
  virtual std::string unavailable_reason() const = 0;
  /// Closest-point segments in `state`: one per robot-side body (link or held object) to its
  /// nearest environment body within line range, plus the overall closest pair (self pairs of
  /// non-adjacent links included) when it is not among them. So min_distance() of the result
  /// is the robot's clearance. Pairs of links fixed to the base (which never move with q) and
  /// static bodies are left out: their distance is a constant of the scene. Thread-safe; never
  /// throws for valid states.
  virtual std::vector<DistanceSegment> distances(const WorldState& state) const = 0;
};

/// The distance engine of this build for `scene`.
std::unique_ptr<DistanceBackend> make_distance_backend(std::shared_ptr<const Scene> scene);

}  // namespace attache::ui
