// The planning backend of this build. The integrated planner is wired in here when it lands;
// until then the backend says planning is unavailable instead of pretending.

#include "ui/planning_backend.h"

namespace attache::ui {

namespace {

class UnavailablePlanning final : public PlanningBackend {
 public:
  bool available() const override { return false; }
  std::string unavailable_reason() const override {
    return "Planning is not available in this build: the integrated task and motion planner "
           "is not linked yet.";
  }
  PlanningResult plan(std::shared_ptr<const Scene>, const std::vector<Goal>&,
                      const PlanningOptions&, const std::atomic<bool>&,
                      const std::function<void(const PlanningProgress&)>&) override {
    PlanningResult r;
    r.status = PlanningStatus::Unavailable;
    r.message = unavailable_reason();
    return r;
  }
};

}  // namespace

std::unique_ptr<PlanningBackend> make_planning_backend() {
  return std::make_unique<UnavailablePlanning>();
}

}  // namespace attache::ui
