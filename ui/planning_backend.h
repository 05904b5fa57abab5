#pragma once
// The operator application plans through this interface, so the GUI neither links nor knows
// the integrated planner's types. make_planning_backend() returns the planner of this build,
// or a backend that says why planning is unavailable.

#include <atomic>
#include <cstdint>
#include <functional>
#include <limits>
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
  /// [m] Clearance every configuration of the plan keeps (the planner's module option
  /// `safety=` and its validation), and the threshold of the view's and status bar's colours.
  /// The main window resets it to the scene file's `safety_distance` when a scene is opened.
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
  /// Human-readable statistics, one "name: value" per line (search vs. geometry time, module
  /// calls, clearance, ...).
  std::string statistics;
  /// [m] The safety distance the planner held the plan to (NaN when it did not run).
  double safety_distance = std::numeric_limits<double>::quiet_NaN();
  /// [m] Smallest robot clearance the geometric validation measured among the pairs within
  /// `clearance_range` of the safety distance; +inf when none came that close; NaN unknown.
  double min_clearance = std::numeric_limits<double>::quiet_NaN();
  /// [m] How far beyond the safety distance the validation measures clearance.
  double clearance_range = 0;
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
