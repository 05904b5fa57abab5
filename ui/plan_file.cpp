#include "ui/plan_file.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.h"
#include "planner/modules/domain_encoding.h"

namespace attache::ui {

namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& source, const std::string& message) {
  throw ParseError(SourceLocation{source, 0, 0}, message);
}

int movable_or_fail(const Scene& scene, const std::string& name, const std::string& source) {
  const int i = movable_index(scene, name);
  if (i < 0) fail(source, "unknown object '" + name + "' (not in scene '" + scene.name + "')");
  return i;
}

}  // namespace

std::shared_ptr<const PlanPreview> parse_plan_json(const std::string& text,
                                                   std::shared_ptr<const Scene> scene,
                                                   const std::string& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    fail(source, std::string("not valid JSON: ") + e.what());
  }
  try {
    if (!j.is_object() || j.value("format", "") != "attache-plan")
      fail(source, "not a plan file (expected \"format\": \"attache-plan\")");
    if (!j.contains("steps")) fail(source, "the plan has no \"steps\" (written without geometry?)");
    std::vector<PlanStepPreview> steps;
    int held = -1;
    for (const auto& s : j.at("steps")) {
      PlanStepPreview p;
      p.label = "(" + s.at("action").get<std::string>();
      for (const auto& a : s.at("args")) p.label += " " + a.get<std::string>();
      p.label += ")";
      const auto& traj = s.at("trajectory");
      const auto t = traj.at("t").get<std::vector<double>>();
      const auto q = traj.at("q").get<std::vector<std::vector<double>>>();
      if (t.size() != q.size()) fail(source, "step " + p.label + ": t and q differ in length");
      for (std::size_t i = 0; i < t.size(); ++i)
        p.trajectory.push_back(
            {t[i], Eigen::Map<const Eigen::VectorXd>(q[i].data(), Eigen::Index(q[i].size()))});
      const int release = traj.value("release_index", -1);
      if (release >= 0 && release < int(t.size())) p.event_waypoint = release;
      const int held_after =
          s.at("held_after").is_null()
              ? -1
              : movable_or_fail(*scene, s.at("held_after").get<std::string>(), source);
      if (held >= 0 && held_after != held) p.release_at_end = scene->movables[held].name;
      if (held_after >= 0 && held_after != held) p.grasp_at_end = scene->movables[held_after].name;
      for (const auto& [name, pose] : s.at("poses_after").items()) {
        movable_or_fail(*scene, name, source);
        const auto v = pose.get<std::vector<double>>();
        if (v.size() != std::size_t(manipulation::kPoseFluents))
          fail(source, "pose of '" + name + "' has the wrong size");
        p.object_poses_after.emplace_back(name, manipulation::decode_pose(v.data()));
      }
      held = held_after;
      steps.push_back(std::move(p));
    }
    return std::make_shared<const PlanPreview>(std::move(scene), std::move(steps), source);
  } catch (const json::exception& e) {
    fail(source, std::string("malformed plan: ") + e.what());
  }
}

std::shared_ptr<const PlanPreview> read_plan_file(const std::string& path,
                                                  std::shared_ptr<const Scene> scene) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileNotFoundError(path, std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  return parse_plan_json(text.str(), std::move(scene), path);
}

}  // namespace attache::ui
