#pragma once
// The operator application plans through this interface, so the GUI neither links nor knows
// the integrated planner's types. make_planning_backend() returns the planner of this build,
// or a backend that says why planning is unavailable.

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/scene.h"
#include "ui/goal.h"
#include "ui/plan_preview.h"

namespace attache::ui {

struct PlanningOptions {
  std::uint64_t seed = 1;
  double time_limit_s = 60.0;
  /// [m] Clearance shown as safe in the view and status bar. The integrated planner keeps the
  /// scene file's own safety distance (it has no override yet).
  double safety_distance = 0.01;
};

/// Snapshot of a running search, for the progress bar.
struct PlanningProgress {
  std::string phase;
  std::uint64_t expanded_nodes = 0;
  std::uint64_t module_calls = 0;
  double elapsed_s = 0;
  /// In [0, 1] when the remaining work is known, else < 0.
  double fraction = -1;
};

enum class PlanningStatus { Solved, NoSolution, TimedOut, Cancelled, Unavailable, Failed };

struct PlanningResult {
  PlanningStatus status = PlanningStatus::Failed;
  /// For anything but Solved: the reason, for the operator.
  std::string message;
  std::shared_ptr<const PlanPreview> preview;
  /// The plan in the formats File > Export plan writes.
  std::string plan_json;
  std::string plan_ipc;
  /// Human-readable statistics (search vs. geometry time, module calls, ...).
  std::string statistics;
};

class PlanningBackend {
 public:
  virtual ~PlanningBackend() = default;

  /// Whether plan() can work at all; if not, unavailable_reason() tells the operator why.
  virtual bool available() const = 0;
  virtual std::string unavailable_reason() const = 0;

  /// Plans for `goals` (non-empty) from the scene's initial state. Runs on a worker thread;
  /// the scene is shared read-only. Returns within 200 ms of `cancel` becoming true (status
  /// Cancelled). `progress` is called from the planning thread, a few times per second.
  /// Never throws: failures come back as a status and message.
  virtual PlanningResult plan(std::shared_ptr<const Scene> scene, const std::vector<Goal>& goals,
                              const PlanningOptions& options, const std::atomic<bool>& cancel,
                              const std::function<void(const PlanningProgress&)>& progress) = 0;
};

/// The planner of this build.
std::unique_ptr<PlanningBackend> make_planning_backend();

}  // namespace attache::ui
