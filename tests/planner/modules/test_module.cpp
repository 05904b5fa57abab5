// libtestModule.so — modules of TFD/M's modules-test (peg solitaire) and costtest benchmarks,
// written from the behaviour in ../shared/benchmarks/tfd-modular/README.md. Compiled exactly as a
// third-party TFD/M module would be: only the public API header, through its TFD/M path.
#include "tfd_modules/module_api/pddlModuleTypes.h"

using namespace modules;

namespace {

/// Road durations of the costtest domain: symmetric, 1 for anything not listed.
double drive_cost(const string& a, const string& b) {
  if (a == b) return 1;
  const auto is = [&](const char* x, const char* y) {
    return (a == x && b == y) || (a == y && b == x);
  };
  if (is("l1", "l2") || is("l2", "l3")) return 10;
  if (is("l1", "l3")) return 42;
  return 1;
}

}  // namespace

extern "C" {

/// Always holds.
double checkTrue(const ParameterList& parameterList, predicateCallbackType predicateCallback,
                 numericalFluentCallbackType numericalFluentCallback, int relaxed) {
  return 0;
}

/// Writes (stepped-on ?target) + 1, reading the current value through the callback.
int countIt(const ParameterList& parameterList, predicateCallbackType predicateCallback,
            numericalFluentCallbackType numericalFluentCallback, int relaxed,
            vector<double>& writtenVars) {
  if (parameterList.size() != 1 || writtenVars.size() != 1) return 0;
  NumericalFluentList fluents;
  ParameterList args;
  args.push_back(Parameter("", "", parameterList[0].value));
  fluents.push_back(NumericalFluent("stepped-on", args));
  NumericalFluentList* request = &fluents;
  if (!numericalFluentCallback(request)) return 0;
  writtenVars[0] = fluents[0].value + 1;
  return 1;
}

/// Duration of (drive ?x ?y): see drive_cost.
double costDrive(const ParameterList& parameterList, predicateCallbackType predicateCallback,
                 numericalFluentCallbackType numericalFluentCallback, int relaxed) {
  if (parameterList.size() != 2) return INFINITE_COST;
  return drive_cost(parameterList[0].value, parameterList[1].value);
}

VERIFY_CONDITIONCHECKER_DEF(checkTrue);
VERIFY_APPLYEFFECT_DEF(countIt);
VERIFY_CONDITIONCHECKER_DEF(costDrive);

}  // extern "C"
