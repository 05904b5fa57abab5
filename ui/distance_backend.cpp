// The distance backend of this build. The proximity engine's scene-level queries are wired in
// here when they land; until then the backend says distances are unavailable.

#include "ui/distance_backend.h"

namespace attache::ui {

namespace {

class UnavailableDistances final : public DistanceBackend {
 public:
  bool available() const override { return false; }
  std::string unavailable_reason() const override {
    return "Distances are not available in this build: the proximity engine's scene-level "
           "queries are not linked yet.";
  }
  std::vector<DistanceSegment> distances(const WorldState&) const override { return {}; }
};

}  // namespace

std::unique_ptr<DistanceBackend> make_distance_backend(std::shared_ptr<const Scene>) {
  return std::make_unique<UnavailableDistances>();
}

}  // namespace attache::ui
