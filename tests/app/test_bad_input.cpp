// The bad-input catalogue (docs/robustness.md): one test per row, driven through
// attache::cli::run exactly as a user runs attache-cli. Each checks the exit code, the precise
// message (with file:line:column where the input has one) and that no output file is left behind.
// Rows of subcommands that are not registered yet skip with a message.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli.h"
#include "core/error.h"

namespace attache {
namespace {
namespace fs = std::filesystem;

struct CliResult {
  int code = -1;
  std::string out;
  std::string err;
};

CliResult run_cli(std::vector<std::string> args) {
  args.insert(args.begin(), "attache-cli");
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  CliResult r;
  r.code = cli::run(static_cast<int>(argv.size()), argv.data(), out, err);
  r.out = out.str();
  r.err = err.str();
  return r;
}

int code(ExitCode c) {
  return static_cast<int>(c);
}

std::string source(const std::string& rel) {
  return (fs::path(ATTACHE_SOURCE_DIR) / rel).string();
}

bool has_command(const std::string& name) {
  return run_cli({name, "--help"}).code == 0;
}

#define REQUIRE_COMMAND(name) \
  if (!has_command(name)) GTEST_SKIP() << "attache-cli " << name << " is not registered yet"

class BadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() /
        ("attache-bad-input-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  /// A scene that extends the shipped tables scene by `extra` (YAML appended after `extends`).
  std::string tables_variant(const std::string& extra) {
    return write("scene.yaml",
                 "name: variant\nextends: " + source("scenes/tables.yaml") + "\n" + extra);
  }

  fs::path dir_;
};

// Expects `r` to fail with `expected` and an error message containing every needle.
void expect_failure(const CliResult& r, ExitCode expected,
                    const std::vector<std::string>& needles) {
  EXPECT_EQ(r.code, code(expected)) << "stderr: " << r.err;
  for (const std::string& n : needles)
    EXPECT_NE(r.err.find(n), std::string::npos) << "missing '" << n << "' in stderr: " << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  // A failed command prints no partial result (plan, problem, scene summary) on stdout.
  EXPECT_TRUE(r.out.empty()) << "stdout of a failed command: " << r.out;
}

// ---- scene files ------------------------------------------------------------------------------

TEST_F(BadInput, SceneFileMissing) {
  expect_failure(run_cli({"scene-info", path("nope.yaml")}), ExitCode::NoInput,
                 {path("nope.yaml") + ": cannot read file: no such file"});
}

TEST_F(BadInput, SceneYamlSyntaxError) {
  const std::string f = write("scene.yaml", "name: x\nrobot: {urdf: [unclosed\n");
  expect_failure(run_cli({"scene-info", f}), ExitCode::DataError,
                 {f + ":3:1: error: invalid YAML: end of sequence flow not found"});
}

TEST_F(BadInput, SceneUnknownKey) {
  const std::string f = tables_variant("colour: red\n");
  expect_failure(run_cli({"scene-info", f}), ExitCode::DataError,
                 {f + ":3:1: error: unknown key 'colour' in the scene file (expected one of: "});
}

TEST_F(BadInput, SceneMissingMesh) {
  const std::string f =
      tables_variant("statics:\n  - name: ghost\n    geometry: {mesh: no_such_mesh.obj}\n");
  expect_failure(run_cli({"scene-info", f}), ExitCode::DataError,
                 {f + ":5:22: error: mesh file 'no_such_mesh.obj' not found (looked in: "});
}

TEST_F(BadInput, SceneEmptyMesh) {
  write("empty.obj", "# no geometry\n");
  const std::string f =
      tables_variant("statics:\n  - name: ghost\n    geometry: {mesh: empty.obj}\n");
  expect_failure(
      run_cli({"scene-info", f}), ExitCode::DataError,
      {f + ":5:22: error: cannot load mesh file: ", "empty.obj: error: cannot read mesh"});
}

TEST_F(BadInput, SceneNonManifoldMeshIsLoadedAndFlaggedOpen) {
  // Open (non-manifold) meshes are legal obstacles for distance queries (a wall, a sheet), so they
  // load; scene-info marks them so a user who expected a solid sees it.
  write("sheet.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n");
  const std::string f = tables_variant(
      "statics:\n  - name: sheet\n    geometry: {mesh: sheet.obj}\n    pose: {xyz: [0, 0, 2]}\n");
  const CliResult r = run_cli({"scene-info", f});
  ASSERT_EQ(r.code, 0) << r.err;
  std::istringstream lines(r.out);
  std::string line;
  bool flagged = false;
  while (std::getline(lines, line))
    if (line.find("sheet") != std::string::npos && line.find("(open mesh)") != std::string::npos)
      flagged = true;
  EXPECT_TRUE(flagged) << r.out;
}

TEST_F(BadInput, UrdfToolLinkMissing) {
  // The robot section is merged with the base scene's, so the location is that file's 'urdf' key.
  const std::string f = tables_variant("robot: {tool_link: no_such_link}\n");
  expect_failure(run_cli({"scene-info", f}), ExitCode::DataError,
                 {source("scenes/tables.yaml") + ":47:9: error: cannot load robot: ",
                  "tool link 'no_such_link' is not a link of robot 'attache_arm'"});
}

TEST_F(BadInput, InitialJointValueOutsideLimits) {
  const std::string f = tables_variant("robot: {initial_configuration: [0, 0, 0, 0, 0, 0, 9]}\n");
  expect_failure(run_cli({"scene-info", f}), ExitCode::DataError,
                 {f + ":3:51: error: initial configuration of joint 'joint_7' is 9, outside its "
                      "limits [-3.05433, 3.05433]"});
}

TEST_F(BadInput, ConfigurationOutsideLimits) {
  const CliResult r = run_cli(
      {"distance", source("scenes/tables.yaml"), "--config", "0", "0", "0", "0", "0", "0", "9"});
  expect_failure(r, ExitCode::Usage,
                 {"--config value 7 (9) for joint 'joint_7' is outside its limits [-3.05433, "
                  "3.05433]"});
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST_F(BadInput, RenderWarnsAboutConfigurationOutsideLimits) {
  // render shows any configuration (to look at a bad one) but says it is outside the limits.
  const std::string png = path("out.png");
  const CliResult r = run_cli({"render", source("scenes/tables.yaml"), "--size", "64x48",
                               "--config", "0", "0", "0", "0", "0", "0", "9", "--out", png});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: --config is outside the joint limits"), std::string::npos)
      << r.err;
  EXPECT_TRUE(fs::exists(png));
}

// ---- goals, domains and problems --------------------------------------------------------------

TEST_F(BadInput, GoalNamesUnknownObject) {
  const std::string out = path("p.pddl");
  const CliResult r = run_cli(
      {"problem", source("scenes/tables.yaml"), "--goal", "(on purple_box table2_p1)", "-o", out});
  expect_failure(r, ExitCode::DataError, {"--goal:1:5: error: undefined object 'purple_box'"});
  EXPECT_FALSE(fs::exists(out)) << "partial output left behind";
}

const char* const kDomainHead = "(define (domain d)\n  (:requirements :strips :typing :modules)\n";

TEST_F(BadInput, MalformedPddl) {
  const std::string d = write("d.pddl", std::string(kDomainHead) + "  (:predicates (p)\n");
  const std::string out = path("p.pddl");
  expect_failure(run_cli({"problem", source("scenes/tables.yaml"), "--domain", d, "-o", out}),
                 ExitCode::DataError,
                 {d + ":3:3: error: unexpected end of file: this '(' is never closed"});
  EXPECT_FALSE(fs::exists(out)) << "partial output left behind";
}

TEST_F(BadInput, SemanticallyWrongPddl) {
  const std::string d = write("d.pddl", std::string(kDomainHead) +
                                            "  (:predicates (p))\n"
                                            "  (:action a :parameters () :effect (q)))\n");
  expect_failure(run_cli({"problem", source("scenes/tables.yaml"), "--domain", d}),
                 ExitCode::DataError, {d + ":4:38: error: undefined predicate 'q'"});
}

TEST_F(BadInput, WrongModuleDeclaration) {
  const std::string d = write("d.pddl", std::string(kDomainHead) +
                                            "  (:types a)\n"
                                            "  (:modules (m ?x - a frobnicator fn@lib.so))\n"
                                            "  (:predicates (p)))\n");
  expect_failure(run_cli({"problem", source("scenes/tables.yaml"), "--domain", d}),
                 ExitCode::DataError,
                 {d + ":4:23: error: expected a module kind (conditionchecker, effect or cost), "
                      "found 'frobnicator'"});
}

// ---- output and flags ---------------------------------------------------------------------------

TEST_F(BadInput, UnwritableOutputPathForProblem) {
  const std::string out = path("no/such/folder/p.pddl");
  expect_failure(run_cli({"problem", source("scenes/tables.yaml"), "-o", out}),
                 ExitCode::CantCreate,
                 {out + ": cannot write: folder '" + path("no/such/folder") + "' does not exist"});
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(BadInput, OutputPathIsAFolder) {
  expect_failure(run_cli({"problem", source("scenes/tables.yaml"), "-o", dir_.string()}),
                 ExitCode::CantCreate, {dir_.string() + ": cannot write: is a folder"});
  EXPECT_TRUE(fs::is_directory(dir_));
}

TEST_F(BadInput, FailedRunLeavesAnExistingOutputFileUntouched) {
  // Output is written through a temporary file and a rename: a run that fails (here: the domain
  // does not parse) neither truncates the previous file nor leaves a temporary one.
  const std::string out = write("p.pddl", "previous problem\n");
  const std::string domain = write("broken.pddl", "(define (domain d)\n  (:predicates (p)\n");
  const CliResult r =
      run_cli({"problem", source("scenes/tables.yaml"), "--domain", domain, "-o", out});
  EXPECT_EQ(r.code, code(ExitCode::DataError)) << r.err;
  std::ifstream in(out);
  std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(content, "previous problem\n");
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(dir_)) files += entry.is_regular_file();
  EXPECT_EQ(files, 2u) << "a temporary file was left behind";
}

TEST_F(BadInput, UnwritableOutputPathForRender) {
  const std::string out = path("no/such/folder/x.png");
  expect_failure(run_cli({"render", source("scenes/tables.yaml"), "--size", "64x48", "--out", out}),
                 ExitCode::CantCreate,
                 {out + ": cannot write: folder '" + path("no/such/folder") + "' does not exist"});
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(BadInput, NegativeModuleBudget) {
  const CliResult r = run_cli({"problem", source("scenes/tables.yaml"), "--budget", "-1"});
  expect_failure(r, ExitCode::Usage, {"problem: --budget: must not be negative (got -1)"});
  EXPECT_EQ(r.err.find("not in range"), std::string::npos) << "CLI11's raw message: " << r.err;
}

TEST_F(BadInput, NonPositiveRunCount) {
  expect_failure(run_cli({"batch", source("scenes/tables/class1-01.pddl"), "--runs", "0"}),
                 ExitCode::Usage, {"batch: --runs: must be positive (got 0)"});
  expect_failure(run_cli({"batch", source("scenes/tables/class1-01.pddl"), "--jobs", "nan"}),
                 ExitCode::Usage, {"batch: --jobs"});
}

TEST_F(BadInput, UrdfWithoutActuatedChain) {
  // Every joint fixed (a typo'd joint type, the wrong file): the robot could never move.
  const std::string urdf = write("rigid.urdf", R"(<robot name="rigid">
  <link name="base"><collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
  <link name="tool0"/>
  <joint name="mount" type="fixed"><parent link="base"/><child link="tool0"/></joint>
</robot>
)");
  const std::string f = tables_variant("robot: {urdf: " + urdf + "}\n");
  expect_failure(run_cli({"scene-info", f}), ExitCode::DataError,
                 {f + ":3:15: error: robot 'rigid' has no actuated joint between its root link "
                      "'base' and its tool link 'tool0' (the planner needs an arm"});
}

// ---- plan and validate: modules, goals, limits
// ----------------------------------------------------

class BadPlanInput : public BadInput {
 protected:
  std::string module_domain(const std::string& module_spec) {
    return write("md.pddl", std::string(kDomainHead) +
                                "  (:types a)\n"
                                "  (:predicates (p ?x - a) (done))\n"
                                "  (:modules (check ?x - a conditionchecker " +
                                module_spec +
                                "))\n"
                                "  (:action go :parameters (?x - a) :precondition (and (p ?x) "
                                "([check ?x]))\n"
                                "    :effect (done)))\n");
  }
  std::string problem_for(const std::string& goal) {
    return write("mp.pddl",
                 "(define (problem q) (:domain d) (:objects x1 - a) (:init (p x1))\n  (:goal " +
                     goal + "))\n");
  }
  std::string plain_domain() {
    return write("pd.pddl",
                 "(define (domain d) (:requirements :strips :typing) (:types a)\n"
                 "  (:predicates (p ?x - a) (done) (never))\n"
                 "  (:action go :parameters (?x - a) :precondition (p ?x) :effect (done)))\n");
  }
};

TEST_F(BadPlanInput, MissingModuleLibrary) {
  REQUIRE_COMMAND("plan");
  const std::string d = module_domain("checkIt@libattache_no_such_module.so");
  expect_failure(run_cli({"plan", d, problem_for("(done)")}), ExitCode::ModuleError,
                 {d + ":5:13: module 'check'", "cannot load library 'libattache_no_such_module.so'",
                  "not found in:", "--module-path"});
}

TEST_F(BadPlanInput, MissingModuleSymbol) {
  REQUIRE_COMMAND("plan");
  // libm is on every system; it has no such function.
  const std::string d = module_domain("attacheNoSuchChecker@libm.so.6");
  expect_failure(
      run_cli({"plan", d, problem_for("(done)")}), ExitCode::ModuleError,
      {d + ":5:13: module 'check'", "function 'attacheNoSuchChecker' not found in libm.so.6"});
}

TEST_F(BadPlanInput, GoalNamesUnknownObject) {
  REQUIRE_COMMAND("plan");
  const std::string p = problem_for("(p nosuch)");
  expect_failure(run_cli({"plan", plain_domain(), p}), ExitCode::DataError,
                 {p + ":2:13: error: undefined object 'nosuch'"});
}

TEST_F(BadPlanInput, SceneGoalNamesUnknownObject) {
  REQUIRE_COMMAND("plan");
  const std::string out = path("plan.json");
  const CliResult r = run_cli({"plan", "--scene", source("scenes/tables.yaml"), "--goal",
                               "(on purple_box table2_p1)", "--out", out});
  expect_failure(r, ExitCode::DataError, {"--goal:1:5: error: undefined object 'purple_box'"});
  EXPECT_FALSE(fs::exists(out)) << "partial output left behind";
}

TEST_F(BadPlanInput, SceneOutputFolderIsCheckedBeforePlanning) {
  REQUIRE_COMMAND("plan");
  const std::string out = path("no/such/folder/plan.json");
  const CliResult r = run_cli({"plan", "--scene", source("scenes/tables.yaml"), "--out", out});
  expect_failure(r, ExitCode::CantCreate,
                 {out + ": cannot write: folder '" + path("no/such/folder") + "' does not exist"});
  // Before planning: no plan, no statistics.
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(r.err.find("status:"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(BadPlanInput, BatchOutputFolderIsCheckedBeforeTheRuns) {
  REQUIRE_COMMAND("batch");
  const std::string out = path("no/such/folder/table.md");
  const CliResult r = run_cli({"batch", source("scenes/tables/class1-01.pddl"), "--out", out});
  expect_failure(r, ExitCode::CantCreate, {out + ": cannot write: folder '"});
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(BadPlanInput, UnreachableGoal) {
  REQUIRE_COMMAND("plan");
  const CliResult r = run_cli({"plan", plain_domain(), problem_for("(never)")});
  EXPECT_EQ(r.code, code(ExitCode::NoSolution)) << r.err;
  EXPECT_NE(r.err.find("status: unsolvable"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << "no plan may be printed: " << r.out;
}

TEST_F(BadPlanInput, NegativeTimeLimit) {
  REQUIRE_COMMAND("plan");
  expect_failure(run_cli({"plan", plain_domain(), problem_for("(done)"), "--time-limit", "-1"}),
                 ExitCode::Usage, {"plan: --time-limit: must not be negative (got -1)"});
  expect_failure(run_cli({"plan", plain_domain(), problem_for("(done)"), "--time-limit", "nan"}),
                 ExitCode::Usage, {"plan: --time-limit: must not be negative (got nan)"});
  expect_failure(run_cli({"plan", plain_domain(), problem_for("(done)"), "--node-limit", "-1"}),
                 ExitCode::Usage, {"plan: --node-limit: must not be negative (got -1)"});
}

TEST_F(BadPlanInput, NegativeTimeLimitInSceneMode) {
  // Until the flags were checked where they are declared, scene mode planned with a negative
  // (or NaN) limit as if there were none.
  REQUIRE_COMMAND("plan");
  const std::string out = path("plan.json");
  for (const char* flag : {"--time-limit", "--node-limit"}) {
    const CliResult r =
        run_cli({"plan", "--scene", source("scenes/tables.yaml"), flag, "-1", "--out", out});
    expect_failure(r, ExitCode::Usage,
                   {std::string("plan: ") + flag + ": must not be negative (got -1)"});
    EXPECT_EQ(r.err.find("status:"), std::string::npos) << "planned anyway: " << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST_F(BadPlanInput, ZeroTimeLimitMeansNoLimit) {
  // 0 is documented as "none" (plan --help), not as "time out at once".
  REQUIRE_COMMAND("plan");
  const CliResult r = run_cli({"plan", plain_domain(), problem_for("(done)"), "--time-limit", "0"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("(go x1)"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("status: solved"), std::string::npos) << r.err;
}

TEST_F(BadPlanInput, PlanFileNamesUnknownAction) {
  REQUIRE_COMMAND("validate");
  const std::string plan = write("x.plan", "0: (go x1)\n1: (fly x1)\n");
  expect_failure(run_cli({"validate", plain_domain(), problem_for("(done)"), plan}),
                 ExitCode::DataError,
                 {plan + ":2:5: error: undefined action 'fly' (the domain 'd' declares no such "
                         "action)"});
}

}  // namespace
}  // namespace attache
