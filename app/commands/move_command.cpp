#include "app/commands/move_command.h"

#include <iomanip>
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "app/commands/command.h"
#include "app/commands/option_checks.h"
#include "core/error.h"
#include "core/scene_loader.h"
#include "planner/motion/motion_planner.h"
#include "planner/motion/proximity_clearance_world.h"

namespace attache::cli {
namespace {

constexpr int kJsonIndent = 2;
constexpr double kDefaultTimeLimit = 30.0;  ///< [s] per query

std::vector<double> to_vector(const Eigen::VectorXd& q) {
  return {q.data(), q.data() + q.size()};
}

void print_text(const std::string& what, const motion::MotionResult& r, std::ostream& out) {
  const motion::MotionStats& s = r.stats;
  out << what << ": " << motion::to_string(r.status) << " — " << r.message << "\n";
  out << std::fixed << std::setprecision(3);
  if (r.ok()) {
    out << "  trajectory: " << r.trajectory.waypoints().size() << " waypoints, "
        << r.trajectory.duration() << " s, joint-space length " << s.path_length << " rad (before "
        << "shortcutting " << s.path_length_raw << ")\n";
  }
  out << "  time: " << s.seconds << " s (roadmap " << s.roadmap_seconds << ", IK " << s.ik_seconds
      << ", search " << s.search_seconds << ", shortcut " << s.shortcut_seconds << ")\n"
      << "  roadmap: " << s.roadmap_nodes << " nodes, " << s.roadmap_edges << " edges, "
      << s.nodes_added << " added; " << s.searches << " searches, " << s.pair_queries
      << " distance queries, work " << s.work << "\n";
  if (r.ok()) {
    for (const motion::TimedWaypoint& w : r.trajectory.waypoints()) {
      out << "  t=" << std::setw(7) << w.t << "  q=[";
      for (Eigen::Index j = 0; j < w.q.size(); ++j) out << (j ? ", " : "") << w.q[j];
      out << "]\n";
    }
  }
  out.unsetf(std::ios::floatfield);
}

}  // namespace

int exit_code_for(motion::PlanStatus status) {
  using motion::PlanStatus;
  switch (status) {
    case PlanStatus::Success:
      return static_cast<int>(ExitCode::Success);
    case PlanStatus::StartInvalid:
    case PlanStatus::NoIkSolution:
    case PlanStatus::GoalInCollision:
    case PlanStatus::NoPath:
      return static_cast<int>(ExitCode::NoSolution);
    case PlanStatus::TimedOut:
      return static_cast<int>(ExitCode::TimedOut);
    case PlanStatus::Cancelled:
      return static_cast<int>(ExitCode::Cancelled);
  }
  return static_cast<int>(ExitCode::Internal);
}

nlohmann::ordered_json motion_result_json(const motion::MotionResult& r) {
  nlohmann::ordered_json j;
  j["status"] = motion::to_string(r.status);
  j["message"] = r.message;
  j["duration"] = r.trajectory.duration();
  j["path_length"] = r.stats.path_length;
  nlohmann::ordered_json traj = nlohmann::ordered_json::array();
  for (const motion::TimedWaypoint& w : r.trajectory.waypoints()) {
    traj.push_back({{"t", w.t}, {"q", to_vector(w.q)}});
  }
  j["trajectory"] = traj;
  nlohmann::ordered_json path = nlohmann::ordered_json::array();
  for (const Eigen::VectorXd& q : r.path) path.push_back(to_vector(q));
  j["path"] = path;
  if (r.ok()) {
    j["q_goal"] = to_vector(r.q_goal);
    j["q_final"] = to_vector(r.q_final);
  }
  const motion::MotionStats& s = r.stats;
  j["stats"] = {{"seconds", s.seconds},
                {"roadmap_seconds", s.roadmap_seconds},
                {"ik_seconds", s.ik_seconds},
                {"search_seconds", s.search_seconds},
                {"shortcut_seconds", s.shortcut_seconds},
                {"roadmap_nodes", s.roadmap_nodes},
                {"roadmap_edges", s.roadmap_edges},
                {"nodes_added", s.nodes_added},
                {"searches", s.searches},
                {"ik_solutions", s.ik_solutions},
                {"goal_candidates", s.goal_candidates},
                {"pair_queries", s.pair_queries},
                {"work", s.work},
                {"path_length_raw", s.path_length_raw}};
  return j;
}

void add_move_command(CLI::App& app, CommandContext& ctx) {
  struct Options {
    std::string scene;
    std::vector<std::string> pick, place;
    std::vector<double> to;
    std::uint64_t seed = 1;
    double time_limit = kDefaultTimeLimit;
    std::uint64_t work_budget = 0;
    bool json = false;
  };
  auto opts = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "move", "Plan one certified arm motion from the scene's initial state (pick, place or to q)");
  sub->add_option("scene", opts->scene, "Scene file (YAML, see docs/formats.md)")->required();
  auto* pick = sub->add_option("--pick", opts->pick, "Pick up OBJECT with GRASP")
                   ->expected(2)
                   ->type_name("OBJECT GRASP");
  auto* place = sub->add_option("--place", opts->place,
                                "Pick up OBJECT with GRASP, then put it down at PLACE")
                    ->expected(3)
                    ->type_name("OBJECT GRASP PLACE");
  auto* to = sub->add_option("--to", opts->to, "Move to this arm configuration [rad]")
                 ->expected(1, 64)
                 ->type_name("q1..qn");
  pick->excludes(place)->excludes(to);
  place->excludes(to);
  sub->add_option("--seed", opts->seed, "Seed of the roadmap, IK and shortcutting")
      ->capture_default_str();
  sub->add_option("--time-limit", opts->time_limit, "Wall-clock limit per query [s], 0 = none")
      ->capture_default_str()
      ->check(non_negative_number());
  sub->add_option("--work-budget", opts->work_budget,
                  "Deterministic limit per query: configuration evaluations (0 = none); "
                  "exhausting it gives no_path, the same on every run")
      ->capture_default_str();
  sub->add_flag("--json", opts->json, "Print one JSON object instead of text");
  sub->callback([opts, &ctx] {
    if (opts->pick.empty() && opts->place.empty() && opts->to.empty()) {
      throw UsageError(
          "move: give one of --pick OBJECT GRASP, --place OBJECT GRASP PLACE, --to q1..qn");
    }
    auto scene = std::make_shared<const Scene>(load_scene(opts->scene));
    motion::PlannerOptions planner_options;
    planner_options.roadmap.seed = opts->seed;
    motion::MotionPlanner planner(scene, motion::make_proximity_clearance_world(scene),
                                  planner_options);
    motion::QueryOptions query;
    query.seed = opts->seed;
    query.time_budget = opts->time_limit;
    query.work_budget = opts->work_budget;
    motion::WorldState state = planner.initial_state();

    std::vector<std::pair<std::string, motion::MotionResult>> results;
    if (!opts->to.empty()) {
      const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(
          opts->to.data(), static_cast<Eigen::Index>(opts->to.size()));
      results.emplace_back("to", planner.plan_to(state, q, query));
    } else {
      const std::vector<std::string>& og = opts->pick.empty() ? opts->place : opts->pick;
      results.emplace_back("pick", planner.plan_transit(state, og[0], og[1], query));
      if (!opts->place.empty() && results.back().second.ok()) {
        state.q = results.back().second.q_final;
        state.held = static_cast<int>(scene->find_movable(og[0]) - scene->movables.data());
        state.held_grasp = og[1];
        results.emplace_back("place", planner.plan_transfer(state, opts->place[2], query));
      }
    }
    const motion::MotionResult& last = results.back().second;
    if (opts->json) {
      nlohmann::ordered_json j;
      j["scene"] = scene->name;
      j["seed"] = opts->seed;
      j["status"] = motion::to_string(last.status);
      for (const auto& [name, r] : results) j[name] = motion_result_json(r);
      ctx.out << j.dump(kJsonIndent) << "\n";
    } else {
      for (const auto& [name, r] : results) print_text(name, r, ctx.out);
    }
    if (!last.ok() && !opts->json) ctx.err << "attache-cli move: " << last.message << "\n";
    ctx.exit_code = exit_code_for(last.status);
  });
}

}  // namespace attache::cli
