#pragma once
// A state of the lifted task as plain sets and maps: the plan validator's own state
// representation, deliberately independent of the search's packed states and grounding so the
// validator can catch their mistakes. Slow but obviously correct.

#include <map>
#include <set>
#include <utility>
#include <vector>

#include "planner/symbolic/pddl_ast.h"
#include "planner/symbolic/state_accessor.h"

namespace attache::symbolic {

/// (predicate or function index, object indices).
using GroundKey = std::pair<int, std::vector<int>>;

class LiftedState : public StateAccessor {
 public:
  LiftedState() = default;
  /// The problem's initial state: its (:init) atoms and fluent values.
  static LiftedState initial(const Problem& problem);

  bool holds(int predicate, const std::vector<int>& args) const {
    return atoms_.count(GroundKey(predicate, args)) != 0;
  }
  void add(int predicate, const std::vector<int>& args) { atoms_.emplace(predicate, args); }
  void remove(int predicate, const std::vector<int>& args) {
    atoms_.erase(GroundKey(predicate, args));
  }
  /// The fluent's value; `defined` tells whether it ever got one (undefined reads as 0).
  double value(int function, const std::vector<int>& args, bool* defined = nullptr) const;
  void set_value(int function, const std::vector<int>& args, double v) {
    fluents_[GroundKey(function, args)] = v;
  }
  const std::set<GroundKey>& atoms() const { return atoms_; }
  const std::map<GroundKey, double>& fluents() const { return fluents_; }

  // StateAccessor
  bool predicate_value(int predicate, const std::vector<int>& args) const override {
    return holds(predicate, args);
  }
  bool fluent_value(int function, const std::vector<int>& args, double& value) const override;
  void for_each_true_atom(
      const std::function<void(int, const std::vector<int>&)>& visit) const override;
  void for_each_fluent(
      const std::function<void(int, const std::vector<int>&, double)>& visit) const override;

 private:
  std::set<GroundKey> atoms_;
  std::map<GroundKey, double> fluents_;
};

}  // namespace attache::symbolic
