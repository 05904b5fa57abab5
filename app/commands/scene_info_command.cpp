#include "app/commands/scene_info_command.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <string>

#include "app/commands/command.h"
#include "core/error.h"
#include "core/scene_loader.h"

namespace attache::cli {
namespace {

constexpr int kJsonIndent = 2;

std::string format_vec(const Eigen::Ref<const Eigen::VectorXd>& v, int precision = 3) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(precision) << "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) s << (i ? ", " : "") << v[i];
  s << "]";
  return s.str();
}

std::string format_pose(const Isometry3& X) {
  // URDF convention R = Rz(yaw) Ry(pitch) Rx(roll), the one scene files use.
  const Eigen::Matrix3d R = X.linear();
  const Vec3 rpy(std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)),
                 std::atan2(R(1, 0), R(0, 0)));
  return "xyz " + format_vec(X.translation()) + " rpy " + format_vec(rpy);
}

std::size_t width_of_names(const Scene& scene) {
  std::size_t w = 4;
  for (const auto& o : scene.statics) w = std::max(w, o.name.size());
  for (const auto& o : scene.movables) w = std::max(w, o.name.size());
  for (const auto& p : scene.places) w = std::max(w, p.name.size());
  return w + 2;
}

}  // namespace

void print_scene_summary(const Scene& scene, std::ostream& out) {
  const RobotModel& robot = *scene.robot;
  const int w = static_cast<int>(width_of_names(scene));
  out << "Scene '" << scene.name << "'";
  if (!scene.source_path.empty()) out << " (" << scene.source_path << ")";
  out << "\n\nRobot '" << robot.name() << "': " << robot.dof() << " DOF, " << robot.links().size()
      << " links, " << robot.total_triangles() << " collision triangles\n"
      << "  urdf:      " << scene.robot_urdf_path << "\n"
      << "  base pose: " << format_pose(scene.X_WR) << "\n"
      << "  initial configuration [rad]: " << format_vec(scene.q_initial) << "\n";

  out << "\nOptions: safety distance " << scene.options.safety_distance << " m, default goal "
      << (scene.options.default_goal.empty() ? "(none)" : scene.options.default_goal) << "\n";

  out << "\nStatic objects: " << scene.statics.size() << ", " << scene.static_triangles()
      << " triangles\n";
  for (const SceneObject& o : scene.statics)
    out << "  " << std::left << std::setw(w) << o.name << std::right << std::setw(6)
        << o.mesh_O.num_triangles() << " triangles  at " << format_vec(o.X_WO.translation())
        << (o.mesh_O.is_closed() ? "" : "  (open mesh)") << "\n";

  out << "\nMovable objects: " << scene.movables.size() << ", " << scene.movable_triangles()
      << " triangles\n";
  for (const MovableObject& o : scene.movables) {
    out << "  " << std::left << std::setw(w) << o.name << std::right << std::setw(6)
        << o.mesh_O.num_triangles() << " triangles  "
        << (o.initial_place.empty() ? "at " + format_vec(o.X_WO.translation())
                                    : "on " + o.initial_place)
        << (o.mesh_O.is_closed() ? "" : "  (open mesh)") << "\n"
        << "  " << std::string(w, ' ') << "grasps (" << o.grasps.size() << "):";
    for (const Grasp& g : o.grasps) out << " " << g.name;
    out << "\n";
  }

  out << "\nPlaces: " << scene.places.size() << "\n";
  for (const Place& p : scene.places)
    out << "  " << std::left << std::setw(w) << p.name << "on " << std::setw(w) << p.support
        << std::right << "at " << format_vec(p.X_WP.translation()) << "\n";

  if (!scene.cameras.empty()) {
    out << "\nCameras:";
    for (const CameraPreset& c : scene.cameras) out << " " << c.name;
    out << "\n";
  }

  out << "\nEnvironment: " << scene.environment_triangles() << " triangles (static "
      << scene.static_triangles() << " + movable " << scene.movable_triangles() << "); robot "
      << robot.total_triangles() << " triangles\n";
}

nlohmann::ordered_json scene_summary_json(const Scene& scene) {
  using nlohmann::ordered_json;
  const RobotModel& robot = *scene.robot;
  ordered_json j;
  j["scene"] = scene.name;
  j["source"] = scene.source_path;
  j["robot"] = {{"name", robot.name()},
                {"dof", robot.dof()},
                {"links", robot.links().size()},
                {"triangles", robot.total_triangles()},
                {"urdf", scene.robot_urdf_path}};
  ordered_json statics = ordered_json::array();
  for (const SceneObject& o : scene.statics)
    statics.push_back({{"name", o.name}, {"triangles", o.mesh_O.num_triangles()}});
  j["static"] = std::move(statics);
  ordered_json movables = ordered_json::array();
  for (const MovableObject& o : scene.movables) {
    ordered_json grasps = ordered_json::array();
    for (const Grasp& g : o.grasps) grasps.push_back(g.name);
    movables.push_back({{"name", o.name},
                        {"triangles", o.mesh_O.num_triangles()},
                        {"grasps", std::move(grasps)},
                        {"place", o.initial_place}});
  }
  j["movable"] = std::move(movables);
  ordered_json places = ordered_json::array();
  for (const Place& p : scene.places) places.push_back(p.name);
  j["places"] = std::move(places);
  ordered_json cameras = ordered_json::array();
  for (const CameraPreset& c : scene.cameras) cameras.push_back(c.name);
  j["cameras"] = std::move(cameras);
  j["options"] = {{"safety_distance", scene.options.safety_distance},
                  {"default_goal", scene.options.default_goal}};
  j["static_triangles"] = scene.static_triangles();
  j["movable_triangles"] = scene.movable_triangles();
  j["environment_triangles"] = scene.environment_triangles();
  return j;
}

void add_scene_info_command(CLI::App& app, CommandContext& ctx) {
  struct Options {
    std::string scene;
    bool json = false;
  };
  auto opts = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "scene-info", "Load a scene file and print its robot, objects, places and grasps");
  sub->add_option("scene", opts->scene, "Scene file (YAML, see docs/formats.md)")->required();
  sub->add_flag("--json", opts->json, "Print one JSON object instead of text");
  sub->callback([opts, &ctx] {
    const Scene scene = load_scene(opts->scene);
    if (opts->json)
      ctx.out << scene_summary_json(scene).dump(kJsonIndent) << "\n";
    else
      print_scene_summary(scene, ctx.out);
    ctx.exit_code = static_cast<int>(ExitCode::Success);
  });
}

}  // namespace attache::cli
