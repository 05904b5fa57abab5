// Resource bounds and determinism of the planning commands, end to end through attache-cli
// (issue 8): --memory-limit stops planning with exit 3 and no output file, --reproducible output
// is byte-identical across runs (and thread counts), batch results do not depend on --jobs, and
// the integrated planner honours its time limit and cancellation.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <future>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "app/commands/json_measurements.h"
#include "app/commands/memory_limit.h"
#include "core/scene_loader.h"
#include "planner/integrated/batch_runner.h"
#include "planner/integrated/integrated_planner.h"
#include "tests/app/cli_runner.h"
#include "tests/robustness/counter_task.h"

namespace attache {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using test::run_cli;

constexpr double kBytesPerMegabyte = 1024.0 * 1024.0;
constexpr int kExitResourceLimit = 3;
constexpr int kExitTimedOut = 2;
constexpr double kTimeLimitTolerance = 0.05;  // the issue's bound
#if defined(ATTACHE_SANITIZED) || defined(__SANITIZE_ADDRESS__)
// The 5 % is the product's bound, held by the Release suite (CI). Under ASan + UBSan each
// operation that cannot poll (one lazy convex-hull build in a distance query: ~65 ms of CPU)
// costs ~10x more, and on a loaded machine the planner stopped up to 0.49 s after a 3 s limit
// although every geometric loop polls (docs/robustness.md); the allowance above the limit is
// scaled like the GUI test's cancel bound, not dropped.
constexpr double kSanitizerSlowdown = 4;
#else
constexpr double kSanitizerSlowdown = 1;
#endif
/// The slowest tables problem with the paper's blind heuristic (--no-informed): ~2 s on the
/// 2026-12-17 VM (it was ~18 s CPU when chosen), for the tests that compare whole runs.
const char* kSlowProblem = "scenes/tables/class2-02.pddl";
/// A goal no plan reaches — two objects on one place — that neither the delete relaxation nor the
/// blind heuristic sees: the search keeps expanding (and calling the geometric modules) until it
/// is stopped, however fast planning gets. The time-limit and cancellation tests need that; a
/// solvable problem finished before the limit on a faster machine and the test skipped.
const char* kUnreachableGoal = "(and (on red_box table2_p2) (on bottle1 table2_p2))";
const char* kUnreachableScene = "scenes/tables.yaml";

std::string source(const std::string& rel) {
  return (fs::path(ATTACHE_SOURCE_DIR) / rel).string();
}

std::string read(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

using test::counter_domain;
using test::counter_problem;

/// The counter plus `noise` independent toggles the goal does not care about: every expansion
/// queues many new states, so the search's memory grows steadily.
std::string noisy_counter_domain(int bits, int noise) {
  std::string d = counter_domain(bits);
  d.replace(d.find(":strips"), 7, ":strips :negative-preconditions");
  std::ostringstream extra;
  for (int i = 0; i < noise; ++i) extra << " (n" << i << ")";
  d.insert(d.find(")\n", d.find("(:predicates")), extra.str());
  std::ostringstream actions;
  for (int i = 0; i < noise; ++i) {
    actions << "  (:action flip" << i << " :parameters () :precondition (n" << i
            << ") :effect (not (n" << i << ")))\n";
    actions << "  (:action flop" << i << " :parameters () :precondition (not (n" << i
            << ")) :effect (n" << i << "))\n";
  }
  d.insert(d.rfind(")"), actions.str());
  return d;
}

/// A task whose grounding alone needs gigabytes (a 3-parameter action over `objects` objects):
/// the symbolic planner's grounding does not poll cancellation.
std::string grounding_hog_domain() {
  return "(define (domain hog) (:requirements :strips :typing) (:types t) (:constants o0 o1 o2 - "
         "t)\n"
         "  (:predicates (linked ?a ?b ?c - t) (goal-reached))\n"
         "  (:action link :parameters (?a ?b ?c - t) :effect (linked ?a ?b ?c))\n"
         "  (:action finish :parameters () :precondition (linked o0 o1 o2) :effect "
         "(goal-reached)))\n";
}

std::string grounding_hog_problem(int objects) {
  std::ostringstream p;
  p << "(define (problem h) (:domain hog) (:objects";
  for (int i = 3; i < objects; ++i) p << " o" << i;
  p << " - t) (:init) (:goal (goal-reached)))\n";
  return p.str();
}

struct ExeResult {
  int code = -1;
  std::string output;  ///< stdout and stderr
};

#ifdef ATTACHE_CLI_EXECUTABLE
/// Runs the attache-cli executable (for outcomes that may end the process).
ExeResult run_exe(const std::vector<std::string>& args) {
  std::string command = std::string("'") + ATTACHE_CLI_EXECUTABLE + "'";
  for (const std::string& a : args) command += " '" + a + "'";
  command += " 2>&1";
  ExeResult r;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) r.output.append(buffer, n);
  const int status = ::pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

/// Peak resident set (MB) of one attache-cli run, output discarded; negative if it did not run.
double peak_resident_mb(const std::vector<std::string>& args) {
  std::vector<std::string> argv_text{ATTACHE_CLI_EXECUTABLE};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::FILE* null = std::freopen("/dev/null", "w", stdout);
    null = std::freopen("/dev/null", "w", stderr);
    (void)null;
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  int status = 0;
  rusage usage{};
  if (pid < 0 || ::wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) ||
      WEXITSTATUS(status) != 0)
    return -1;
  constexpr double kKilobytesPerMegabyte = 1024.0;
  return static_cast<double>(usage.ru_maxrss) / kKilobytesPerMegabyte;  // Linux: kilobytes
}
#endif

class CliBounds : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("attache_cli_bounds_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name), std::ios::binary) << text;
    return path(name);
  }
  /// A limit `headroom_mb` above what this process holds now.
  static std::string limit_above_now(double headroom_mb) {
    return std::to_string(
        static_cast<long>(cli::resident_set_bytes() / kBytesPerMegabyte + headroom_mb));
  }

  fs::path dir_;
};

// ---- memory limit ------------------------------------------------------------------------------

TEST_F(CliBounds, ResidentSetSizeIsMeasured) {
  const std::size_t before = cli::resident_set_bytes();
  ASSERT_GT(before, 0u);
  std::vector<char> block(64 * 1024 * 1024, 1);  // touched: resident
  EXPECT_GE(cli::resident_set_bytes(), before + block.size() / 2);
}

TEST_F(CliBounds, MemoryLimitStopsTheSymbolicSearchWithExitThree) {
  constexpr int kBits = 30;   // 2^30 states: never finishes
  constexpr int kNoise = 40;  // 2^40 more: memory grows with every expansion
  const std::string d = write("counter.pddl", noisy_counter_domain(kBits, kNoise));
  const std::string p = write("count.pddl", counter_problem(kBits));
  const std::string limit = limit_above_now(6);
  const auto t0 = Clock::now();
  // The time limit only keeps a broken memory limit from hanging the test.
  const auto r = run_cli({"plan", d, p, "--memory-limit", limit, "--time-limit", "300"});
  EXPECT_EQ(r.code, kExitResourceLimit) << r.err;
  EXPECT_NE(r.err.find("plan: memory limit of " + limit + " MB reached (resident set "),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("; search stopped"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << "no plan may be printed: " << r.out;
  EXPECT_LT(seconds_since(t0), 300);

  const auto j = run_cli({"plan", d, p, "--memory-limit", limit, "--time-limit", "300", "--json"});
  EXPECT_EQ(j.code, kExitResourceLimit) << j.err;
  const auto parsed = nlohmann::json::parse(j.out);
  EXPECT_EQ(parsed["status"], "memory-limit");
  EXPECT_NE(parsed["error"].get<std::string>().find("memory limit of"), std::string::npos);
}

TEST_F(CliBounds, MemoryLimitNotReachedChangesNothing) {
  const std::string d = write("counter.pddl", counter_domain(5));
  const std::string p = write("count.pddl", counter_problem(5));
  const auto plain = run_cli({"plan", d, p});
  const auto limited = run_cli({"plan", d, p, "--memory-limit", limit_above_now(1024)});
  EXPECT_EQ(plain.code, 0) << plain.err;
  EXPECT_EQ(limited.code, 0) << limited.err;
  EXPECT_EQ(limited.out, plain.out);
}

#ifdef ATTACHE_CLI_EXECUTABLE
TEST_F(CliBounds, MemoryLimitStopsIntegratedPlanningWithoutAnOutputFile) {
  // A fixed limit goes stale as the planner's memory changes (45 MB was 20 MB below this
  // problem's peak once and 1 MB above it later), so the limit lies halfway between what
  // attache-cli holds before planning (its libraries: `--version`) and what an unlimited run of
  // the problem peaks at. Planning itself has to grow across it, and does so before plan.json is
  // written (the peak comes before the output).
  const std::vector<std::string> plan_args{"plan", "--problem", source(kSlowProblem), "--seed",
                                           "1"};
  const double idle_mb = peak_resident_mb({"--version"});
  const double peak_mb = peak_resident_mb(plan_args);
  ASSERT_GT(idle_mb, 0);
  ASSERT_GT(peak_mb, idle_mb);
  const std::string limit = std::to_string(static_cast<long>((idle_mb + peak_mb) / 2));

  const std::string out = path("plan.json");
  const auto r = run_exe({"plan", "--problem", source(kSlowProblem), "--seed", "1",
                          "--memory-limit", limit, "--time-limit", "300", "--out", out});
  EXPECT_EQ(r.code, kExitResourceLimit) << "limit " << limit << " MB: " << r.output;
  EXPECT_NE(r.output.find("memory limit of " + limit + " MB reached"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out)) << "a partial plan.json was written";
}

TEST_F(CliBounds, MemoryLimitEndsAPhaseThatIgnoresCancellation) {
  constexpr int kObjects = 110;  // 1.3 million ground actions
  const std::string d = write("hog.pddl", grounding_hog_domain());
  const std::string p = write("hog-p.pddl", grounding_hog_problem(kObjects));
  const std::string limit =
      std::to_string(static_cast<long>(cli::resident_set_bytes() / kBytesPerMegabyte + 120));
  const auto r = run_exe({"plan", d, p, "--memory-limit", limit});
  EXPECT_EQ(r.code, kExitResourceLimit) << r.output;
  EXPECT_NE(r.output.find("memory limit of " + limit + " MB reached"), std::string::npos)
      << r.output;
}
#endif

TEST_F(CliBounds, MemoryLimitMustNotBeNegative) {
  const auto r = run_cli({"plan", "--scene", source("scenes/tables.yaml"), "--memory-limit", "-5"});
  EXPECT_EQ(r.code, 64);
  EXPECT_NE(r.err.find("plan: --memory-limit: must not be negative (got -5)"), std::string::npos)
      << r.err;
}

// ---- determinism -------------------------------------------------------------------------------

TEST_F(CliBounds, MeasurementKeysAreTimesAndMemoryOnly) {
  for (const char* key : {"seconds", "total_seconds", "motion_seconds", "peak_memory_bytes"})
    EXPECT_TRUE(cli::is_measurement_key(key)) << key;
  for (const char* key : {"start", "duration", "t", "q", "expanded", "seconds_x", "_seconds"})
    EXPECT_FALSE(cli::is_measurement_key(key)) << key;
  EXPECT_EQ(cli::strip_measurements(
                R"({"a": 1, "stats": {"total_seconds": 2.5, "expanded": 3},
                    "steps": [{"motion_seconds": 0.1, "t": [0, 1]}], "peak_memory_bytes": 9})",
                -1),
            R"({"a":1,"stats":{"expanded":3},"steps":[{"t":[0,1]}]})");
}

TEST_F(CliBounds, SymbolicJsonIsByteIdenticalWithReproducible) {
  const std::string d = write("counter.pddl", counter_domain(8));
  const std::string p = write("count.pddl", counter_problem(8));
  const auto first = run_cli({"plan", d, p, "--json", "--reproducible"});
  ASSERT_EQ(first.code, 0) << first.err;
  EXPECT_EQ(first.out.find("_seconds"), std::string::npos);
  EXPECT_NE(first.out.find("\"expanded\""), std::string::npos);
  for (int run = 0; run < 2; ++run)
    EXPECT_EQ(run_cli({"plan", d, p, "--json", "--reproducible"}).out, first.out);
  // Without the flag the times are there (so the flag is what removes them).
  EXPECT_NE(run_cli({"plan", d, p, "--json"}).out.find("\"total_seconds\""), std::string::npos);
}

TEST_F(CliBounds, ScenePlanFileIsByteIdenticalAcrossRunsAndThreadCounts) {
  // A generous per-call budget: the geometric calls end by finding their answer, not by the
  // clock (wall-clock budgets are the one thing load can change).
  std::vector<std::string> files;
  for (const char* threads : {"1", "2"}) {
    files.push_back(path(std::string("plan-") + std::to_string(files.size()) + ".json"));
    const auto r =
        run_cli({"plan", "--scene", source("scenes/tables.yaml"), "--seed", "7", "--budget", "120",
                 "--threads", threads, "--reproducible", "--out", files.back()});
    ASSERT_EQ(r.code, 0) << r.err;
  }
  const std::string reference = read(files[0]);
  const auto j = nlohmann::json::parse(reference);
  ASSERT_TRUE(j["solved"].get<bool>());
  ASSERT_FALSE(j["steps"].empty());
  EXPECT_GT(j["steps"][0]["trajectory"]["q"].size(), 1u);
  EXPECT_EQ(reference.find("_seconds"), std::string::npos);
  EXPECT_EQ(read(files[1]), reference) << "plan.json depends on the roadmap thread count";
}

#ifdef ATTACHE_CLI_EXECUTABLE
TEST_F(CliBounds, BatchResultsDoNotDependOnJobs) {
  integrated::BatchOptions o;
  o.problems = {source("scenes/tables/class1-01.pddl")};
  o.runs = 2;
  o.seed = 3;
  o.threads = 1;
  o.time_limit_seconds = 300;
  o.executable = ATTACHE_CLI_EXECUTABLE;
  o.extra_args = {"--budget", "120"};
  o.jobs = 1;
  const auto serial = integrated::run_batch(o);
  o.jobs = 2;
  const auto parallel = integrated::run_batch(o);
  ASSERT_EQ(serial.size(), 2u);
  ASSERT_EQ(parallel.size(), serial.size());
  for (std::size_t i = 0; i < serial.size(); ++i) {
    SCOPED_TRACE("run " + std::to_string(i));
    const auto& a = serial[i];
    const auto& b = parallel[i];
    EXPECT_EQ(a.exit_code, 0) << a.error;
    EXPECT_TRUE(a.valid) << a.error;
    EXPECT_EQ(a.seed, o.seed + i);
    EXPECT_EQ(b.seed, a.seed);
    EXPECT_EQ(b.exit_code, a.exit_code);
    EXPECT_EQ(b.solved, a.solved);
    EXPECT_EQ(b.valid, a.valid);
    EXPECT_EQ(b.plan_length, a.plan_length);
    EXPECT_EQ(b.module_calls, a.module_calls);
    EXPECT_EQ(b.geometric_checks, a.geometric_checks);
    EXPECT_EQ(b.failed_checks, a.failed_checks);
  }
}
#endif

// ---- time limit and cancellation of the integrated planner --------------------------------------

TEST_F(CliBounds, IntegratedPlanningHonoursItsTimeLimit) {
  // The limit bounds planning; reading the scene (meshes through assimp) comes before it and is
  // measured separately here, then taken off the command's wall-clock time.
  constexpr double kLimit = 3.0;
  const auto t_load = Clock::now();
  load_scene(source("scenes/tables.yaml"));
  const double load_seconds = seconds_since(t_load);
  const auto t0 = Clock::now();
  const auto r =
      run_cli({"plan", "--scene", source(kUnreachableScene), "--goal", kUnreachableGoal,
               "--no-informed", "--time-limit", std::to_string(kLimit), "--no-validate"});
  const double elapsed = seconds_since(t0) - load_seconds;
  if (r.code != kExitTimedOut && elapsed < kLimit)
    GTEST_SKIP() << "finished (exit " << r.code << ") after " << elapsed
                 << " s, before the limit: nothing to check";
  EXPECT_EQ(r.code, kExitTimedOut) << r.err;
  EXPECT_LE(elapsed, kLimit * (1 + kTimeLimitTolerance * kSanitizerSlowdown))
      << "scene loading took " << load_seconds << " s\n"
      << r.err;
}

TEST_F(CliBounds, IntegratedPlanningStopsSoonAfterCancel) {
  constexpr double kRunBeforeCancel = 1.5;
  constexpr double kCancelBound = 0.5;  // the GUI test asserts 0.2 s in a quiet GUI build
  std::atomic<bool> cancel{false};
  integrated::IntegratedOptions o;
  o.threads = 1;
  o.time_limit_seconds = 300;
  o.cancel = &cancel;
  o.informed = false;
  auto result = std::async(std::launch::async, [&] {
    return integrated::plan_scene_goal(source(kUnreachableScene), kUnreachableGoal, o);
  });
  if (result.wait_for(std::chrono::duration<double>(kRunBeforeCancel)) == std::future_status::ready)
    GTEST_SKIP() << "planning finished before it could be cancelled";
  const auto t0 = Clock::now();
  cancel.store(true);
  const integrated::IntegratedResult r = result.get();
  const double latency = seconds_since(t0);
  EXPECT_EQ(r.status, symbolic::SearchStatus::Cancelled);
  EXPECT_FALSE(r.solved);
  EXPECT_LT(latency, kCancelBound);
  std::printf("integrated planner stopped %.3f s after cancel\n", latency);
}

}  // namespace
}  // namespace attache
