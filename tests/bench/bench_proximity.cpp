// Proximity benchmark (issue 3): robot vs scene at random configurations in the paper scenes,
// ours and FCL in the same run, then how pair time grows with the environment mesh size.
//
//   bench_proximity [--configs N] [--growth-queries N] [--scenes a,b] [--no-growth]
//
// Prints Markdown tables (docs/benchmarks.md, section "Proximity"). Times are thread CPU
// microseconds per configuration (per query in the growth table), single thread.
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/primitives.h"
#include "core/scene_loader.h"
#include "proximity/distance_engine.h"
#include "proximity/fcl_distance_engine.h"
#include "proximity/mesh_distance.h"

namespace attache::proximity {
namespace {

constexpr int kDefaultConfigs = 10000;
constexpr int kDefaultGrowthQueries = 2000;
constexpr int kWarmup = 200;
/// Bounded threshold and lower-bound tolerance: the scenes' safety distance scale.
constexpr double kThreshold = 0.01;
constexpr double kTolerance = 0.01;

/// This thread's CPU time: the machine is shared (2 cores, other builds running), so wall-clock
/// figures would measure the neighbours; CPU time of a single-threaded loop does not.
struct Clock {
  using time_point = double;
  static time_point now() {
    timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  }
};

double seconds_since(Clock::time_point t0) { return Clock::now() - t0; }

struct Args {
  int configs = kDefaultConfigs;
  int growth_queries = kDefaultGrowthQueries;
  std::vector<std::string> scenes = {"tables", "dexterity_board"};
  bool growth = true;
};

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "bench_proximity: %s needs a value\n", s.c_str());
        std::exit(64);
      }
      return argv[++i];
    };
    if (s == "--configs")
      a.configs = std::max(1, std::atoi(next().c_str()));
    else if (s == "--growth-queries")
      a.growth_queries = std::max(1, std::atoi(next().c_str()));
    else if (s == "--scenes") {
      a.scenes.clear();
      std::stringstream ss(next());
      for (std::string t; std::getline(ss, t, ',');) a.scenes.push_back(t);
    } else if (s == "--no-growth")
      a.growth = false;
    else {
      std::fprintf(stderr,
                   "usage: bench_proximity [--configs N] [--growth-queries N] "
                   "[--scenes a,b] [--no-growth]\n");
      std::exit(64);
    }
  }
  return a;
}

struct Row {
  std::string what;
  double us = 0;
  double checksum = 0;  // keeps the optimiser honest and shows the modes agree
};

/// Time one pass of `f` over every state, after a warm-up on the first few.
template <class F>
Row time_pass(const std::string& what, const std::vector<SceneState>& states, F&& f) {
  Row r{what};
  for (int i = 0; i < std::min<int>(kWarmup, states.size()); ++i) f(states[i]);
  const auto t0 = Clock::now();
  for (const SceneState& s : states) r.checksum += f(s);
  r.us = 1e6 * seconds_since(t0) / static_cast<double>(states.size());
  return r;
}

void scene_benchmark(const std::string& name, int configs) {
  const std::string path = std::string(ATTACHE_SOURCE_DIR) + "/scenes/" + name + ".yaml";
  auto scene = std::make_shared<const Scene>(load_scene(path));
  const RobotModel& robot = *scene->robot;
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<SceneState> states;
  for (int i = 0; i < configs; ++i) {
    SceneState s = SceneState::initial(*scene);
    for (int k = 0; k < robot.dof(); ++k)
      s.q[k] =
          robot.lower_limits()[k] + (robot.upper_limits()[k] - robot.lower_limits()[k]) * u(rng);
    states.push_back(std::move(s));
  }
  auto t0 = Clock::now();
  const auto ours = make_distance_engine(EngineKind::Ours, scene);
  const double ours_build = seconds_since(t0);
  EngineOptions no_cache_opts;
  no_cache_opts.mesh.use_cache = false;
  const auto ours_nc = make_distance_engine(EngineKind::Ours, scene, no_cache_opts);
  t0 = Clock::now();
  const auto fcl = make_distance_engine(EngineKind::Fcl, scene);
  const double fcl_build = seconds_since(t0);
  const auto wo = ours->make_workspace(), wn = ours_nc->make_workspace(),
             wf = fcl->make_workspace();
  const PairSet set = PairSet::Robot;

  int colliding = 0;
  for (const SceneState& s : states) colliding += fcl->in_collision(s, set, *wf);
  const int pairs = static_cast<int>(ours->pairs(set, states.front()).size());

  auto dist = [set](const DistanceEngine& e, DistanceEngine::Workspace& ws, QueryRequest q) {
    return [&e, &ws, q, set](const SceneState& s) {
      return e.minimum_distance(s, set, q, ws).result.distance;
    };
  };
  std::vector<Row> rows;
  rows.push_back(time_pass("FCL exact distance", states, dist(*fcl, *wf, QueryRequest::exact())));
  rows.push_back(time_pass("FCL collision", states, [&](const SceneState& s) {
    return fcl->in_collision(s, set, *wf) ? 1.0 : 0.0;
  }));
  rows.push_back(
      time_pass("FCL bounded (d >= 1 cm?, seeded minimum)", states, [&](const SceneState& s) {
        return fcl->minimum_distance(s, set, QueryRequest::bounded(kThreshold), *wf)
                       .result.at_least_threshold
                   ? 1.0
                   : 0.0;
      }));
  rows.push_back(time_pass("ours exact distance (lazy cache)", states,
                           dist(*ours, *wo, QueryRequest::exact())));
  rows.push_back(time_pass("ours exact distance (no cache)", states,
                           dist(*ours_nc, *wn, QueryRequest::exact())));
  rows.push_back(time_pass("ours bounded (d >= 1 cm?)", states, [&](const SceneState& s) {
    return ours->minimum_distance(s, set, QueryRequest::bounded(kThreshold), *wo)
                   .result.at_least_threshold
               ? 1.0
               : 0.0;
  }));
  rows.push_back(time_pass("ours bounded (no cache)", states, [&](const SceneState& s) {
    return ours_nc->minimum_distance(s, set, QueryRequest::bounded(kThreshold), *wn)
                   .result.at_least_threshold
               ? 1.0
               : 0.0;
  }));
  rows.push_back(time_pass("ours lower bound (eps 1 cm)", states,
                           dist(*ours, *wo, QueryRequest::lower_bound(kTolerance))));
  rows.push_back(time_pass("ours lower bound (no cache)", states,
                           dist(*ours_nc, *wn, QueryRequest::lower_bound(kTolerance))));
  rows.push_back(time_pass("ours collision", states, [&](const SceneState& s) {
    return ours->in_collision(s, set, *wo) ? 1.0 : 0.0;
  }));

  const double fcl_exact = rows.front().us;
  std::printf("\n### %s: robot (%zu triangles) vs environment (%zu triangles), %d pairs\n\n",
              name.c_str(), robot.total_triangles(), scene->environment_triangles(), pairs);
  std::printf(
      "%d uniform random configurations in the joint limits, %d (%.1f %%) in collision. "
      "Set: PairSet::Robot (links + self pairs). Engine construction: ours %.1f ms, "
      "FCL (OBBRSS build) %.1f ms.\n\n",
      configs, colliding, 100.0 * colliding / configs, 1e3 * ours_build, 1e3 * fcl_build);
  std::printf("| query | us / config | FCL exact / this | checksum |\n|---|---:|---:|---:|\n");
  for (const Row& r : rows)
    std::printf("| %s | %.1f | %.2fx | %.6g |\n", r.what.c_str(), r.us, fcl_exact / r.us,
                r.checksum);
  std::fflush(stdout);
}

/// A link of the robot against a torus of about `triangles` triangles at random poses near it.
void growth_benchmark(int queries) {
  const auto scene = std::make_shared<const Scene>(
      load_scene(std::string(ATTACHE_SOURCE_DIR) + "/scenes/tables.yaml"));
  const RobotModel& robot = *scene->robot;
  int link = robot.link_index("link_4");
  if (link < 0) link = 1;
  auto link_mesh = std::make_shared<const TriangleMesh>(robot.links()[link].collision_L);
  std::printf(
      "\n### Growth: robot link '%s' (%zu triangles) vs a torus (R 0.3 m, r 0.1 m) of n "
      "triangles, %d random poses within 0.6 m of the torus centre, exact distance\n\n",
      robot.links()[link].name.c_str(), link_mesh->num_triangles(), queries);
  std::printf(
      "| n | ours cached us | ours no-cache us | FCL us | FCL / ours cached | FCL / ours "
      "no-cache | FCL build ms |\n|---:|---:|---:|---:|---:|---:|---:|\n");
  for (int n : {1000, 3000, 10000, 30000, 100000}) {
    // nu x nv quads, two triangles each, nu = 2 nv.
    const int nv = std::max(4, static_cast<int>(std::lround(std::sqrt(n / 4.0))));
    const int nu = 2 * nv;
    std::vector<Vec3> v;
    std::vector<Triangle> t;
    for (int i = 0; i < nu; ++i)
      for (int j = 0; j < nv; ++j) {
        const double a = 2 * M_PI * i / nu, b = 2 * M_PI * j / nv;
        v.emplace_back((0.3 + 0.1 * std::cos(b)) * std::cos(a),
                       (0.3 + 0.1 * std::cos(b)) * std::sin(a), 0.1 * std::sin(b));
      }
    auto id = [&](int i, int j) { return static_cast<std::uint32_t>((i % nu) * nv + (j % nv)); };
    for (int i = 0; i < nu; ++i)
      for (int j = 0; j < nv; ++j) {
        t.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
        t.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      }
    auto torus = std::make_shared<const TriangleMesh>(std::move(v), std::move(t));
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<Isometry3> poses;
    for (int q = 0; q < queries; ++q) {
      Eigen::Quaterniond r(u(rng), u(rng), u(rng), u(rng));
      r.normalize();
      Isometry3 X = Isometry3::Identity();
      X.linear() = r.toRotationMatrix();
      X.translation() = Vec3(0.6 * u(rng), 0.6 * u(rng), 0.3 * u(rng));
      poses.push_back(X);
    }
    const DistanceMesh dl(link_mesh), dt(torus);
    MeshDistanceScratch scratch;
    MeshDistanceOptions cached, uncached;
    uncached.use_cache = false;
    auto time_ours = [&](const MeshDistanceOptions& o) {
      for (int q = 0; q < std::min(queries, kWarmup); ++q)
        mesh_distance(dl, poses[q], dt, Isometry3::Identity(), QueryRequest::exact(), scratch,
                      nullptr, o);
      const auto t0 = Clock::now();
      double sum = 0;
      for (const Isometry3& X : poses)
        sum += mesh_distance(dl, X, dt, Isometry3::Identity(), QueryRequest::exact(), scratch,
                             nullptr, o)
                   .distance;
      return std::make_pair(1e6 * seconds_since(t0) / queries, sum);
    };
    const auto [c_us, c_sum] = time_ours(cached);
    const auto [n_us, n_sum] = time_ours(uncached);
    const auto t_build = Clock::now();
    const FclMeshModel fl(*link_mesh), ft(*torus);
    const double build_ms = 1e3 * seconds_since(t_build);
    for (int q = 0; q < std::min(queries, kWarmup); ++q)
      ft.distance(Isometry3::Identity(), fl, poses[q], QueryRequest::exact());
    const auto t0 = Clock::now();
    double f_sum = 0;
    for (const Isometry3& X : poses)
      f_sum += fl.distance(X, ft, Isometry3::Identity(), QueryRequest::exact()).distance;
    const double f_us = 1e6 * seconds_since(t0) / queries;
    std::printf("| %zu | %.1f | %.1f | %.1f | %.2fx | %.2fx | %.1f |\n", torus->num_triangles(),
                c_us, n_us, f_us, f_us / c_us, f_us / n_us, build_ms);
    // The three must agree (FCL up to its own tolerance); a mismatch would void the row.
    if (std::abs(c_sum - n_sum) > 1e-6 * queries || std::abs(c_sum - f_sum) > 1e-4 * queries)
      std::printf("| | WARNING: checksums differ: %.9g %.9g %.9g | | | | | |\n", c_sum, n_sum,
                  f_sum);
    std::fflush(stdout);
  }
}

}  // namespace
}  // namespace attache::proximity

int main(int argc, char** argv) {
  using namespace attache::proximity;
  const Args args = parse(argc, argv);
  for (const std::string& s : args.scenes) scene_benchmark(s, args.configs);
  if (args.growth) growth_benchmark(args.growth_queries);
  return 0;
}
