#pragma once
// The planner's facade over loaded PDDL/M modules: calls a condition checker, cost or effect
// module on ground arguments with the TFD/M callbacks bound to a StateAccessor, records exactly
// which state values the module read (for memoization by the caller), times the call and turns
// exceptions into values. Also runs the problem's init and exit functions.
//
// The search (through its ModuleOracle) and the plan validator both call modules only through
// this class.

#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "planner/symbolic/module_loader.h"
#include "planner/symbolic/pddl_ast.h"
#include "planner/symbolic/state_accessor.h"

namespace attache::symbolic {

/// One state value a module read through a callback.
struct StateRead {
  enum class Kind { Predicate, Fluent };
  Kind kind = Kind::Predicate;
  int symbol = -1;        ///< Domain::predicates / Domain::functions index
  std::vector<int> args;  ///< Problem::objects indices
  double value = 0.0;     ///< predicates: 1 true, 0 false; fluents: the value (0 if undefined)
  bool operator==(const StateRead& o) const {
    return kind == o.kind && symbol == o.symbol && args == o.args && value == o.value;
  }
};

/// Everything one module call read, in call order without repeats. If a whole-state flag is set,
/// the module saw every true atom (resp. every fluent) and its result may depend on any of them.
/// Values written into `writtenVars` before an effect call count as reads of those fluents.
struct ReadSet {
  std::vector<StateRead> reads;
  bool whole_predicates = false;
  bool whole_fluents = false;
  bool depends_on_whole_state() const { return whole_predicates || whole_fluents; }
};

enum class ModuleCallStatus {
  Ok,
  Threw,      ///< the module threw; the result is "does not hold" / "no effect"
  BadResult,  ///< NaN cost, or writtenVars resized
};

struct CheckResult {
  /// The module's return value; INFINITE_COST (= +inf) for "does not hold" and on failure.
  double cost = 0.0;
  ModuleCallStatus status = ModuleCallStatus::Ok;
  std::string error;  ///< status != Ok: what happened, naming the module and arguments
  ReadSet reads;
  double seconds = 0.0;
  bool holds() const;
};

struct EffectResult {
  bool apply = false;  ///< module returned non-zero: assign the written values
  ModuleCallStatus status = ModuleCallStatus::Ok;
  std::string error;
  ReadSet reads;
  double seconds = 0.0;
};

/// Per-module counters (over this runtime's lifetime).
struct ModuleStats {
  long calls = 0;
  long failures = 0;
  double seconds = 0.0;
  std::string first_error;
};

/// A plan step for exit modules: Domain::actions index, object indices, times.
struct ExitPlanStep {
  int action = -1;
  std::vector<int> args;
  double start = 0.0;
  double duration = 0.0;
};

/// Not thread-safe: one runtime per planning thread (the callbacks find the active call through
/// thread-local state, so separate runtimes on separate threads are fine). `domain` and `problem`
/// must outlive the runtime.
class ModuleRuntime {
 public:
  /// Opens every library named by the domain's modules and the problem's (:moduleoptions) /
  /// (:moduleexitoptions), resolving every function up front (and the optional
  /// attacheModuleFlags). Throws ModuleLoadError naming the module and its declaration's
  /// location for a missing library or symbol. Does not call init functions: see init().
  ModuleRuntime(const Domain& domain, const Problem& problem, ModuleSearchPath path = {});
  ~ModuleRuntime();
  ModuleRuntime(const ModuleRuntime&) = delete;
  ModuleRuntime& operator=(const ModuleRuntime&) = delete;

  /// Calls every (:moduleoptions) init function in order; once per runtime (later calls do
  /// nothing). Throws ModuleLoadError if one throws.
  void init();

  /// Calls the ConditionChecker or Cost module `module` (Domain::modules index) on `args`
  /// (Problem::objects indices, one per declared parameter) in `state`.
  CheckResult check(int module, const std::vector<int>& args, const StateAccessor& state,
                    int relaxed = 0);

  /// Calls the Effect module `module`. `written` must have one entry per declared written
  /// fluent, holding its current value; the module overwrites it. Apply the values only if
  /// result.apply.
  EffectResult apply_effect(int module, const std::vector<int>& args, const StateAccessor& state,
                            std::vector<double>& written, int relaxed = 0);

  /// The ground fluents (function index, object indices) an effect module writes for `args`,
  /// in writtenVars order.
  std::vector<std::pair<int, std::vector<int>>> written_fluents(int module,
                                                                const std::vector<int>& args) const;

  /// Calls every (:moduleexitoptions) function with the plan (empty if none was found) and
  /// callbacks showing `initial`. Never throws: returns one message per exit function that threw.
  std::vector<std::string> exit(const std::vector<ExitPlanStep>& plan,
                                const StateAccessor& initial);

  /// attacheModuleFlags bits (module_api/tfdm_interface.h) for `module`; 0 if not exported.
  unsigned flags(int module) const { return modules_[module].flags; }
  bool cacheable(int module) const;
  bool supports_relaxed(int module) const;
  const ModuleStats& stats(int module) const { return modules_[module].stats; }
  /// The library file that was opened for `module`.
  const std::string& library_path(int module) const { return modules_[module].path; }
  const Domain& domain() const { return domain_; }
  const Problem& problem() const { return problem_; }

  /// Name lookups used by the callbacks (-1 if unknown). Names are lower-case.
  int predicate_index(const std::string& name) const;
  int function_index(const std::string& name) const;
  int object_index(const std::string& name) const;

  /// Lower-cased module API values built once (module_runtime.cpp): whole-state callbacks copy
  /// them instead of constructing (and lower-casing) every name and parameter of every atom on
  /// every call.
  struct ApiNames;
  const ApiNames& api_names() const { return *names_; }

 private:
  struct Entry {
    void* fn = nullptr;  ///< conditionCheckerType or applyEffectType
    unsigned flags = 0;
    std::string path;
    std::string label;  ///< "module 'count' (countIt@libtestModule.so)"
    ModuleStats stats;
  };
  struct OptionEntry {
    void* fn = nullptr;  ///< moduleInitType / moduleExitType
    const ModuleOption* option = nullptr;
  };

  const Domain& domain_;
  const Problem& problem_;
  std::unique_ptr<ApiNames> names_;
  ModuleLoader loader_;
  std::vector<Entry> modules_;
  std::vector<OptionEntry> inits_;
  std::vector<OptionEntry> exits_;
  bool initialised_ = false;
  std::unordered_map<std::string, int> predicates_;
  std::unordered_map<std::string, int> functions_;
  std::unordered_map<std::string, int> objects_;
};

}  // namespace attache::symbolic
