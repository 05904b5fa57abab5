// libcrewPlanningModule.so — modules of TFD/M's crewplanning-modules benchmark
// (../shared/benchmarks/tfd-modular/README.md).
#include "tfd_modules/module_api/pddlModuleTypes.h"

using namespace modules;

extern "C" {

/// Holds iff (available ?c) is true in the current state.
double available(const ParameterList& parameterList, predicateCallbackType predicateCallback,
                 numericalFluentCallbackType numericalFluentCallback, int relaxed) {
  if (parameterList.size() != 1) return INFINITE_COST;
  PredicateList request;
  ParameterList args;
  args.push_back(Parameter("", "", parameterList[0].value));
  request.push_back(Predicate("available", args, false));
  PredicateList* requestPtr = &request;
  if (!predicateCallback(requestPtr)) return INFINITE_COST;
  return request[0].value ? 0 : INFINITE_COST;
}

/// Writes (effectsCalled) + 1.
int effectCall(const ParameterList& parameterList, predicateCallbackType predicateCallback,
               numericalFluentCallbackType numericalFluentCallback, int relaxed,
               vector<double>& writtenVars) {
  if (writtenVars.size() != 1) return 0;
  NumericalFluentList request;
  request.push_back(NumericalFluent("effectsCalled", ParameterList()));
  NumericalFluentList* requestPtr = &request;
  if (!numericalFluentCallback(requestPtr)) return 0;
  writtenVars[0] = request[0].value + 1;
  return 1;
}

VERIFY_CONDITIONCHECKER_DEF(available);
VERIFY_APPLYEFFECT_DEF(effectCall);

}  // extern "C"
