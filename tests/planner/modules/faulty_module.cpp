// libfaultyModule.so — misbehaving modules for the failure-handling tests: throwing, NaN,
// resizing writtenVars, init/exit bookkeeping, the attacheModuleFlags extension.
#include <cmath>
#include <stdexcept>

#include "tfd_modules/module_api/pddlModuleTypes.h"

using namespace modules;

namespace {
string g_last_init;
string g_last_exit;
string g_last_whole;
int g_init_calls = 0;
}  // namespace

extern "C" {

double throwingChecker(const ParameterList&, predicateCallbackType, numericalFluentCallbackType,
                       int) {
  throw std::runtime_error("geometry backend exploded");
}

double nanChecker(const ParameterList&, predicateCallbackType, numericalFluentCallbackType, int) {
  return std::nan("");
}

/// Holds iff the first parameter's object name has an even length; reads nothing.
double evenNameChecker(const ParameterList& parameterList, predicateCallbackType,
                       numericalFluentCallbackType, int) {
  return parameterList.at(0).value.size() % 2 == 0 ? 0 : INFINITE_COST;
}

int throwingEffect(const ParameterList&, predicateCallbackType, numericalFluentCallbackType, int,
                   vector<double>&) {
  throw 42;  // not even a std::exception
}

int resizingEffect(const ParameterList&, predicateCallbackType, numericalFluentCallbackType, int,
                   vector<double>& writtenVars) {
  writtenVars.push_back(1.0);
  return 1;
}

/// Reads the whole state through both callbacks and counts what it saw into writtenVars[0];
/// faultyLastWholeState() shows every field of what it saw.
int wholeStateEffect(const ParameterList&, predicateCallbackType predicateCallback,
                     numericalFluentCallbackType numericalFluentCallback, int,
                     vector<double>& writtenVars) {
  PredicateList* atoms = NULL;
  NumericalFluentList* fluents = NULL;
  if (!predicateCallback(atoms) || !numericalFluentCallback(fluents)) return 0;
  writtenVars.at(0) = static_cast<double>(atoms->size() * 100 + fluents->size());
  auto params = [](const ParameterList& pl) {
    string out;
    for (size_t i = 0; i < pl.size(); ++i)
      out += "[" + pl[i].name + "|" + pl[i].type + "|" + pl[i].value + "]";
    return out;
  };
  g_last_whole.clear();
  for (size_t i = 0; i < atoms->size(); ++i) {
    const Predicate& p = (*atoms)[i];
    g_last_whole += p.name + params(p.parameters) + (p.value ? "=true " : "=false ");
  }
  for (size_t i = 0; i < fluents->size(); ++i) {
    const NumericalFluent& f = (*fluents)[i];
    g_last_whole += f.name + params(f.parameters) + "=" + std::to_string(f.value) + " ";
  }
  delete atoms;
  delete fluents;
  return 1;
}

void recordingInit(int argc, char** argv) {
  ++g_init_calls;
  g_last_init.clear();
  for (int i = 0; i < argc; ++i) g_last_init += (i ? " " : "") + string(argv[i]);
}

void throwingInit(int, char**) {
  throw std::invalid_argument("bad module option");
}

void recordingExit(const RawPlan& plan, int argc, char** argv, predicateCallbackType,
                   numericalFluentCallbackType) {
  g_last_exit = std::to_string(plan.size()) + " steps";
  for (size_t i = 0; i < plan.size(); ++i) g_last_exit += "; " + plan[i].name;
}

const char* faultyLastInit() {
  return g_last_init.c_str();
}
int faultyInitCalls() {
  return g_init_calls;
}
const char* faultyLastExit() {
  return g_last_exit.c_str();
}
const char* faultyLastWholeState() {
  return g_last_whole.c_str();
}

unsigned attacheModuleFlags(const char* functionName) {
  const string f(functionName);
  if (f == "evenNameChecker") return ATTACHE_MODULE_RELAXED;
  if (f == "throwingChecker") return ATTACHE_MODULE_NO_CACHE;
  return 0;
}

VERIFY_CONDITIONCHECKER_DEF(throwingChecker);
VERIFY_CONDITIONCHECKER_DEF(nanChecker);
VERIFY_CONDITIONCHECKER_DEF(evenNameChecker);
VERIFY_APPLYEFFECT_DEF(throwingEffect);
VERIFY_APPLYEFFECT_DEF(resizingEffect);
VERIFY_APPLYEFFECT_DEF(wholeStateEffect);
VERIFY_INIT_MODULE_DEF(recordingInit);
VERIFY_INIT_MODULE_DEF(throwingInit);
VERIFY_EXIT_MODULE_DEF(recordingExit);

}  // extern "C"
