// The planning backend of this build: the integrated task and motion planner
// (planner/integrated/integrated_planner.h), its result turned into a PlanPreview.

#include "ui/planning_backend.h"

#include <exception>
#include <limits>
#include <mutex>
#include <sstream>

#include "planner/integrated/integrated_planner.h"

namespace attache::ui {

namespace {

std::string describe_step(const integrated::StepGeometry& s) {
  std::string out = "(" + s.action;
  for (const auto& a : s.args) out += " " + a;
  return out + ")";
}

/// Per step: its waypoints; a pick-up grasps at its release_index (the grasp configuration), a
/// put-down releases there and retreats; poses after the step from the planner's replay.
std::shared_ptr<const PlanPreview> to_preview(std::shared_ptr<const Scene> scene,
                                              const integrated::PlanGeometry& g) {
  std::vector<PlanStepPreview> steps;
  int held = -1;
  for (const auto& s : g.steps) {
    PlanStepPreview p;
    p.label = describe_step(s);
    for (std::size_t i = 0; i < s.q.size() && i < s.t.size(); ++i)
      p.trajectory.push_back({s.t[i], s.q[i]});
    if (held < 0 && s.held_after >= 0) p.grasp_at_end = scene->movables[s.held_after].name;
    if (held >= 0 && s.held_after != held) p.release_at_end = scene->movables[held].name;
    if (held >= 0 && s.held_after >= 0 && s.held_after != held)
      p.grasp_at_end = scene->movables[s.held_after].name;
    if (s.release_index >= 0 && s.release_index < static_cast<int>(p.trajectory.size()))
      p.event_waypoint = s.release_index;
    for (std::size_t i = 0; i < s.X_WM_after.size() && i < scene->movables.size(); ++i)
      p.object_poses_after.emplace_back(scene->movables[i].name, s.X_WM_after[i]);
    held = s.held_after;
    steps.push_back(std::move(p));
  }
  return std::make_shared<const PlanPreview>(std::move(scene), std::move(steps), "plan");
}

constexpr double kMetresToMm = 1000.0;

/// One "name: value" per line, so the Goals panel can show it in a narrow column.
std::string statistics(const integrated::IntegratedResult& r, double safety_distance) {
  std::ostringstream o;
  o.precision(3);
  o << "Nodes expanded: " << r.stats.expanded << "\n"
    << "Geometric checks: " << r.stats.geometric_checks << " (" << r.stats.failed_checks
    << " failed)\n"
    << "Heuristic module calls: " << r.stats.relaxed_calls << " (relaxed, no geometry)\n"
    << "Total time: " << r.stats.total_seconds << " s\n"
    << "  search: " << r.stats.search_seconds << " s\n"
    << "  geometry: " << r.stats.geometry_seconds << " s\n"
    << "  validation: " << r.stats.validation_seconds << " s\n"
    << "Safety distance: " << safety_distance * kMetresToMm << " mm";
  if (r.geometric.samples > 0) {
    o << "\nMin clearance: ";
    if (r.geometric.min_clearance < r.geometric.clearance_range_end)
      o << r.geometric.min_clearance * kMetresToMm << " mm";
    else
      o << "> " << r.geometric.clearance_range_end * kMetresToMm << " mm";
    o << " (" << r.geometric.samples << " samples)";
  }
  if (r.stats.roadmap_nodes > 0)
    o << "\nRoadmap: " << r.stats.roadmap_nodes << " nodes, " << r.stats.roadmap_edges << " edges";
  return o.str();
}

class IntegratedPlanning final : public PlanningBackend {
 public:
  bool available() const override { return true; }
  std::string unavailable_reason() const override { return {}; }

  PlanningResult plan(std::shared_ptr<const Scene> scene, const std::vector<Goal>& goals,
                      const PlanningOptions& options, const std::atomic<bool>& cancel,
                      const std::function<void(const PlanningProgress&)>& progress) override {
    PlanningResult out;
    try {
      if (!scene || scene->source_path.empty()) {
        out.status = PlanningStatus::Failed;
        out.message = "the scene was not loaded from a file, which the planner needs";
        return out;
      }
      if (goals.empty()) {
        out.status = PlanningStatus::Failed;
        out.message = "no goals";
        return out;
      }
      integrated::IntegratedOptions o;
      o.seed = options.seed;
      o.time_limit_seconds = options.time_limit_s;
      o.safety_distance = options.safety_distance;
      o.cancel = &cancel;
      o.progress = [&progress](const integrated::IntegratedProgress& p) {
        if (progress)
          progress({p.phase, std::uint64_t(p.expanded), std::uint64_t(p.module_calls),
                    p.elapsed_seconds, -1});
      };
      const integrated::IntegratedResult r =
          integrated::plan_scene_goal(scene->source_path, goal_formula(goals), o);
      out.statistics = statistics(r, options.safety_distance);
      out.safety_distance = options.safety_distance;
      out.clearance_range = r.geometric.clearance_range_end - options.safety_distance;
      if (r.geometric.samples > 0)
        out.min_clearance = r.geometric.min_clearance < r.geometric.clearance_range_end
                                ? r.geometric.min_clearance
                                : std::numeric_limits<double>::infinity();
      switch (r.status) {
        case symbolic::SearchStatus::Solved:
          if (!r.valid) {
            out.status = PlanningStatus::Failed;
            out.message = "the plan failed validation: " + r.invalid_reason;
            return out;
          }
          out.status = PlanningStatus::Solved;
          out.preview = to_preview(scene, r.geometry);
          out.plan_json = integrated::plan_json(r);
          out.plan_ipc = integrated::ipc_plan_text(r);
          return out;
        case symbolic::SearchStatus::Unsolvable:
          out.status = PlanningStatus::NoSolution;
          out.message = "no plan reaches the goals (the search space is exhausted)";
          return out;
        case symbolic::SearchStatus::TimedOut:
        case symbolic::SearchStatus::NodeLimit:
          out.status = PlanningStatus::TimedOut;
          out.message = std::string("stopped at the ") +
                        (r.status == symbolic::SearchStatus::TimedOut ? "time" : "node") +
                        " limit without a plan";
          return out;
        case symbolic::SearchStatus::Cancelled:
          out.status = PlanningStatus::Cancelled;
          out.message = "cancelled";
          return out;
      }
      out.status = PlanningStatus::Failed;
      out.message = "unknown planner status";
    } catch (const std::exception& e) {
      out.status = cancel ? PlanningStatus::Cancelled : PlanningStatus::Failed;
      out.message = e.what();
    }
    return out;
  }
};

}  // namespace

std::unique_ptr<PlanningBackend> make_planning_backend() {
  return std::make_unique<IntegratedPlanning>();
}

}  // namespace attache::ui
