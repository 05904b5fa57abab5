// attache-cli render: one image of a scene through the off-screen (OSMesa) renderer.

#include <CLI/CLI.hpp>
#include <cmath>
#include <memory>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "app/commands/command.h"
#include "core/error.h"
#include "core/output_file.h"
#include "core/scene_loader.h"
#include "ui/camera.h"
#include "ui/distance_backend.h"
#include "ui/offscreen_renderer.h"
#include "ui/plan_file.h"
#include "ui/view_content.h"

namespace attache::cli {
namespace {

constexpr int kDefaultWidth = 1280;
constexpr int kDefaultHeight = 960;
constexpr int kMinSize = 16;  // [px]

struct RenderArgs {
  std::string scene;
  std::vector<double> config;
  std::string camera;
  std::string eye, target;
  double fov_deg = ui::Camera::kDefaultFovYDeg;
  std::string size = std::to_string(kDefaultWidth) + "x" + std::to_string(kDefaultHeight);
  int samples = ui::OffscreenRenderer::kDefaultSamples;
  std::vector<std::string> highlight;
  bool labels = false;
  bool xray = false;
  bool no_grid = false;
  bool no_shadows = false;
  bool distances = false;
  std::string plan;
  std::optional<int> step;
  std::optional<double> time;
  std::string out;
};

Vec3 parse_point(const std::string& flag, const std::string& text) {
  Vec3 p;
  char c1 = 0, c2 = 0;
  std::istringstream in(text);
  if (!(in >> p.x() >> c1 >> p.y() >> c2 >> p.z()) || c1 != ',' || c2 != ',' ||
      !(in >> std::ws).eof() || !p.allFinite()) {
    throw UsageError(flag + ": expected three comma-separated numbers x,y,z, got '" + text + "'");
  }
  return p;
}

void parse_size(const std::string& text, int& width, int& height) {
  char x = 0;
  std::istringstream in(text);
  if (!(in >> width >> x >> height) || (x != 'x' && x != 'X') || !(in >> std::ws).eof() ||
      width < kMinSize || height < kMinSize || width > ui::OffscreenRenderer::kMaxSize ||
      height > ui::OffscreenRenderer::kMaxSize) {
    throw UsageError("--size: expected WxH with " + std::to_string(kMinSize) + " <= W, H <= " +
                     std::to_string(ui::OffscreenRenderer::kMaxSize) + ", got '" + text + "'");
  }
}

int run_render(const RenderArgs& args, CommandContext& ctx) {
  int width = 0, height = 0;
  parse_size(args.size, width, height);
  if (!args.camera.empty() && (!args.eye.empty() || !args.target.empty()))
    throw UsageError("--camera and --eye/--target exclude each other");
  if (args.eye.empty() != args.target.empty()) throw UsageError("--eye and --target go together");
  if (!(args.fov_deg > 1.0 && args.fov_deg < 170.0))
    throw UsageError("--fov: expected degrees in (1, 170)");
  if (args.plan.empty() && (args.step || args.time)) throw UsageError("--step/--time need --plan");
  // A typo'd folder is reported before the scene is loaded and rendered, as plan and batch do.
  check_output_writable(args.out);
  auto scene = std::make_shared<const Scene>(load_scene(args.scene));
  ui::ViewContent view;
  view.state = ui::initial_world_state(*scene);
  if (!args.config.empty()) {
    const int dof = scene->robot->dof();
    if (static_cast<int>(args.config.size()) != dof) {
      throw UsageError("--config: the robot has " + std::to_string(dof) + " joints, got " +
                       std::to_string(args.config.size()) + " values");
    }
    view.state.q = Eigen::Map<const Eigen::VectorXd>(args.config.data(), dof);
    if (!view.state.q.allFinite()) throw UsageError("--config: values must be finite");
    if (!scene->robot->within_limits(view.state.q))
      ctx.err << "attache-cli render: warning: --config is outside the joint limits\n";
  }
  std::shared_ptr<const ui::PlanPreview> plan;
  if (!args.plan.empty()) {
    plan = ui::read_plan_file(args.plan, scene);
    if (plan->empty()) throw UsageError("--plan: " + args.plan + " has no steps");
    if (args.step && (*args.step < 1 || *args.step > plan->num_steps())) {
      throw UsageError("--step: expected 1.." + std::to_string(plan->num_steps()) + ", got " +
                       std::to_string(*args.step));
    }
    const int k = args.step ? *args.step - 1 : -1;
    double t = k >= 0 ? plan->step_start(k) : 0.0;
    if (args.time) {
      const double limit = k >= 0 ? plan->step_duration(k) : plan->duration();
      if (!(*args.time >= 0 && *args.time <= limit)) {
        throw UsageError("--time: expected 0.." + std::to_string(limit) + " s" +
                         (k >= 0 ? " into step " + std::to_string(k + 1) : " into the plan"));
      }
      t += *args.time;
    }
    if (!args.config.empty()) throw UsageError("--config and --plan exclude each other");
    view.state = plan->state_at(t);
    view.plan = plan;
    view.trajectory_step = k >= 0 ? k : plan->step_at(t);
  }
  for (const auto& p : args.highlight) {
    if (!scene->find_place(p)) {
      std::string valid;
      for (const auto& place : scene->places) valid += (valid.empty() ? "" : ", ") + place.name;
      throw UsageError("--highlight: unknown place '" + p + "' (places: " + valid + ")");
    }
  }
  view.scene_style.highlighted_places = args.highlight;
  view.scene_style.xray_statics = args.xray;
  view.scene_style.object_labels = args.labels;
  view.scene_style.place_labels = args.labels;
  view.distance_style.safety_distance = scene->options.safety_distance;
  view.distance_style.labels = args.labels;

  if (args.distances) {
    const auto backend = ui::make_distance_backend(scene);
    if (!backend->available()) throw UsageError("--distances: " + backend->unavailable_reason());
    view.show_distances = true;
    view.distances = backend->distances(view.state);
  }

  ui::OffscreenRenderer offscreen(args.samples);
  ui::ScenePainter painter(scene, offscreen.renderer());
  const Aabb bounds = painter.bounds(view.state);
  const double aspect = double(width) / double(height);
  ui::Camera camera;
  if (!args.eye.empty()) {
    const Vec3 eye = parse_point("--eye", args.eye), target = parse_point("--target", args.target);
    if ((eye - target).norm() < ui::Camera::kMinDistance)
      throw UsageError("--eye and --target must be at least 5 cm apart");
    camera = ui::Camera::look_at(eye, target, args.fov_deg);
  } else {
    camera = ui::camera_preset(args.camera.empty() ? "default" : args.camera, *scene,
                               painter.focus_bounds(view.state), aspect);
  }

  ui::FrameContent frame;
  ui::compose_frame(painter, view, frame);
  ui::RenderOptions options = ui::render_options_for(bounds);
  options.floor_grid = !args.no_grid;
  options.shadows = !args.no_shadows;
  const ui::Image image = offscreen.render(frame, camera, width, height, options);
  ui::write_png(image, args.out);
  ctx.out << "wrote " << args.out << " (" << width << "x" << height << ", scene '" << scene->name
          << "')\n";
  return static_cast<int>(ExitCode::Success);
}

}  // namespace

void add_render_command(CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd =
      app.add_subcommand("render", "Render a scene to a PNG image off-screen (no display needed)");
  cmd->add_option("scene", args->scene, "Scene file (YAML)")->required();
  cmd->add_option("--config", args->config,
                  "Arm configuration q1 ... qn [rad] (default: the scene's)")
      ->expected(1, -1);
  cmd->add_option("--camera", args->camera,
                  "Named view: the scene's cameras, or default, front, back, left, right, top");
  cmd->add_option("--eye", args->eye, "Camera position x,y,z [m] (with --target)");
  cmd->add_option("--target", args->target, "Point looked at x,y,z [m] (with --eye)");
  cmd->add_option("--fov", args->fov_deg, "Vertical field of view [deg] for --eye/--target");
  cmd->add_option("--size", args->size, "Image size WxH in pixels")->capture_default_str();
  cmd->add_option("--samples", args->samples, "Multisampling (1 = off)")->capture_default_str();
  cmd->add_option("--highlight", args->highlight, "Places to highlight")->expected(1, -1);
  cmd->add_flag("--labels", args->labels, "Label objects, places and distance lines");
  cmd->add_flag("--xray", args->xray, "Draw static objects translucent");
  cmd->add_flag("--no-grid", args->no_grid, "No floor grid");
  cmd->add_flag("--no-shadows", args->no_shadows, "No shadows");
  cmd->add_flag("--distances", args->distances,
                "Draw closest-point lines between robot and objects, coloured by distance");
  cmd->add_option("--plan", args->plan, "Plan file (JSON) written by attache-cli plan --out");
  cmd->add_option("--step", args->step, "Plan step to show (1-based) with its trajectory");
  cmd->add_option("--time", args->time,
                  "Time [s] into --step (or into the whole plan without --step); default 0");
  cmd->add_option("--out", args->out, "Output PNG file")->required();
  cmd->callback([args, &ctx] { ctx.exit_code = run_render(*args, ctx); });
}

}  // namespace attache::cli
