// Proximity benchmark (issue 3): robot vs scene at random configurations in the paper scenes,
// ours and FCL in the same run, then how pair time grows with the environment mesh size.
//
//   bench_proximity [--configs N] [--growth-queries N] [--scenes a,b] [--no-growth]
//                   [--support-only]
//
// Prints Markdown tables (docs/benchmarks.md, section "Proximity"). Times are thread CPU
// microseconds per configuration (per query in the growth table), single thread. The support
// table compares GJK's support mapping by linear scan (before hulls) and by hill climbing on
// the hulls of the robot's decomposition nodes, and GJK calls with either, in the same run.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/primitives.h"
#include "core/scene_loader.h"
#include "proximity/convex_hull.h"
#include "proximity/distance_engine.h"
#include "proximity/fcl_distance_engine.h"
#include "proximity/gjk.h"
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

double seconds_since(Clock::time_point t0) {
  return Clock::now() - t0;
}

struct Args {
  int configs = kDefaultConfigs;
  int growth_queries = kDefaultGrowthQueries;
  std::vector<std::string> scenes = {"tables", "dexterity_board"};
  bool growth = true;
  bool support_only = false;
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
    else if (s == "--support-only")
      a.support_only = true;
    else {
      std::fprintf(stderr,
                   "usage: bench_proximity [--configs N] [--growth-queries N] "
                   "[--scenes a,b] [--no-growth] [--support-only]\n");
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

/// Support mapping and GJK on the vertex sets GJK meets in the planner: the robot links'
/// decomposition nodes down to 8 vertices, grouped by size. Directions follow a slow random
/// walk (consecutive GJK directions are close), so the climb's warm start is as in GJK.
void support_benchmark() {
  constexpr int kCalls = 100000;
  constexpr int kGjkPairs = 20000;
  constexpr double kWalkStep = 0.3;
  const auto scene = std::make_shared<const Scene>(
      load_scene(std::string(ATTACHE_SOURCE_DIR) + "/scenes/tables.yaml"));
  struct NodeSet {
    const TriangleMesh* mesh;
    const DecompositionNode* node;
    std::unique_ptr<ConvexHull> hull;
  };
  std::vector<std::unique_ptr<DistanceMesh>> meshes;
  std::vector<NodeSet> sets;
  double build_s = 0;
  for (const auto& link : scene->robot->links()) {
    if (link.collision_L.empty()) continue;
    meshes.push_back(
        std::make_unique<DistanceMesh>(std::make_shared<const TriangleMesh>(link.collision_L)));
    std::vector<const DecompositionNode*> level = {&meshes.back()->root()};
    while (!level.empty()) {
      std::vector<const DecompositionNode*> next;
      for (const DecompositionNode* n : level) {
        if (n->vertices.size() < 8) continue;
        const auto t0 = Clock::now();
        auto hull = std::make_unique<ConvexHull>(meshes.back()->mesh().vertices().data(),
                                                 n->vertices.data(),
                                                 static_cast<std::uint32_t>(n->vertices.size()));
        build_s += seconds_since(t0);
        sets.push_back({&meshes.back()->mesh(), n, std::move(hull)});
        if (n->triangles.size() >= 2)
          for (int c = 0; c < 2; ++c) next.push_back(n->child(c, meshes.back()->mesh()));
      }
      level = std::move(next);
    }
  }
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0, 1);
  std::vector<Vec3> dirs(kCalls);
  Vec3 d = Vec3::UnitX();
  for (Vec3& x : dirs) {
    d = (d + kWalkStep * Vec3(g(rng), g(rng), g(rng))).normalized();
    x = d;
  }
  const int buckets[] = {8, 16, 32, 64, 128, 256};
  std::printf(
      "\n### Support mapping: robot link decomposition nodes (tables scene), %d directions per "
      "node on a random walk, ns per call; %zu node hulls built in %.2f ms\n\n",
      kCalls, sets.size(), 1e3 * build_s);
  std::printf(
      "| vertices | nodes | mean hull vertices | linear scan (before) | hull scan | hull climb "
      "(warm) | scan / climb |\n|---|---:|---:|---:|---:|---:|---:|\n");
  for (int b = 0; b + 1 < 6; ++b) {
    double t_lin = 0, t_scan = 0, t_climb = 0, hull_vertices = 0, checksum = 0;
    int nodes = 0;
    for (const NodeSet& ns : sets) {
      const std::size_t n = ns.node->vertices.size();
      if (n < static_cast<std::size_t>(buckets[b]) || n >= static_cast<std::size_t>(buckets[b + 1]))
        continue;
      ++nodes;
      hull_vertices += ns.hull->size();
      const VertexSet set{ns.mesh->vertices().data(), ns.node->vertices.data(),
                          static_cast<std::uint32_t>(n)};
      auto t0 = Clock::now();
      for (const Vec3& x : dirs) checksum += support_index(set, x);
      t_lin += seconds_since(t0);
      t0 = Clock::now();
      for (const Vec3& x : dirs) checksum += ns.hull->support_scan(x);
      t_scan += seconds_since(t0);
      std::uint32_t warm = ConvexHull::kColdStart;
      t0 = Clock::now();
      for (const Vec3& x : dirs) checksum += warm = ns.hull->support(x, warm);
      t_climb += seconds_since(t0);
    }
    if (!nodes) continue;
    const double per = 1e9 / (static_cast<double>(nodes) * kCalls);
    std::printf("| %d-%d | %d | %.1f | %.1f | %.1f | %.1f | %.2fx |\n", buckets[b],
                buckets[b + 1] - 1, nodes, hull_vertices / nodes, t_lin * per, t_scan * per,
                t_climb * per, t_lin / t_climb);
  }
  // GJK between random pairs of these sets at random poses, with and without the hulls.
  std::uniform_int_distribution<std::size_t> pick(0, sets.size() - 1);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  struct Job {
    const NodeSet *a, *b;
    Isometry3 X_AB;
  };
  std::vector<Job> jobs;
  for (int i = 0; i < kGjkPairs; ++i) {
    Eigen::Quaterniond q(g(rng), g(rng), g(rng), g(rng));
    q.normalize();
    Isometry3 X = Isometry3::Identity();
    X.linear() = q.toRotationMatrix();
    X.translation() = Vec3(u(rng), u(rng), u(rng));
    jobs.push_back({&sets[pick(rng)], &sets[pick(rng)], X});
  }
  auto run = [&](bool hulls) {
    double sum = 0;
    long iterations = 0;
    const auto t0 = Clock::now();
    for (const Job& j : jobs) {
      // The nodes' own hulls: the planner's policy of which nodes get one.
      const VertexSet a{j.a->mesh->vertices().data(), j.a->node->vertices.data(),
                        static_cast<std::uint32_t>(j.a->node->vertices.size()),
                        hulls ? j.a->node->hull(*j.a->mesh) : nullptr};
      const VertexSet b{j.b->mesh->vertices().data(), j.b->node->vertices.data(),
                        static_cast<std::uint32_t>(j.b->node->vertices.size()),
                        hulls ? j.b->node->hull(*j.b->mesh) : nullptr};
      const GjkResult r = gjk_distance(a, b, j.X_AB);
      sum += r.lower_bound;
      iterations += r.iterations;
    }
    return std::make_tuple(1e6 * seconds_since(t0) / kGjkPairs, sum,
                           static_cast<double>(iterations) / kGjkPairs);
  };
  const auto t_nodes = Clock::now();
  int node_hulls = 0;
  for (const NodeSet& ns : sets) node_hulls += ns.node->hull(*ns.mesh) != nullptr;
  const double node_hull_ms = 1e3 * seconds_since(t_nodes);
  const auto [us_lin, sum_lin, it_lin] = run(false);
  const auto [us_hull, sum_hull, it_hull] = run(true);
  std::printf(
      "\nGJK on %d random pairs of those nodes (random rotation, offsets within 0.3 m), hulls "
      "where the planner builds them (%d of %zu nodes, built in %.2f ms beforehand): linear "
      "scan %.2f us/call, hulls %.2f us/call (%.2fx); %.2f / %.2f iterations per call; "
      "checksums %.12g / %.12g\n",
      kGjkPairs, node_hulls, sets.size(), node_hull_ms, us_lin, us_hull, us_lin / us_hull, it_lin,
      it_hull, sum_lin, sum_hull);
  std::fflush(stdout);
}

}  // namespace
}  // namespace attache::proximity

int main(int argc, char** argv) {
  using namespace attache::proximity;
  const Args args = parse(argc, argv);
  support_benchmark();
  if (args.support_only) return 0;
  for (const std::string& s : args.scenes) scene_benchmark(s, args.configs);
  if (args.growth) growth_benchmark(args.growth_queries);
  return 0;
}
