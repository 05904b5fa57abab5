#ifndef ATTACHE_TFDM_INTERFACE_H
#define ATTACHE_TFDM_INTERFACE_H
// Attaché's public module API: the header a semantic-attachment library (PDDL/M module) compiles
// against. Self-contained (standard library only) so third parties need nothing else from Attaché.
//
// Source-compatible with TFD/M's module interface version 0.4 ("tfd_modules/module_api/
// pddlModuleTypes.h"): same namespace `modules`, same class, typedef and macro names, same
// function signatures. A TFD/M module builds unchanged with
//   -I <attache>/planner/symbolic/module_api
// because tfd_modules/module_api/pddlModuleTypes.h in that folder forwards here.
// Differences from TFD/M's header (see docs/pddl.md, "Module API"):
//  * std::unordered_map instead of std::tr1::unordered_map for the mapping typedefs;
//  * the stream operators are defined inline here (TFD/M defined them in its planner binary);
//  * the VERIFY_* macros define internal-linkage variables, so the header may be included by
//    several translation units of one library;
//  * an optional Attaché extension, attacheModuleFlags (below), which TFD/M ignores.
//
// How the planner calls a module (both TFD/M and Attaché):
//  * Module functions are looked up with dlsym by their plain name, so declare them extern "C".
//  * Parameters: one Parameter per declared module parameter, in order; `name` is the declared
//    variable without '?', `type` its declared type, `value` the object — all lower-case.
//  * The callbacks are valid only during the call they were passed to. Given a list, they fill
//    each entry's `value` from the current state (unknown predicates read false; fluents that
//    were never initialised read 0) and return true; they return false when a requested
//    function is unknown to the planner. Given a NULL list pointer, they allocate a new list
//    with `new`, fill it with the whole state (Attaché: every true atom, every fluent with a
//    value) and store it in the pointer: the module owns that list and must `delete` it.
//  * A module must not call the callbacks from another thread.
//
// Needs C++11 or later. Compile a module, e.g.:  g++ -std=c++17 -shared -fPIC
// -I<attache>/planner/symbolic/module_api
//                           mymodule.cpp -o libmymodule.so

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <ostream>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#define PDDL_MODULE_VERSION_MAJOR 0
#define PDDL_MODULE_VERSION_MINOR 4
#define PDDL_MODULE_VERSION_STRING "0.4"

#ifndef TFDM_INTERFACE_NO_GLOBAL_USING
// TFD/M's header brings these into the global namespace and its modules rely on it. Define
// TFDM_INTERFACE_NO_GLOBAL_USING before including to keep the global namespace clean.
using std::map;
using std::string;
using std::vector;
#endif

namespace modules {

// ---- name tables (used by planners; kept for source compatibility) ------------------------
typedef std::pair<int, int> VarVal;
typedef std::unordered_map<std::string, VarVal> PredicateMapping;
typedef std::unordered_map<std::string, int> FunctionMapping;
typedef std::map<std::string, std::string> ObjectTypeMap;

/// Returned by condition checkers for "does not hold" and by cost modules for "impossible".
const double INFINITE_COST = HUGE_VAL;

/// ASCII lower-casing, as the planner applies to every name it passes to a module.
inline std::string toLower(const std::string& s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

/// A PDDL object bound to a module parameter, e.g. name "client", type "movable", value "block1".
class Parameter {
 public:
  /// Strips one leading '?' from `n`; lower-cases all three strings.
  Parameter(std::string n, std::string t, std::string v = "") {
    if (n.find('?') == 0) n = n.substr(1);
    name = toLower(n);
    type = toLower(t);
    value = toLower(v);
  }

  std::string name;   ///< parameter name without '?': "client"
  std::string type;   ///< declared type: "movable"
  std::string value;  ///< the object: "block1"
};

typedef std::vector<Parameter> ParameterList;

/// A ground atom; callbacks read only `value` from the state (the arguments' `value` fields name
/// the objects; `name`/`type` of the arguments are ignored).
class Predicate {
 public:
  Predicate(std::string n, ParameterList pl, bool v = true) : parameters(pl), value(v) {
    name = toLower(n);
  }

  std::string name;
  ParameterList parameters;
  bool value;
};

typedef std::vector<Predicate> PredicateList;

/// A ground numeric fluent; callbacks fill `value`.
class NumericalFluent {
 public:
  NumericalFluent(std::string n, ParameterList pl, double v = 0.0) : parameters(pl), value(v) {
    name = toLower(n);
  }

  std::string name;
  ParameterList parameters;
  double value;
};

typedef std::vector<NumericalFluent> NumericalFluentList;

/// One step of the final plan, as passed to exit modules.
class RawAction {
 public:
  RawAction(std::string n, ParameterList pl, double start, double dur)
      : name(toLower(n)), parameters(pl), start_time(start), duration(dur) {}

  std::string name;          ///< the action schema's name
  ParameterList parameters;  ///< the objects it was applied to
  double start_time;
  double duration;
};

typedef std::vector<RawAction> RawPlan;

// ---- callbacks the planner passes to modules -----------------------------------------------

/// Fills the truth values of the atoms in `*predicateList` from the current state, or creates a
/// list of the whole state when `predicateList` is NULL (the module then owns and deletes it).
/// Returns true on success.
typedef bool (*predicateCallbackType)(PredicateList*& predicateList);

/// As predicateCallbackType, for numeric fluents.
typedef bool (*numericalFluentCallbackType)(NumericalFluentList*& numericalFluentList);

// ---- module entry points -------------------------------------------------------------------

/// Called once before planning for every entry of the problem's (:moduleoptions ...):
/// argc = number of arguments + 1, argv[0] = "function@library", argv[1..] = the arguments as
/// written. The strings are valid only during the call.
typedef void (*moduleInitType)(int argc, char** argv);

/// Called once after planning for every entry of (:moduleexitoptions ...), with the plan found
/// (empty if none) and callbacks that show the initial state.
typedef void (*moduleExitType)(const RawPlan& plan, int argc, char** argv,
                               predicateCallbackType predicateCallback,
                               numericalFluentCallbackType numericalFluentCallback);

/// TFD/M grounding module (declared for compatibility; Attaché does not call grounding modules).
typedef std::string (*groundingModuleType)(const ParameterList& parameterList,
                                           predicateCallbackType predicateCallback,
                                           numericalFluentCallbackType numericalFluentCallback,
                                           int relaxed, const void* statePtr);

/// Condition checker (`conditionchecker`) and cost module (`cost`). `relaxed` is 0 for an exact
/// answer, 1..n to ask for an approximation (the heuristic). Returns a cost: INFINITE_COST means
/// "does not hold" / "impossible"; any smaller value means "holds" (checkers usually return 0).
typedef double (*conditionCheckerType)(const ParameterList& parameterList,
                                       predicateCallbackType predicateCallback,
                                       numericalFluentCallbackType numericalFluentCallback,
                                       int relaxed);

/// Effect applicator (`effect`). `writtenVars` arrives sized to the fluents listed in the
/// module's declaration, in that order, holding their current values; the module overwrites
/// them and must not resize the vector. Return non-zero to apply the values, 0 to leave the
/// state unchanged.
typedef int (*applyEffectType)(const ParameterList& parameterList,
                               predicateCallbackType predicateCallback,
                               numericalFluentCallbackType numericalFluentCallback, int relaxed,
                               std::vector<double>& writtenVars);

// ---- TFD/M subplan extraction (declared for compatibility; not called by Attaché) ----------
typedef void* subplanType;
typedef subplanType (*subplanGeneratorType)(const std::string& operatorName,
                                            const ParameterList& parameterList,
                                            predicateCallbackType predicateCallback,
                                            numericalFluentCallbackType numericalFluentCallback,
                                            int heuristic);
typedef std::string (*outputSubplanType)(subplanType subplan);
typedef std::vector<subplanType> modulePlanType;
typedef void (*executeModulePlanType)(modulePlanType modulePlan);

// ---- Attaché extension (optional; TFD/M ignores it) ----------------------------------------

/// A library may export `extern "C" unsigned attacheModuleFlags(const char* functionName)`
/// returning, for each of its module functions, a combination of these flags:
enum AttacheModuleFlags : unsigned {
  /// Results depend on more than the parameters and the state values read through the
  /// callbacks (randomness, outside world): the planner must not memoize them.
  ATTACHE_MODULE_NO_CACHE = 1u,
  /// Gives a meaningful approximate answer for relaxed > 0, so the heuristic may call it
  /// instead of assuming the condition holds.
  ATTACHE_MODULE_RELAXED = 2u,
};
typedef unsigned (*attacheModuleFlagsType)(const char* functionName);

// ---- printing ------------------------------------------------------------------------------

inline std::ostream& operator<<(std::ostream& os, const Parameter& p) {
  if (!p.name.empty()) os << "?" << p.name << " ";
  if (!p.type.empty()) os << "- " << p.type << " ";
  return os << p.value;
}

inline std::ostream& operator<<(std::ostream& os, const ParameterList& pl) {
  for (std::size_t i = 0; i < pl.size(); ++i) os << (i ? " " : "") << pl[i];
  return os;
}

inline std::ostream& operator<<(std::ostream& os, const Predicate& p) {
  os << "(" << p.name;
  for (const Parameter& a : p.parameters) os << " " << a.value;
  return os << ") = " << (p.value ? "true" : "false");
}

inline std::ostream& operator<<(std::ostream& os, const PredicateList& pl) {
  for (const Predicate& p : pl) os << p << "\n";
  return os;
}

inline std::ostream& operator<<(std::ostream& os, const NumericalFluent& n) {
  os << "(" << n.name;
  for (const Parameter& a : n.parameters) os << " " << a.value;
  return os << ") = " << n.value;
}

inline std::ostream& operator<<(std::ostream& os, const NumericalFluentList& nl) {
  for (const NumericalFluent& n : nl) os << n << "\n";
  return os;
}

}  // namespace modules

// Compile-time signature checks, as in TFD/M: VERIFY_CONDITIONCHECKER_DEF(checkTransit);
#if defined(__GNUC__) || defined(__clang__)
#define ATTACHE_MODULE_UNUSED_ __attribute__((unused))
#else
#define ATTACHE_MODULE_UNUSED_
#endif
#define ATTACHE_VERIFY_DEF_(type, name) \
  ATTACHE_MODULE_UNUSED_ static const modules::type name##_def_check = name
#define VERIFY_INIT_MODULE_DEF(name) ATTACHE_VERIFY_DEF_(moduleInitType, name)
#define VERIFY_EXIT_MODULE_DEF(name) ATTACHE_VERIFY_DEF_(moduleExitType, name)
#define VERIFY_GROUNDINGMODULE_DEF(name) ATTACHE_VERIFY_DEF_(groundingModuleType, name)
#define VERIFY_CONDITIONCHECKER_DEF(name) ATTACHE_VERIFY_DEF_(conditionCheckerType, name)
#define VERIFY_APPLYEFFECT_DEF(name) ATTACHE_VERIFY_DEF_(applyEffectType, name)
#define VERIFY_SUBPLANGENERATOR_DEF(name) ATTACHE_VERIFY_DEF_(subplanGeneratorType, name)

#endif  // ATTACHE_TFDM_INTERFACE_H
