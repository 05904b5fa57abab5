#include "planner/symbolic/lifted_state.h"

namespace attache::symbolic {

namespace {

std::vector<int> objects_of(const std::vector<Term>& args) {
  std::vector<int> out;
  out.reserve(args.size());
  for (const Term& t : args) out.push_back(t.object);
  return out;
}

}  // namespace

LiftedState LiftedState::initial(const Problem& problem) {
  LiftedState s;
  for (const Atom& a : problem.init) s.add(a.predicate, objects_of(a.args));
  for (const FluentValue& f : problem.init_values) {
    s.set_value(f.fluent.function, objects_of(f.fluent.args), f.value);
  }
  return s;
}

double LiftedState::value(int function, const std::vector<int>& args, bool* defined) const {
  auto it = fluents_.find(GroundKey(function, args));
  if (defined) *defined = it != fluents_.end();
  return it == fluents_.end() ? 0.0 : it->second;
}

bool LiftedState::fluent_value(int function, const std::vector<int>& args, double& v) const {
  bool defined = false;
  v = value(function, args, &defined);
  return defined;
}

void LiftedState::for_each_true_atom(
    const std::function<void(int, const std::vector<int>&)>& visit) const {
  for (const GroundKey& a : atoms_) visit(a.first, a.second);
}

void LiftedState::for_each_fluent(
    const std::function<void(int, const std::vector<int>&, double)>& visit) const {
  for (const auto& [key, v] : fluents_) visit(key.first, key.second, v);
}

}  // namespace attache::symbolic
