// plan.json: the integrated planner's result document (docs/integration.md, "plan.json").

#include <nlohmann/json.hpp>

#include "planner/integrated/integrated_planner.h"
#include "planner/modules/domain_encoding.h"

namespace attache::integrated {
namespace {

using nlohmann::json;

constexpr int kFormatVersion = 1;

json pose_json(const Isometry3& X) {
  const auto v = manipulation::encode_pose(X);
  return std::vector<double>(v.begin(), v.end());
}

}  // namespace

std::string plan_json(const IntegratedResult& r, int indent, bool geometry) {
  json j;
  j["format"] = "attache-plan";
  j["version"] = kFormatVersion;
  j["problem"] = r.problem_name;
  j["problem_file"] = r.problem_file;
  j["scene"] = r.scene_file;
  j["seed"] = r.seed;
  j["status"] = symbolic::to_string(r.status);
  j["solved"] = r.solved;
  j["valid"] = r.valid;
  j["validation"] = {
      {"symbolic", r.symbolic_valid},
      {"geometric", r.geometric_valid},
      {"reason", r.invalid_reason},
      {"samples", r.geometric.samples},
      {"pair_distances", r.geometric.pair_distances},
      {"dense_samples", r.geometric.dense_samples},
      {"pair_aabb_skips", r.geometric.pair_aabb_skips},
      // null: no pair came within clearance_range_end, the range FCL measures exactly.
      {"min_clearance",
       r.geometric.samples > 0 && r.geometric.min_clearance < r.geometric.clearance_range_end
           ? json(r.geometric.min_clearance)
           : json()},
      {"clearance_range_end", r.geometric.clearance_range_end},
      {"engine", "fcl"}};
  j["algorithm"] = r.algorithm;
  json plan = json::array();
  for (std::size_t i = 0; i < r.plan.size(); ++i)
    plan.push_back({{"start", r.starts[i]}, {"action", r.plan[i]}, {"duration", r.durations[i]}});
  j["plan"] = std::move(plan);

  const PlanGeometry& g = r.geometry;
  json steps = json::array();
  for (std::size_t i = 0; i < g.steps.size(); ++i) {
    const StepGeometry& s = g.steps[i];
    json qs = json::array();
    for (const Eigen::VectorXd& q : s.q)
      qs.push_back(std::vector<double>(q.data(), q.data() + q.size()));
    json poses = json::object();
    for (std::size_t m = 0; m < s.X_WM_after.size(); ++m)
      poses[g.movables[m]] = pose_json(s.X_WM_after[m]);
    steps.push_back(
        {{"index", i},
         {"action", s.action},
         {"args", s.args},
         {"status", s.status},
         {"cached", s.cached},
         {"trajectory", {{"t", s.t}, {"q", std::move(qs)}, {"release_index", s.release_index}}},
         {"poses_after", std::move(poses)},
         {"held_after", s.held_after >= 0 ? json(g.movables[s.held_after]) : json()},
         {"held_grasp_after", s.held_grasp_after},
         {"motion_seconds", s.motion_seconds},
         {"roadmap_nodes_added", s.nodes_added}});
  }
  if (geometry) j["steps"] = std::move(steps);
  json initial_poses = json::object();
  for (std::size_t m = 0; m < g.X_WM_initial.size(); ++m)
    initial_poses[g.movables[m]] = pose_json(g.X_WM_initial[m]);
  if (geometry)
    j["initial"] = {
        {"q", std::vector<double>(g.q_initial.data(), g.q_initial.data() + g.q_initial.size())},
        {"poses", std::move(initial_poses)}};

  const IntegratedStats& s = r.stats;
  j["stats"] = {{"total_seconds", s.total_seconds},
                {"planning_seconds", s.planning_seconds},
                {"grounding_seconds", s.grounding_seconds},
                {"search_seconds", s.search_seconds},
                {"geometry_seconds", s.geometry_seconds},
                {"roadmap_seconds", s.roadmap_seconds},
                {"validation_seconds", s.validation_seconds},
                {"cpu_seconds", s.cpu_seconds},
                {"roadmap_cpu_seconds", s.roadmap_cpu_seconds},
                {"geometry_cpu_seconds", s.geometry_cpu_seconds},
                {"validation_cpu_seconds", s.validation_cpu_seconds},
                {"geometric_validation_cpu_seconds", s.geometric_validation_cpu_seconds},
                {"expanded", s.expanded},
                {"generated", s.generated},
                {"evaluated", s.evaluated},
                {"module_calls", s.module_calls},
                {"relaxed_calls", s.relaxed_calls},
                {"planner_cache_hits", s.planner_cache_hits},
                {"geometric_checks", s.geometric_checks},
                {"failed_checks", s.failed_checks},
                {"timed_out_calls", s.timed_out_calls},
                {"never_free_places", s.never_free_places},
                {"trajectory_cache_hits", s.trajectory_cache_hits},
                {"trajectory_cache_misses", s.trajectory_cache_misses},
                {"roadmap_nodes", s.roadmap_nodes},
                {"roadmap_edges", s.roadmap_edges},
                {"peak_memory_bytes", s.peak_memory_bytes}};
  j["warnings"] = r.warnings;
  return j.dump(indent);
}

}  // namespace attache::integrated
