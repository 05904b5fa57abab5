#include "planner/integrated/integrated_planner.h"

#include <dlfcn.h>

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>

#include "core/error.h"
#include "core/scene_loader.h"
#include "planner/integrated/module_stopper.h"
#include "planner/integrated/occupancy.h"
#include "planner/integrated/problem_generator.h"
#include "planner/modules/data_paths.h"
#include "planner/modules/domain_encoding.h"
#include "planner/modules/manipulation_report.h"
#include "planner/symbolic/module_loader.h"
#include "planner/symbolic/module_runtime.h"
#include "planner/symbolic/pddl_parser.h"
#include "planner/symbolic/plan_validator.h"
#include "planner/symbolic/planner.h"

namespace attache::integrated {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using nlohmann::json;

constexpr const char* kInitFunction = "initManipulation";
constexpr const char* kInformedDomain = "scenes/domains/manipulation_informed.pddl";

std::mutex& run_mutex() {
  static std::mutex m;
  return m;
}

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// CPU time of the whole process (every thread) [s].
double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

/// The manipulation library, opened by us too: keeps the very instance the planner loads alive
/// (with its trajectory cache) until the plan is validated, and gives the extension symbols.
class LibraryHandle {
 public:
  explicit LibraryHandle(const std::string& path) : path_(path) {
    handle_ = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle_ == nullptr) {
      const char* e = dlerror();
      throw ModuleLoadError(
          path + ": cannot load the manipulation module library: " + (e ? e : "unknown error"));
    }
    report_ = reinterpret_cast<attacheManipulationReportType>(
        dlsym(handle_, manipulation::kReportSymbol));
    calls_ =
        reinterpret_cast<attacheManipulationCallsType>(dlsym(handle_, manipulation::kCallsSymbol));
    cancel_ = reinterpret_cast<attacheManipulationSetCancelFlagType>(
        dlsym(handle_, manipulation::kSetCancelFlagSymbol));
    if (!report_ || !calls_ || !cancel_) {
      dlclose(handle_);
      throw ModuleLoadError(path + ": not Attaché's manipulation module library (no " +
                            manipulation::kReportSymbol + ")");
    }
  }
  ~LibraryHandle() {
    cancel_(nullptr);
    dlclose(handle_);
  }
  LibraryHandle(const LibraryHandle&) = delete;
  LibraryHandle& operator=(const LibraryHandle&) = delete;

  std::string report() const { return report_(); }
  long calls() const { return calls_(); }
  void set_cancel(const std::atomic<bool>* flag) const { cancel_(flag); }

 private:
  std::string path_;
  void* handle_ = nullptr;
  attacheManipulationReportType report_ = nullptr;
  attacheManipulationCallsType calls_ = nullptr;
  attacheManipulationSetCancelFlagType cancel_ = nullptr;
};

symbolic::ModuleSearchPath search_path(const IntegratedOptions& o) {
  symbolic::ModuleSearchPath p;
  p.dirs = o.module_path;
  p.dirs.push_back(ATTACHE_MANIPULATION_MODULE_DIR);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    p.dirs.push_back((exe.parent_path() / "modules").string());
    p.dirs.push_back((exe.parent_path() / ".." / "lib").string());
  }
  return p;
}

/// The file the symbolic planner's loader will open for the manipulation init function.
std::string library_path(const symbolic::Domain& domain, const symbolic::ModuleOption& init,
                         const symbolic::ModuleSearchPath& path) {
  symbolic::ModuleLoader loader(path);
  std::error_code ec;
  std::string tried;
  for (const std::string& c : loader.candidates(init.library, domain.file)) {
    if (fs::is_regular_file(c, ec)) return fs::absolute(c).string();
    tried += (tried.empty() ? "" : ", ") + c;
  }
  throw ModuleLoadError(init.where.str() + ": error: module library '" + init.library +
                        "' not found (tried " + tried + ")");
}

/// Points the module options at an absolute scene file (the problem's folder first) and applies
/// the overrides. Returns the init entry.
symbolic::ModuleOption& prepare_module_options(symbolic::Problem& problem,
                                               const IntegratedOptions& o,
                                               std::uint64_t& seed_out) {
  symbolic::ModuleOption* init = nullptr;
  for (symbolic::ModuleOption& m : problem.module_options)
    if (m.function == kInitFunction) init = &m;
  if (init == nullptr)
    throw Error(ExitCode::DataError,
                (problem.file.empty() ? problem.name : problem.file) +
                    ": error: not a manipulation problem: no (:moduleoptions (" + kInitFunction +
                    "@... scene=FILE ...))");
  const std::string base =
      problem.file.empty() ? std::string() : fs::path(problem.file).parent_path().string();
  std::vector<std::string> args;
  bool have_scene = false;
  for (const std::string& a : init->args) {
    const std::string key = a.substr(0, a.find('='));
    const std::string value = a.find('=') == std::string::npos ? "" : a.substr(a.find('=') + 1);
    if (key == "scene") {
      have_scene = true;
      const std::string file = o.scene_override.empty()
                                   ? manipulation::resolve_data_path(value, base)
                                   : manipulation::resolve_data_path(o.scene_override);
      args.push_back("scene=" + fs::absolute(file).string());
    } else if ((key == "seed" && o.seed) || (key == "budget" && o.call_budget_seconds) ||
               (key == "threads" && o.threads) || (key == "safety" && o.safety_distance) ||
               key == "informed") {
      continue;  // replaced below (informed= follows the domain this run uses)
    } else {
      if (key == "seed") seed_out = std::strtoull(value.c_str(), nullptr, 10);
      args.push_back(a);
    }
  }
  if (!have_scene && !o.scene_override.empty())
    args.push_back("scene=" +
                   fs::absolute(manipulation::resolve_data_path(o.scene_override)).string());
  if (o.seed) {
    args.push_back("seed=" + std::to_string(*o.seed));
    seed_out = *o.seed;
  }
  if (o.call_budget_seconds) args.push_back("budget=" + number(*o.call_budget_seconds));
  if (o.threads) args.push_back("threads=" + std::to_string(*o.threads));
  if (o.safety_distance) args.push_back("safety=" + number(*o.safety_distance));
  // Geometric knowledge in the heuristic: occupancy as (free ?p) facts (add_free_facts) and the
  // modules' relaxed answers from the grasps that failed (docs/integration.md).
  // informed=1: the modules know a put-down needs (free ?p), so the relaxed check's ways to a
  // place avoid places that never become free (FailureMemo::set_freeable_places).
  if (o.informed) {
    args.push_back("knowledge=1");
    args.push_back("informed=1");
  }
  init->args = std::move(args);
  return *init;
}

Isometry3 pose_of(const json& v) {
  std::vector<double> p = v.get<std::vector<double>>();
  if (p.size() != manipulation::kPoseFluents) throw std::runtime_error("bad pose in module report");
  return manipulation::decode_pose(p.data());
}

Eigen::VectorXd vector_of(const json& v) {
  const std::vector<double> q = v.get<std::vector<double>>();
  return Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size()));
}

PlanGeometry geometry_from_report(const json& report, const Scene& scene) {
  const manipulation::DomainEncoding enc(scene);
  PlanGeometry g;
  g.movables = enc.movables();
  const auto poses = [&](const json& map) {
    std::vector<Isometry3> out;
    for (const std::string& name : enc.movables()) out.push_back(pose_of(map.at(name)));
    return out;
  };
  g.q_initial = vector_of(report.at("initial").at("q"));
  g.X_WM_initial = poses(report.at("initial").at("poses"));
  for (const json& s : report.at("steps")) {
    StepGeometry st;
    st.action = s.at("action");
    st.args = s.at("args").get<std::vector<std::string>>();
    st.status = s.at("status");
    st.message = s.at("message");
    st.cached = s.at("cached");
    st.t = s.at("trajectory").at("t").get<std::vector<double>>();
    for (const json& q : s.at("trajectory").at("q")) st.q.push_back(vector_of(q));
    st.release_index = s.value("release_index", -1);
    st.X_WM_after = poses(s.at("poses_after"));
    st.held_after =
        s.at("held_after").is_null() ? -1 : enc.find_movable(s.at("held_after").get<std::string>());
    st.held_grasp_after = s.at("held_grasp_after");
    st.motion_seconds = s.at("motion").value("seconds", 0.0);
    st.nodes_added = s.at("motion").value("nodes_added", 0);
    g.steps.push_back(std::move(st));
  }
  return g;
}

IntegratedResult run(const symbolic::Domain& domain, symbolic::Problem problem,
                     const IntegratedOptions& o) {
  std::lock_guard<std::mutex> lock(run_mutex());
  const auto t0 = Clock::now();
  const double cpu0 = process_cpu_seconds();
  IntegratedResult out;
  out.problem_name = problem.name;
  out.problem_file = problem.file;
  std::uint64_t seed = 1;
  const symbolic::ModuleOption& init = prepare_module_options(problem, o, seed);
  out.seed = seed;
  std::optional<double> module_safety;  // the safety= the modules run with, if any
  for (const std::string& a : init.args) {
    if (a.rfind("scene=", 0) == 0) out.scene_file = a.substr(6);
    if (a.rfind("safety=", 0) == 0) module_safety = std::strtod(a.c_str() + 7, nullptr);
  }
  // Read once for the occupancy facts and again only if the modules planned in another file
  // (a scene load with its meshes is ~0.1 s of CPU, a tenth of a class I run).
  std::shared_ptr<Scene> scene_file;
  std::string scene_file_path;
  const auto scene_at = [&](const std::string& path) {
    std::error_code ec;
    if (!scene_file || !fs::equivalent(scene_file_path, path, ec)) {
      scene_file = std::make_shared<Scene>(load_scene(path));
      scene_file_path = path;
    }
    return scene_file;
  };
  if (o.informed) {
    // The facts with the safety distance the modules use, so that the modules' never-free places
    // (informed=1, computed from the same scene) are exactly the facts' never-free ones.
    const std::shared_ptr<Scene> facts_scene = scene_at(out.scene_file);
    add_free_facts(problem, domain, *facts_scene,
                   module_safety.value_or(facts_scene->options.safety_distance));
  }

  symbolic::PlannerOptions po;
  symbolic::parse_search_algorithm(o.search, po);
  po.limits.time_limit_seconds = o.time_limit_seconds;
  po.limits.node_limit = o.node_limit;
  po.module_path = search_path(o);
  LibraryHandle library(library_path(domain, init, po.module_path));
  symbolic::CancellationToken token;
  po.limits.cancel = &token;
  constexpr double kProgressInterval = 0.25;
  po.limits.progress_interval_seconds = kProgressInterval;
  po.limits.progress = [&](const symbolic::SearchProgress& p) {
    if (o.cancel != nullptr && o.cancel->load()) token.cancel();
    if (o.progress) o.progress({"search", p.expanded, library.calls(), seconds_since(t0)});
  };
  if (o.cancel != nullptr && o.cancel->load()) token.cancel();

  const symbolic::PlanResult r = [&] {
    // Geometric calls stop at the deadline or on cancel; validation below keeps only the
    // caller's flag, so a plan found just before the deadline is still checked in full.
    // The search sees the caller's flag within the stopper's poll, not only at its progress
    // reports (every kProgressInterval): a GUI cancel waited up to 0.25 s for the next one.
    const ModuleStopper stopper(o.cancel, o.time_limit_seconds, t0, [&token] { token.cancel(); });
    library.set_cancel(stopper.flag());
    // Grounding, then the module library's init builds the initial roadmap.
    if (o.progress) o.progress({"roadmap", 0, 0, seconds_since(t0)});
    symbolic::PlanResult result = symbolic::plan(domain, problem, po);
    library.set_cancel(o.cancel);
    // Once the flag is up every geometric check fails, so the search can run out of states
    // before it polls its own limits: that is no proof of unsolvability.
    if (result.status == symbolic::SearchStatus::Unsolvable) {
      if (o.cancel != nullptr && o.cancel->load())
        result.status = symbolic::SearchStatus::Cancelled;
      else if (stopper.deadline_passed())
        result.status = symbolic::SearchStatus::TimedOut;
    }
    return result;
  }();
  out.status = r.status;
  out.solved = r.status == symbolic::SearchStatus::Solved;
  out.algorithm = r.algorithm;
  out.warnings = r.warnings;
  for (const symbolic::PlannedStep& s : r.steps) {
    out.plan.push_back(s.name);
    out.starts.push_back(s.start);
    out.durations.push_back(s.duration);
  }
  IntegratedStats& st = out.stats;
  st.planning_seconds = r.total_seconds;
  st.grounding_seconds = r.grounding_seconds;
  st.search_seconds = r.search_seconds;
  st.geometry_seconds = r.module_seconds;
  st.expanded = r.search.expanded;
  st.generated = r.search.generated;
  st.evaluated = r.search.evaluated;
  for (const symbolic::ModuleReport& m : r.modules) {
    st.module_calls += m.calls;
    st.planner_cache_hits += m.cache_hits;
  }

  const json report = json::parse(library.report());
  if (report.contains("stats")) {
    const json& ms = report["stats"];
    st.geometric_checks = ms.value("transit_calls", 0L) + ms.value("transfer_calls", 0L);
    st.failed_checks = ms.value("transit_failures", 0L) + ms.value("transfer_failures", 0L);
    st.trajectory_cache_hits = ms.value("cache_hits", 0L);
    st.trajectory_cache_misses = ms.value("cache_misses", 0L);
    st.roadmap_nodes = ms.value("roadmap_nodes", 0);
    st.roadmap_edges = ms.value("roadmap_edges", 0);
    st.roadmap_seconds = ms.value("prepare_seconds", 0.0);
    st.roadmap_cpu_seconds = ms.value("prepare_cpu_seconds", 0.0);
    st.geometry_cpu_seconds = ms.value("geometry_cpu_seconds", 0.0);
    st.relaxed_calls = ms.value("relaxed_calls", 0L);
    st.timed_out_calls = ms.value("timed_out_calls", 0L);
    st.never_free_places = ms.value("never_free_places", 0);
  }
  st.search_peak_memory_bytes = symbolic::peak_memory_bytes();

  if (out.solved) {
    if (report.contains("error"))
      throw Error(ExitCode::Internal,
                  "manipulation module report: " + report["error"].get<std::string>());
    std::shared_ptr<Scene> scene = scene_at(report.at("scene").get<std::string>());
    scene->options.safety_distance = report.at("safety_distance").get<double>();
    std::shared_ptr<const Scene> shared = std::move(scene);
    scene_file.reset();
    out.geometry = geometry_from_report(report, *shared);
    if (o.validate) {
      if (o.progress) o.progress({"validation", st.expanded, library.calls(), seconds_since(t0)});
      const auto tv = Clock::now();
      const double cpu_v = process_cpu_seconds();
      // Symbolic: the independent lifted validator re-checks every condition, module conditions
      // included. Its runtime is not initialised again on purpose: the session of the search
      // (same library instance, kept loaded by `library`) answers from its cache for the states
      // the plan passes through; a state the search never showed would be planned afresh.
      symbolic::ModuleRuntime runtime(domain, problem, po.module_path);
      symbolic::PlanValidator validator(domain, problem, &runtime);
      symbolic::Plan plan;
      plan.file = "<plan>";
      for (const symbolic::PlannedStep& s : r.steps) {
        symbolic::PlanStep p;
        p.action = s.schema;
        p.args = s.args;
        p.has_start = p.has_duration = true;
        p.start = s.start;
        p.duration = s.duration;
        plan.steps.push_back(std::move(p));
      }
      const symbolic::ValidationResult v = validator.validate(plan);
      out.symbolic_valid = v.valid;
      if (!v.valid)
        out.invalid_reason =
            "symbolic: " +
            (v.failed_step >= 0 ? "step " + std::to_string(v.failed_step + 1) + ": "
                                : std::string()) +
            v.reason;
      const double cpu_g = process_cpu_seconds();
      out.geometric = GeometricValidator(shared).validate(out.geometry, o.cancel);
      st.geometric_validation_cpu_seconds = process_cpu_seconds() - cpu_g;
      out.geometric_valid = out.geometric.valid;
      if (!out.geometric.valid && out.invalid_reason.empty())
        out.invalid_reason = "geometric: " + out.geometric.reason;
      out.valid = out.symbolic_valid && out.geometric_valid;
      if (out.geometric.cancelled) {
        // The dense check is most of the time after the search; a cancel during it must stop
        // it, and a plan whose check did not finish is not reported as a solution.
        out.status = symbolic::SearchStatus::Cancelled;
        out.solved = false;
        out.invalid_reason = "validation cancelled";
      }
      st.validation_seconds = seconds_since(tv);
      st.validation_cpu_seconds = process_cpu_seconds() - cpu_v;
    }
  }
  st.total_seconds = seconds_since(t0);
  st.cpu_seconds = process_cpu_seconds() - cpu0;
  st.peak_memory_bytes = symbolic::peak_memory_bytes();
  return out;
}

symbolic::Domain load_domain(const IntegratedOptions& o, std::vector<symbolic::Warning>& w) {
  if (!o.domain.empty()) return symbolic::parse_domain_file(o.domain, w);
  return symbolic::parse_domain_file(o.informed ? manipulation::resolve_data_path(kInformedDomain)
                                                : manipulation::default_domain_path(),
                                     w);
}

}  // namespace

IntegratedResult plan_problem_file(const std::string& problem_path, const IntegratedOptions& o) {
  std::vector<symbolic::Warning> warnings;
  const symbolic::Domain domain = load_domain(o, warnings);
  symbolic::Problem problem = symbolic::parse_problem_file(problem_path, domain, warnings);
  IntegratedResult r = run(domain, std::move(problem), o);
  for (const auto& w : warnings) r.warnings.push_back(w.str());
  return r;
}

IntegratedResult plan_scene_goal(const std::string& scene_path, const std::string& goal,
                                 const IntegratedOptions& o) {
  const std::string file = manipulation::resolve_data_path(scene_path);
  const Scene scene = load_scene(file);
  const manipulation::DomainEncoding encoding(scene);
  ProblemOptions p;
  p.name = scene.name + "-goal";
  p.goal = goal.empty() ? scene.options.default_goal : goal;
  if (p.goal.empty()) throw UsageError(scene_path + " has no default_goal; give a goal");
  p.scene_reference = fs::absolute(file).string();
  p.seed = o.seed.value_or(1);
  const std::string text = generate_problem(scene, encoding, p);
  std::vector<symbolic::Warning> warnings;
  const symbolic::Domain domain = load_domain(o, warnings);
  symbolic::Problem problem = parse_generated_problem(
      text, "<problem generated from " + scene_path + ">", domain, warnings);
  IntegratedOptions options = o;
  options.scene_override.clear();
  IntegratedResult r = run(domain, std::move(problem), options);
  for (const auto& w : warnings) r.warnings.push_back(w.str());
  return r;
}

std::string ipc_plan_text(const IntegratedResult& r) {
  std::string out;
  char buf[64];
  for (std::size_t i = 0; i < r.plan.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.3f: ", r.starts[i]);
    out += buf + r.plan[i];
    std::snprintf(buf, sizeof buf, " [%.3f]\n", r.durations[i]);
    out += buf;
  }
  return out;
}

}  // namespace attache::integrated
