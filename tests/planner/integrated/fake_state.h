#pragma once
// A planner state for calling the manipulation modules directly, without the symbolic search:
// predicates and fluents in maps, exposed through TFD/M-style callbacks (thread-local "current").

#include <tfdm_interface.h>

#include <map>
#include <string>
#include <vector>

namespace attache::testing {

struct FakeState {
  std::map<std::string, bool> atoms;      ///< "(on red_box table1_p1)"
  std::map<std::string, double> fluents;  ///< "(q0)", "(p3 red_box)"

  static std::string key(const std::string& name, const modules::ParameterList& args) {
    std::string k = "(" + name;
    for (const auto& a : args) k += " " + a.value;
    return k + ")";
  }
};

inline FakeState*& current_state() {
  static thread_local FakeState* s = nullptr;
  return s;
}

inline bool fake_predicates(modules::PredicateList*& list) {
  if (list == nullptr) return false;
  for (auto& p : *list) {
    const auto it = current_state()->atoms.find(FakeState::key(p.name, p.parameters));
    p.value = it != current_state()->atoms.end() && it->second;
  }
  return true;
}

inline bool fake_fluents(modules::NumericalFluentList*& list) {
  if (list == nullptr) return false;
  for (auto& f : *list) {
    const auto it = current_state()->fluents.find(FakeState::key(f.name, f.parameters));
    if (it == current_state()->fluents.end()) return false;
    f.value = it->second;
  }
  return true;
}

}  // namespace attache::testing
