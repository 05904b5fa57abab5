// libsearchTestModule.so — modules for the planner's memoization tests
// (tests/planner/symbolic/test_module_cache.cpp). Each reads specific state values through the
// callbacks, so a test can tell whether a cached answer was keyed by exactly those values.
#include "tfd_modules/module_api/pddlModuleTypes.h"

using namespace modules;

namespace {

/// Value of (level ?x) through the fluent callback; false if the callback failed.
bool read_level(const string& object, numericalFluentCallbackType fluents, double* value) {
  ParameterList args;
  args.push_back(Parameter("", "", object));
  NumericalFluentList request;
  request.push_back(NumericalFluent("level", args));
  NumericalFluentList* list = &request;
  if (!fluents(list)) return false;
  *value = request[0].value;
  return true;
}

bool read_clear(const string& object, predicateCallbackType predicates) {
  ParameterList args;
  args.push_back(Parameter("", "", object));
  PredicateList request;
  request.push_back(Predicate("clear", args));
  PredicateList* list = &request;
  return predicates(list) && request[0].value;
}

}  // namespace

extern "C" {

/// Cost = (level ?x); does not hold (INFINITE_COST) when the level is negative.
double levelCost(const ParameterList& parameterList, predicateCallbackType predicateCallback,
                 numericalFluentCallbackType numericalFluentCallback, int relaxed) {
  double v = 0;
  if (parameterList.size() != 1 || !read_level(parameterList[0].value, numericalFluentCallback, &v))
    return INFINITE_COST;
  return v < 0 ? INFINITE_COST : v;
}

/// Holds iff (clear ?x); reads (level ?x) only when ?x is clear (a read set that depends on the
/// values read before).
double clearAndLevel(const ParameterList& parameterList, predicateCallbackType predicateCallback,
                     numericalFluentCallbackType numericalFluentCallback, int relaxed) {
  if (parameterList.size() != 1) return INFINITE_COST;
  if (!read_clear(parameterList[0].value, predicateCallback)) return INFINITE_COST;
  double v = 0;
  if (!read_level(parameterList[0].value, numericalFluentCallback, &v)) return INFINITE_COST;
  return v;
}

/// Number of true atoms: asks for the whole state (null list).
double countTrue(const ParameterList& parameterList, predicateCallbackType predicateCallback,
                 numericalFluentCallbackType numericalFluentCallback, int relaxed) {
  PredicateList* all = nullptr;
  if (!predicateCallback(all) || all == nullptr) return INFINITE_COST;
  double n = 0;
  for (const Predicate& p : *all) n += p.value ? 1 : 0;
  delete all;
  return n;
}

/// Like levelCost, but flagged ATTACHE_MODULE_NO_CACHE: must be called every time.
double uncachedLevel(const ParameterList& parameterList, predicateCallbackType predicateCallback,
                     numericalFluentCallbackType numericalFluentCallback, int relaxed) {
  return levelCost(parameterList, predicateCallback, numericalFluentCallback, relaxed);
}

/// Writes (level ?x) + 1 (reads the current value through writtenVars).
int bumpLevel(const ParameterList& parameterList, predicateCallbackType predicateCallback,
              numericalFluentCallbackType numericalFluentCallback, int relaxed,
              vector<double>& writtenVars) {
  if (writtenVars.size() != 1) return 0;
  writtenVars[0] += 1;
  return 1;
}

unsigned attacheModuleFlags(const char* functionName) {
  const string f = functionName;
  if (f == "uncachedLevel") return ATTACHE_MODULE_NO_CACHE;
  return 0;
}

VERIFY_CONDITIONCHECKER_DEF(levelCost);
VERIFY_CONDITIONCHECKER_DEF(clearAndLevel);
VERIFY_CONDITIONCHECKER_DEF(countTrue);
VERIFY_CONDITIONCHECKER_DEF(uncachedLevel);
VERIFY_APPLYEFFECT_DEF(bumpLevel);

}  // extern "C"
