#pragma once
// Evaluates lifted conditions, numeric expressions and effects of the PDDL/M AST directly on a
// LiftedState under a variable binding — no grounding, no compilation. The plan validator's
// semantics engine; it explains every false condition (which atom, comparison or module call,
// and where it is written) so a user can see why a plan step is not applicable.

#include <string>
#include <vector>

#include "planner/symbolic/lifted_state.h"
#include "planner/symbolic/module_runtime.h"
#include "planner/symbolic/pddl_ast.h"

namespace attache::symbolic {

/// slot → Problem::objects index (see Term::slot); sized Action::num_slots.
using Bindings = std::vector<int>;

/// Why a condition is false or a value undefined: the innermost culprit and its location in
/// the domain/problem file.
struct Explanation {
  std::string reason;
  SourceLocation where;
};

/// The ground changes one effect phase makes, all computed in the phase's state before any is
/// applied (PDDL 2.1 semantics: deletes first, then adds, then numeric updates in order).
struct EffectBatch {
  struct Update {
    GroundKey target;
    Effect::Kind op = Effect::Kind::Assign;
    double value = 0.0;
  };
  std::vector<GroundKey> del;
  std::vector<GroundKey> add;
  std::vector<Update> numeric;
  bool failed = false;  ///< a right-hand side was undefined; `why` says which
  Explanation why;
};

/// Not thread-safe (module calls go through one ModuleRuntime). `modules` may be null only for
/// domains without modules.
class LiftedEvaluator {
 public:
  LiftedEvaluator(const Domain& domain, const Problem& problem, ModuleRuntime* modules);

  /// Truth of `c` in `s`. `duration` is ?duration (durative actions only). When false and `why`
  /// is non-null, explains the first failing part. Quantifiers bind slots of `b` temporarily.
  bool holds(const Condition& c, const LiftedState& s, Bindings& b, double duration,
             Explanation* why);

  /// Value of `e` in `s`; NaN (with `why` filled) when undefined: division by zero, a module
  /// call that failed or returned INFINITE_COST. `total_time` is (total-time), for metrics.
  double value(const NumericExpr& e, const LiftedState& s, const Bindings& b, double duration,
               Explanation* why, double total_time = 0.0);

  /// Adds the ground changes of `e` to `out`. Conditions and right-hand sides are evaluated in
  /// `s`; `when` conditions timed `at start` inside an at-end effect in `start_state`.
  void collect(const Effect& e, const LiftedState& s, const LiftedState& start_state, Bindings& b,
               double duration, EffectBatch& out);

  /// Applies `batch` to `s` (deletes, adds, then numeric updates in order).
  static void apply(const EffectBatch& batch, LiftedState& s);

  /// Objects that are (of a subtype of) one of `types`.
  const std::vector<int>& objects_of(const std::vector<int>& types);
  bool object_has_type(int object, const std::vector<int>& types) const;

  /// "(on box1 table1)" under `b`.
  std::string atom_string(int predicate, const std::vector<int>& args) const;
  std::string fluent_string(int function, const std::vector<int>& args) const;
  std::string module_string(int module, const std::vector<int>& args) const;

  /// Module failures seen so far (a throwing checker counts as false, a throwing effect as
  /// no effect); each message names the module and the arguments.
  std::vector<std::string> take_warnings();

 private:
  std::vector<int> ground(const std::vector<Term>& args, const Bindings& b) const;
  bool quantified(const Condition& c, std::size_t var, const LiftedState& s, Bindings& b,
                  double duration, Explanation* why);
  void collect_forall(const Effect& e, std::size_t var, const LiftedState& s,
                      const LiftedState& start_state, Bindings& b, double duration,
                      EffectBatch& out);
  double module_value(const ModuleCall& call, const LiftedState& s, const Bindings& b,
                      Explanation* why);

  const Domain& domain_;
  const Problem& problem_;
  ModuleRuntime* modules_;
  std::map<std::vector<int>, std::vector<int>> objects_by_types_;
  std::vector<std::string> warnings_;
};

}  // namespace attache::symbolic
