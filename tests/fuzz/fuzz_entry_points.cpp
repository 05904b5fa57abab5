#include "tests/fuzz/fuzz_entry_points.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <utility>

#include "core/error.h"
#include "core/mesh_io.h"
#include "core/robot_model.h"
#include "core/scene_loader.h"
#include "planner/symbolic/pddl_parser.h"
#include "planner/symbolic/plan_reader.h"
#include "planner/symbolic/plan_validator.h"

namespace attache::fuzz {
namespace fs = std::filesystem;

namespace {

std::string as_text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

std::string source_dir(const char* sub) {
  return (fs::path(ATTACHE_SOURCE_DIR) / sub).string();
}

void require(bool ok, const std::string& what) {
  if (!ok) throw InvariantViolation(what);
}

/// Runs `reader`; typed user errors are the expected way to reject input.
void accept_or_reject(const std::function<void()>& reader) {
  try {
    reader();
  } catch (const Error& e) {
    // Rejected with a typed error: the CLI turns it into a message and an exit code.
    static const bool verbose = std::getenv("ATTACHE_FUZZ_VERBOSE") != nullptr;
    if (verbose) std::fprintf(stderr, "rejected: %s\n", e.what());
  }
}

void check_mesh(const TriangleMesh& mesh) {
  require(!mesh.empty(), "load_mesh returned an empty mesh instead of throwing");
  for (const Triangle& t : mesh.triangles())
    for (int k = 0; k < 3; ++k)
      require(static_cast<std::size_t>(t[k]) < mesh.num_vertices(), "triangle index out of range");
  for (const Vec3& v : mesh.vertices()) require(v.allFinite(), "non-finite vertex");
}

/// A per-process scratch folder (pid in the name: parallel fuzz jobs must not share files).
const fs::path& scratch_dir() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("attache-fuzz-" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

}  // namespace

const std::vector<std::string> kMeshExtensions = {".obj", ".stl", ".ply", ".dae", ".off", ".glb"};

void fuzz_pddl(const std::uint8_t* data, std::size_t size) {
  const std::string text = as_text(data, size);
  const std::size_t split = text.find(kPddlProblemSeparator);
  const std::string domain_text = text.substr(0, split);
  accept_or_reject([&] {
    std::vector<symbolic::Warning> warnings;
    const symbolic::Domain domain =
        symbolic::parse_domain(domain_text, "fuzz-domain.pddl", warnings);
    if (split == std::string::npos) return;
    const std::string problem_text = text.substr(split + std::string(kPddlProblemSeparator).size());
    symbolic::parse_problem(problem_text, "fuzz-problem.pddl", domain, warnings);
  });
}

void fuzz_scene(const std::uint8_t* data, std::size_t size) {
  accept_or_reject([&] {
    const Scene scene = load_scene_from_string(as_text(data, size), "fuzz-scene.yaml",
                                               source_dir("tests/fuzz/scene_base"));
    if (scene.robot)
      require(scene.q_initial.size() == scene.robot->dof(),
              "initial configuration size differs from the robot's DOF");
    require(scene.q_initial.allFinite(), "non-finite initial configuration");
  });
}

void fuzz_urdf(const std::uint8_t* data, std::size_t size) {
  accept_or_reject([&] {
    const auto robot = RobotModel::from_urdf_string(as_text(data, size),
                                                    source_dir("resources/robot"), "fuzz.urdf");
    require(robot != nullptr, "from_urdf_string returned null");
    require(!robot->links().empty(), "robot without links");
  });
}

void fuzz_mesh(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return;
  const std::string& ext = kMeshExtensions[data[0] % kMeshExtensions.size()];
  const fs::path file = scratch_dir() / ("input" + ext);
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  accept_or_reject([&] { check_mesh(load_mesh(file.string())); });
}

void fuzz_plan(const std::uint8_t* data, std::size_t size) {
  // Parsed once: the task is fixed, only the plan text varies.
  static const auto task = [] {
    std::vector<symbolic::Warning> warnings;
    const std::string dir = std::string(ATTACHE_SOURCE_DIR) + "/tests/fuzz/plan_task/";
    auto domain = std::make_unique<symbolic::Domain>(
        symbolic::parse_domain_file(dir + "domain.pddl", warnings));
    auto problem = std::make_unique<symbolic::Problem>(
        symbolic::parse_problem_file(dir + "problem.pddl", *domain, warnings));
    return std::make_pair(std::move(domain), std::move(problem));
  }();
  const symbolic::Domain& domain = *task.first;
  const symbolic::Problem& problem = *task.second;
  accept_or_reject([&] {
    const symbolic::Plan plan =
        symbolic::read_plan(as_text(data, size), "fuzz.plan", domain, problem);
    symbolic::PlanValidator validator(domain, problem, nullptr);
    const symbolic::ValidationResult result = validator.validate(plan);
    require(result.steps_applied <= plan.steps.size(), "more steps applied than the plan has");
    require(!result.valid || result.steps_applied == plan.steps.size(),
            "plan valid although not every step was applied");
    require(result.valid || !result.reason.empty(), "invalid plan without a reason");
  });
}

const std::vector<std::string>& fuzz_target_names() {
  static const std::vector<std::string> names = {"pddl", "scene", "urdf", "mesh", "plan"};
  return names;
}

void fuzz_dispatch(const std::string& target, const std::string& data) {
  using Entry = void (*)(const std::uint8_t*, std::size_t);
  static const std::map<std::string, Entry> entries = {{"pddl", &fuzz_pddl},
                                                       {"scene", &fuzz_scene},
                                                       {"urdf", &fuzz_urdf},
                                                       {"mesh", &fuzz_mesh},
                                                       {"plan", &fuzz_plan}};
  const auto it = entries.find(target);
  if (it == entries.end()) throw std::invalid_argument("unknown fuzz target '" + target + "'");
  it->second(reinterpret_cast<const std::uint8_t*>(data.data()), data.size());
}

}  // namespace attache::fuzz
