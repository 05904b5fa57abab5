// Module loading and calling: library search order, one dlopen per library, failures that name
// the module (missing library/symbol, wrong arity, throwing/NaN/resizing modules), the TFD/M
// callbacks and the read sets the search memoizes on, init/exit functions and flags.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <memory>

#include "planner/symbolic/lifted_state.h"
#include "planner/symbolic/module_loader.h"
#include "planner/symbolic/module_runtime.h"
#include "planner/symbolic/pddl_parser.h"
#include "tests/planner/symbolic/pddl_test_util.h"

namespace attache::symbolic {
namespace {

namespace fs = std::filesystem;

const std::string kModuleDir = ATTACHE_TEST_MODULE_DIR;
const std::string kTestLib = "libtestModule.so";

/// A fresh folder under the system temp dir, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "attache-modules-XXXXXX").string();
    path_ = mkdtemp(pattern.data());
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const std::string& path() const { return path_; }
  std::string copy_library(const std::string& name) const {
    const std::string to = path_ + "/" + name;
    fs::copy_file(kModuleDir + "/" + name, to);
    return to;
  }

 private:
  std::string path_;
};

/// Sets an environment variable for one scope.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = getenv(name)) old_ = old, had_ = true;
    setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (had_)
      setenv(name_, old_.c_str(), 1);
    else
      unsetenv(name_);
  }

 private:
  const char* name_;
  std::string old_;
  bool had_ = false;
};

std::string canonical(const std::string& p) {
  return fs::weakly_canonical(p).string();
}

TEST(ModuleLoader, SearchOrderIsAbsoluteDomainFolderModulePathEnvironment) {
  ScopedEnv env("ATTACHE_MODULE_PATH", "/env/a::/env/b");
  ModuleLoader loader(ModuleSearchPath{{"/cli/one", "/cli/two"}, true});
  EXPECT_EQ(loader.candidates("libX.so", "/dom/d.pddl"),
            (std::vector<std::string>{"/dom/libX.so", "/cli/one/libX.so", "/cli/two/libX.so",
                                      "/env/a/libX.so", "/env/b/libX.so"}));
  EXPECT_EQ(loader.candidates("/abs/libX.so", "/dom/d.pddl"),
            (std::vector<std::string>{"/abs/libX.so"}));
  EXPECT_EQ(
      loader.candidates("sub/libX.so", "d.pddl"),
      (std::vector<std::string>{"./sub/libX.so", "/cli/one/sub/libX.so", "/cli/two/sub/libX.so",
                                "/env/a/sub/libX.so", "/env/b/sub/libX.so"}));
  ModuleLoader no_env(ModuleSearchPath{{"/cli"}, false});
  EXPECT_EQ(no_env.candidates("libX.so", "/dom/d.pddl"),
            (std::vector<std::string>{"/dom/libX.so", "/cli/libX.so"}));
}

TEST(ModuleLoader, TheDomainFolderWinsOverTheModulePath) {
  TempDir dir;
  const std::string copy = dir.copy_library(kTestLib);
  ModuleLoader loader(ModuleSearchPath{{kModuleDir}, false});
  EXPECT_NE(loader.resolve(kTestLib, "checkTrue", dir.path() + "/d.pddl", "test"), nullptr);
  EXPECT_EQ(loader.opened_path(kTestLib, dir.path() + "/d.pddl"), canonical(copy));
  // A domain elsewhere falls through to --module-path.
  TempDir other;
  EXPECT_NE(loader.resolve(kTestLib, "checkTrue", other.path() + "/d.pddl", "test"), nullptr);
  EXPECT_EQ(loader.opened_path(kTestLib, other.path() + "/d.pddl"),
            canonical(kModuleDir + "/" + kTestLib));
}

TEST(ModuleLoader, AbsolutePathAndEnvironment) {
  TempDir domain_dir;
  {
    ModuleLoader loader(ModuleSearchPath{{}, false});
    EXPECT_NE(
        loader.resolve(kModuleDir + "/" + kTestLib, "checkTrue", domain_dir.path() + "/d", "test"),
        nullptr);
  }
  ScopedEnv env("ATTACHE_MODULE_PATH", "/nonexistent:" + kModuleDir);
  ModuleLoader loader;
  EXPECT_NE(loader.resolve(kTestLib, "countIt", domain_dir.path() + "/d.pddl", "test"), nullptr);
  EXPECT_EQ(loader.opened_path(kTestLib, domain_dir.path() + "/d.pddl"),
            canonical(kModuleDir + "/" + kTestLib));
}

TEST(ModuleLoader, EachLibraryIsOpenedOnce) {
  TempDir dir;
  const std::string copy = dir.copy_library(kTestLib);
  ModuleLoader loader(ModuleSearchPath{{}, false});
  const std::string domain = dir.path() + "/d.pddl";
  void* by_name = loader.resolve(kTestLib, "checkTrue", domain, "test");
  // Another spelling of the same file shares the handle.
  EXPECT_EQ(loader.resolve(copy, "checkTrue", domain, "test"), by_name);
  // With the file gone, further symbols still come from the handle opened the first time.
  fs::remove(copy);
  EXPECT_NE(loader.resolve(kTestLib, "costDrive", domain, "test"), nullptr);
  EXPECT_NE(loader.resolve(copy, "countIt", domain, "test"), nullptr);
}

TEST(ModuleLoader, MissingLibraryListsEveryPathTried) {
  TempDir dir;
  ModuleLoader loader(ModuleSearchPath{{"/cli"}, false});
  try {
    loader.resolve("sub/libnothere.so", "f", dir.path() + "/d.pddl", "d.pddl:3:4: module 'm'");
    ADD_FAILURE() << "expected ModuleLoadError";
  } catch (const ModuleLoadError& e) {
    EXPECT_EQ(std::string(e.what()),
              "d.pddl:3:4: module 'm': library 'sub/libnothere.so' not found; tried:\n  " +
                  dir.path() +
                  "/sub/libnothere.so\n  /cli/sub/libnothere.so\n(add a directory "
                  "with --module-path or ATTACHE_MODULE_PATH)");
    EXPECT_EQ(e.code(), ExitCode::ModuleError);
  }
}

// ---- through the runtime ------------------------------------------------------------------

const char* const kDomain = R"((define (domain m)
  (:requirements :typing :modules)
  (:types location)
  (:modules
    (checkTrue ?l - location conditionchecker checkTrue@libtestModule.so)
    (count ?l - location (stepped-on ?l) effect countIt@libtestModule.so)
    (boom ?l - location conditionchecker throwingChecker@libfaultyModule.so)
    (nan ?l - location conditionchecker nanChecker@libfaultyModule.so)
    (even ?l - location conditionchecker evenNameChecker@libfaultyModule.so)
    (boomEffect ?l - location (stepped-on ?l) effect throwingEffect@libfaultyModule.so)
    (grow ?l - location (stepped-on ?l) effect resizingEffect@libfaultyModule.so)
    (whole (stepped-on l1) effect wholeStateEffect@libfaultyModule.so))
  (:constants l1 - location)
  (:predicates (at ?l - location) (free ?l - location))
  (:functions (stepped-on ?l - location))
  (:action go :parameters (?l - location) :precondition ([checkTrue ?l]) :effect (at ?l)))
)";
const char* const kProblem = R"((define (problem p) (:domain m)
  (:objects l22 - location) (:init (at l1) (free l22) (= (stepped-on l1) 4)) (:goal (at l1))))";

struct Runtime {
  std::vector<Warning> warnings;
  Domain domain;
  Problem problem;
  std::unique_ptr<ModuleRuntime> rt;
  LiftedState state;

  explicit Runtime(const std::string& domain_text = kDomain,
                   const std::string& problem_text = kProblem) {
    domain = parse_domain(domain_text, "d.pddl", warnings);
    problem = parse_problem(problem_text, "p.pddl", domain, warnings);
    rt = std::make_unique<ModuleRuntime>(domain, problem, ModuleSearchPath{{kModuleDir}, false});
    state = LiftedState::initial(problem);
  }
  int module(const char* name) const { return domain.find_module(name); }
  int object(const char* name) const { return problem.find_object(name); }
};

std::string load_error(const std::string& domain_text) {
  try {
    Runtime r(domain_text);
    ADD_FAILURE() << "expected ModuleLoadError";
  } catch (const ModuleLoadError& e) {
    EXPECT_EQ(e.code(), ExitCode::ModuleError);
    return e.what();
  }
  return "";
}

TEST(ModuleRuntime, MissingLibraryAndSymbolNameTheModuleAndItsDeclaration) {
  const std::string missing_lib = std::string(kDomain).replace(
      std::string(kDomain).find("checkTrue@libtestModule.so"), 26, "checkTrue@libNoSuch.so");
  const std::string lib_error = load_error(missing_lib);
  EXPECT_EQ(lib_error.rfind("d.pddl:5:5: module 'checktrue' (checkTrue@libNoSuch.so): cannot "
                            "load library 'libNoSuch.so': ",
                            0),
            0u)
      << lib_error;
  EXPECT_NE(lib_error.find("\n  " + kModuleDir + "/libNoSuch.so\n"), std::string::npos)
      << lib_error;

  // Function names are case-sensitive, as in C.
  const std::string wrong_case =
      std::string(kDomain).replace(std::string(kDomain).find("checkTrue@"), 10, "checktrue@");
  EXPECT_EQ(load_error(wrong_case),
            "d.pddl:5:5: module 'checktrue' (checktrue@libtestModule.so): function 'checktrue' "
            "not found in " +
                canonical(kModuleDir + "/" + kTestLib) +
                " (module functions must be exported with extern \"C\"; names are "
                "case-sensitive)");
}

TEST(ModuleRuntime, WrongArityIsCaughtWhenParsing) {
  const std::string text = std::string(kDomain).replace(std::string(kDomain).rfind(")"), 1,
                                                        "(:action a :parameters (?x - location)"
                                                        " :precondition ([checkTrue ?x ?x])))");
  std::vector<Warning> w;
  try {
    parse_domain(text, "d.pddl", w);
    ADD_FAILURE() << "expected ParseError";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.message(), "module 'checktrue' takes 1 argument, got 2");
    EXPECT_EQ(e.where().str(), test::location_of("d.pddl", text, "checkTrue ?x ?x"));
  }
}

TEST(ModuleRuntime, ThrowingCheckerIsFalseWithAMessage) {
  Runtime r;
  const CheckResult c = r.rt->check(r.module("boom"), {r.object("l1")}, r.state);
  EXPECT_EQ(c.status, ModuleCallStatus::Threw);
  EXPECT_FALSE(c.holds());
  EXPECT_EQ(c.cost, HUGE_VAL);  // modules::INFINITE_COST
  EXPECT_EQ(c.error,
            "module 'boom' (throwingChecker@libfaultyModule.so) threw std::runtime_error: geometry "
            "backend exploded on [boom l1]");
  const ModuleStats& s = r.rt->stats(r.module("boom"));
  EXPECT_EQ(s.calls, 1);
  EXPECT_EQ(s.failures, 1);
  EXPECT_EQ(s.first_error, c.error);
  // The runtime survives and keeps answering.
  EXPECT_TRUE(r.rt->check(r.module("checktrue"), {r.object("l1")}, r.state).holds());
}

TEST(ModuleRuntime, NanAndResizedWrittenVarsAreBadResults) {
  Runtime r;
  const CheckResult nan = r.rt->check(r.module("nan"), {r.object("l1")}, r.state);
  EXPECT_EQ(nan.status, ModuleCallStatus::BadResult);
  EXPECT_FALSE(nan.holds());
  EXPECT_EQ(nan.error, "module 'nan' (nanChecker@libfaultyModule.so) returned NaN on [nan l1]");
  std::vector<double> written{4.0};
  const EffectResult grow =
      r.rt->apply_effect(r.module("grow"), {r.object("l1")}, r.state, written);
  EXPECT_EQ(grow.status, ModuleCallStatus::BadResult);
  EXPECT_FALSE(grow.apply);
  EXPECT_EQ(written.size(), 1u);
  EXPECT_EQ(grow.error,
            "module 'grow' (resizingEffect@libfaultyModule.so) resized writtenVars from 1 to 2 on "
            "[grow l1]");
  std::vector<double> w2{0.0};
  const EffectResult boom =
      r.rt->apply_effect(r.module("boomeffect"), {r.object("l1")}, r.state, w2);
  EXPECT_EQ(boom.status, ModuleCallStatus::Threw);
  EXPECT_FALSE(boom.apply);
  EXPECT_EQ(boom.error,
            "module 'boomeffect' (throwingEffect@libfaultyModule.so) threw a non-standard "
            "exception on [boomeffect l1]");
}

TEST(ModuleRuntime, CallbacksReadTheStateAndAreRecorded) {
  Runtime r;
  std::vector<double> written{4.0};
  const EffectResult e = r.rt->apply_effect(r.module("count"), {r.object("l1")}, r.state, written);
  ASSERT_EQ(e.status, ModuleCallStatus::Ok) << e.error;
  EXPECT_TRUE(e.apply);
  EXPECT_EQ(written[0], 5.0);
  ASSERT_EQ(e.reads.reads.size(), 1u);  // the incoming value and the callback read coincide
  EXPECT_EQ(e.reads.reads[0].kind, StateRead::Kind::Fluent);
  EXPECT_EQ(e.reads.reads[0].value, 4.0);
  EXPECT_FALSE(e.reads.depends_on_whole_state());
  // Uninitialised fluents read 0.
  std::vector<double> zero{0.0};
  r.rt->apply_effect(r.module("count"), {r.object("l22")}, r.state, zero);
  EXPECT_EQ(zero[0], 1.0);
  // A module that reads nothing records nothing.
  const CheckResult even = r.rt->check(r.module("even"), {r.object("l1")}, r.state);
  EXPECT_TRUE(even.holds());
  EXPECT_TRUE(even.reads.reads.empty());
  EXPECT_FALSE(r.rt->check(r.module("even"), {r.object("l22")}, r.state).holds());
  // Null lists ask for the whole state: 2 atoms, 1 fluent.
  std::vector<double> whole{0.0};
  const EffectResult w = r.rt->apply_effect(r.module("whole"), {}, r.state, whole);
  ASSERT_TRUE(w.apply) << w.error;
  EXPECT_EQ(whole[0], 2 * 100 + 1);
  EXPECT_TRUE(w.reads.whole_predicates);
  EXPECT_TRUE(w.reads.whole_fluents);
  // What the module saw, field by field: lower-case names, parameters naming only the object
  // (TFD/M's callbacks leave name and type empty), true atoms, fluent values. The runtime builds
  // these entries from names it prepared once; a second call must see the same list again.
  ModuleLoader probe(ModuleSearchPath{{kModuleDir}, false});
  auto last_whole = reinterpret_cast<const char* (*)()>(
      probe.resolve("libfaultyModule.so", "faultyLastWholeState", "d.pddl", "test"));
  const std::string expected = "at[||l1]=true free[||l22]=true stepped-on[||l1]=4.000000 ";
  EXPECT_EQ(last_whole(), expected);
  std::vector<double> again{0.0};
  ASSERT_TRUE(r.rt->apply_effect(r.module("whole"), {}, r.state, again).apply);
  EXPECT_EQ(last_whole(), expected);
}

TEST(ModuleRuntime, FlagsFromTheAttacheExtension) {
  Runtime r;
  EXPECT_TRUE(r.rt->supports_relaxed(r.module("even")));
  EXPECT_TRUE(r.rt->cacheable(r.module("even")));
  EXPECT_FALSE(r.rt->cacheable(r.module("boom")));
  EXPECT_EQ(r.rt->flags(r.module("checktrue")), 0u);  // libtestModule exports no flags
}

const char* const kOptionsProblem = R"((define (problem p) (:domain m)
  (:moduleoptions (recordingInit@libfaultyModule.so -s Scene.dcscene))
  (:moduleexitoptions (recordingExit@libfaultyModule.so out.txt))
  (:init (at l1)) (:goal (at l1))))";

TEST(ModuleRuntime, InitOnceWithArgvAndExitWithThePlan) {
  Runtime r(kDomain, kOptionsProblem);
  ModuleLoader probe(ModuleSearchPath{{kModuleDir}, false});
  using Text = const char* (*)();
  using Count = int (*)();
  auto last_init = reinterpret_cast<Text>(
      probe.resolve("libfaultyModule.so", "faultyLastInit", "d.pddl", "test"));
  auto init_calls = reinterpret_cast<Count>(
      probe.resolve("libfaultyModule.so", "faultyInitCalls", "d.pddl", "test"));
  auto last_exit = reinterpret_cast<Text>(
      probe.resolve("libfaultyModule.so", "faultyLastExit", "d.pddl", "test"));
  const int before = init_calls();
  r.rt->init();
  r.rt->init();
  EXPECT_EQ(init_calls(), before + 1);
  EXPECT_STREQ(last_init(), "recordingInit@libfaultyModule.so -s Scene.dcscene");
  EXPECT_TRUE(r.rt->exit({}, r.state).empty());
  EXPECT_STREQ(last_exit(), "0 steps");
  const ExitPlanStep go{r.domain.find_action("go"), {r.object("l1")}, 0.0, 1.0};
  EXPECT_TRUE(r.rt->exit({go, go}, r.state).empty());
  EXPECT_STREQ(last_exit(), "2 steps; go; go");
}

TEST(ModuleRuntime, ThrowingInitIsAModuleError) {
  const std::string problem =
      std::string(kOptionsProblem)
          .replace(std::string(kOptionsProblem).find("recordingInit"), 13, "throwingInit");
  Runtime r(kDomain, problem);
  try {
    r.rt->init();
    ADD_FAILURE() << "expected ModuleLoadError";
  } catch (const ModuleLoadError& e) {
    EXPECT_EQ(std::string(e.what()),
              "p.pddl:2:19: throwingInit@libfaultyModule.so: module init function threw "
              "std::invalid_argument: bad module option");
  }
}

}  // namespace
}  // namespace attache::symbolic
