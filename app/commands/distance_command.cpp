#include "app/commands/distance_command.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "core/error.h"
#include "core/scene_loader.h"
#include "proximity/distance_engine.h"

namespace attache::cli {
namespace {

constexpr int kJsonIndent = 2;
constexpr int kTextPrecision = 6;
/// Joint limits are compared with this slack so that a limit typed back from printed output
/// (rounded) is still accepted.
constexpr double kLimitSlack = 1e-9;

std::string vec3(const Vec3& v) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(kTextPrecision) << "[" << v.x() << ", " << v.y() << ", "
    << v.z() << "]";
  return s.str();
}

nlohmann::ordered_json json_vec3(const Vec3& v) {
  return {v.x(), v.y(), v.z()};
}

struct Options {
  std::string scene;
  std::vector<double> config;
  std::string engine = "ours";
  std::string pairs = "robot";
  double max_distance = std::numeric_limits<double>::infinity();
  bool json = false;
};

void run(const Options& o, CommandContext& ctx) {
  const std::optional<proximity::EngineKind> kind = proximity::parse_engine_kind(o.engine);
  if (!kind) throw UsageError("distance: --engine must be 'ours' or 'fcl', not '" + o.engine + "'");
  if (o.pairs != "all" && o.pairs != "robot")
    throw UsageError("distance: --pairs must be 'all' or 'robot', not '" + o.pairs + "'");
  if (!(o.max_distance >= 0)) throw UsageError("distance: --max-distance must be >= 0 (metres)");
  auto scene = std::make_shared<const Scene>(load_scene(o.scene));
  const RobotModel& robot = *scene->robot;
  proximity::SceneState state = proximity::SceneState::initial(*scene);
  if (!o.config.empty()) {
    state.q = Eigen::Map<const Eigen::VectorXd>(o.config.data(),
                                                static_cast<Eigen::Index>(o.config.size()));
    check_configuration(robot, state.q);
  }
  const proximity::PairSet set =
      o.pairs == "all" ? proximity::PairSet::All : proximity::PairSet::Robot;
  const auto engine = proximity::make_distance_engine(*kind, scene);
  std::vector<proximity::PairDistance> pairs = engine->all_distances(state, set, o.max_distance);
  std::stable_sort(pairs.begin(), pairs.end(),
                   [](const auto& x, const auto& y) { return x.distance < y.distance; });
  const auto& bodies = engine->bodies();

  if (o.json) {
    nlohmann::ordered_json j;
    j["scene"] = scene->name;
    j["engine"] = proximity::engine_name(*kind);
    j["pairs_set"] = o.pairs;
    j["configuration"] = std::vector<double>(state.q.data(), state.q.data() + state.q.size());
    if (std::isfinite(o.max_distance)) j["max_distance"] = o.max_distance;
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const auto& p : pairs)
      list.push_back({{"a", bodies[p.body_a].name},
                      {"b", bodies[p.body_b].name},
                      {"distance", p.distance},
                      {"point_a", json_vec3(p.p_W)},
                      {"point_b", json_vec3(p.q_W)},
                      {"intersecting", p.intersecting}});
    j["pairs"] = std::move(list);
    ctx.out << j.dump(kJsonIndent) << "\n";
  } else {
    std::size_t wa = 1, wb = 1;
    for (const auto& p : pairs) {
      wa = std::max(wa, bodies[p.body_a].name.size());
      wb = std::max(wb, bodies[p.body_b].name.size());
    }
    ctx.out << "Scene '" << scene->name << "', engine " << proximity::engine_name(*kind)
            << ", pairs " << o.pairs << ", configuration [";
    for (Eigen::Index i = 0; i < state.q.size(); ++i) ctx.out << (i ? ", " : "") << state.q[i];
    ctx.out << "] rad\n"
            << pairs.size() << " pairs, nearest first (distance [m], closest points in "
            << "world [m]):\n";
    for (const auto& p : pairs)
      ctx.out << "  " << std::left << std::setw(static_cast<int>(wa)) << bodies[p.body_a].name
              << "  " << std::setw(static_cast<int>(wb)) << bodies[p.body_b].name << std::right
              << "  " << std::fixed << std::setprecision(kTextPrecision) << p.distance << "  "
              << vec3(p.p_W) << "  " << vec3(p.q_W)
              << (p.intersecting ? "  touching or intersecting" : "") << "\n";
    ctx.out.unsetf(std::ios::floatfield);
  }
  ctx.exit_code = static_cast<int>(ExitCode::Success);
}

}  // namespace

void check_configuration(const RobotModel& robot, const Eigen::VectorXd& q) {
  if (q.size() != robot.dof()) {
    std::ostringstream s;
    s << "distance: --config needs " << robot.dof() << " values (one per actuated joint:";
    for (int i = 0; i < robot.dof(); ++i) s << " " << robot.joints()[robot.joint_of_q(i)].name;
    s << "), got " << q.size();
    throw UsageError(s.str());
  }
  for (int i = 0; i < robot.dof(); ++i) {
    const double lo = robot.lower_limits()[i], hi = robot.upper_limits()[i];
    if (!std::isfinite(q[i]) || q[i] < lo - kLimitSlack || q[i] > hi + kLimitSlack) {
      std::ostringstream s;
      s << "distance: --config value " << i + 1 << " (" << q[i] << ") for joint '"
        << robot.joints()[robot.joint_of_q(i)].name << "' is outside its limits [" << lo << ", "
        << hi << "]";
      throw UsageError(s.str());
    }
  }
}

void add_distance_command(CLI::App& app, CommandContext& ctx) {
  auto opts = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "distance", "Distances and closest points between robot and world at one configuration");
  sub->add_option("scene", opts->scene, "Scene file (YAML, see docs/formats.md)")->required();
  sub->add_option("--config", opts->config,
                  "Arm configuration q1 .. qn [rad or m], one per actuated joint (default: the "
                  "scene's initial configuration); spaces or commas")
      ->delimiter(',')
      ->expected(1, std::numeric_limits<int>::max());
  sub->add_option("--engine", opts->engine, "Distance engine: ours | fcl")->capture_default_str();
  sub->add_option("--pairs", opts->pairs,
                  "robot: links and held object vs world, and robot self-pairs; all: also movable "
                  "objects vs everything")
      ->capture_default_str();
  sub->add_option("--max-distance", opts->max_distance,
                  "Only report pairs closer than this [m] (default: every pair)");
  sub->add_flag("--json", opts->json,
                "Print one JSON object; each entry of 'pairs' has a, b, distance, point_a, "
                "point_b, intersecting");
  sub->callback([opts, &ctx] { run(*opts, ctx); });
}

}  // namespace attache::cli
