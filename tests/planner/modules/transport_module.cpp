// libtransportModule.so — can_load for TFD/M's transport-modules benchmark: does package ?p still
// fit into vehicle ?v next to what it already carries, by greedy guillotine packing of cubes?
// Behaviour as specified in ../shared/benchmarks/tfd-modular/README.md.
#include <algorithm>
#include <cmath>
#include <functional>

#include "tfd_modules/module_api/pddlModuleTypes.h"

using namespace modules;

namespace {

/// Edges are cube roots, so exact fits (size 8 in capacity 8) must survive rounding.
constexpr double kFitTolerance = 1e-9;

/// Packs items (edges, sorted largest first; placed ones are removed) into box x ≤ y ≤ z.
void pack(double x, double y, double z, std::vector<double>& items) {
  double e[3] = {x, y, z};
  std::sort(e, e + 3);
  if (e[0] <= kFitTolerance || items.empty()) return;
  // Largest remaining item whose edge fits the box's smallest edge.
  auto it = std::find_if(items.begin(), items.end(),
                         [&](double b) { return b <= e[0] * (1 + kFitTolerance); });
  if (it == items.end()) return;
  const double b = *it;
  items.erase(it);
  pack(e[0] - b, b, b, items);
  pack(e[0], e[1] - b, b, items);
  pack(e[0], e[1], e[2] - b, items);
}

}  // namespace

extern "C" {

double can_load(const ParameterList& parameterList, predicateCallbackType predicateCallback,
                numericalFluentCallbackType numericalFluentCallback, int relaxed) {
  if (parameterList.size() != 2) return INFINITE_COST;
  const string& vehicle = parameterList[0].value;
  const string& package = parameterList[1].value;

  // Whole state: which packages are in the vehicle already?
  PredicateList* state = NULL;
  if (!predicateCallback(state) || state == NULL) return INFINITE_COST;
  vector<string> loaded;
  for (size_t i = 0; i < state->size(); ++i) {
    const Predicate& p = (*state)[i];
    if (p.value && p.name == "in" && p.parameters.size() == 2 && p.parameters[1].value == vehicle) {
      loaded.push_back(p.parameters[0].value);
    }
  }
  delete state;  // the planner allocated it for us

  NumericalFluentList request;
  loaded.push_back(package);
  for (size_t i = 0; i < loaded.size(); ++i) {
    ParameterList args;
    args.push_back(Parameter("", "", loaded[i]));
    request.push_back(NumericalFluent("package-size", args));
  }
  ParameterList v;
  v.push_back(Parameter("", "", vehicle));
  request.push_back(NumericalFluent("capacity", v));
  NumericalFluentList* requestPtr = &request;
  if (!numericalFluentCallback(requestPtr)) return INFINITE_COST;

  std::vector<double> items;
  for (size_t i = 0; i + 1 < request.size(); ++i) items.push_back(std::cbrt(request[i].value));
  std::sort(items.begin(), items.end(), std::greater<double>());
  const double container = std::cbrt(std::max(0.0, request.back().value));
  pack(container, container, container, items);
  return items.empty() ? 0 : INFINITE_COST;
}

VERIFY_CONDITIONCHECKER_DEF(can_load);

}  // extern "C"
