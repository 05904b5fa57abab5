#pragma once
// Shared state of one grounding run (internal to the grounder): object domains of types, the
// static/fluent classification of predicates and functions, and interned ground facts with their
// status (static, initially true, relaxed-reachable).

#include <deque>
#include <string>
#include <vector>

#include "planner/symbolic/grounding_interrupt.h"
#include "planner/symbolic/pddl_ast.h"
#include "planner/symbolic/tuple_interner.h"

namespace attache::symbolic {

class GroundingContext {
 public:
  GroundingContext(const Domain& domain, const Problem& problem);

  const Domain& domain;
  const Problem& problem;
  int num_objects = 0;
  /// Polled by every grounding loop (time limit, cancellation); set before grounding starts.
  GroundingInterrupt interrupt;

  /// Objects that may fill a variable of the (either-)types `types`, ascending.
  const std::vector<int>& objects_of(const std::vector<int>& types);
  /// Per object: may it fill a variable of `types`?
  const std::vector<char>& object_mask(const std::vector<int>& types);

  /// A predicate is fluent iff some action adds or deletes it.
  std::vector<char> fluent_predicate;
  /// A function is fluent iff some action changes it (numeric effect or effect module).
  std::vector<char> fluent_function;

  // --- Ground predicate instances ("facts").
  /// Id of (predicate, args), interning it.
  int fact(int predicate, const int* args);
  /// Id or -1 without interning.
  int find_fact(int predicate, const int* args) const;
  int num_facts() const { return facts_.size(); }
  int fact_predicate(int f) const { return facts_.tuple(f)[0]; }
  const int* fact_args(int f) const { return facts_.tuple(f) + 1; }
  int fact_arity(int f) const { return facts_.length(f) - 1; }
  std::vector<char> fact_init;     ///< true in the initial state
  std::vector<char> fact_reached;  ///< relaxed reachable (fluent predicates) — set by reachability

  /// Static truth: predicate static and the atom is in the initial state.
  bool static_true(int predicate, const int* args) const {
    const int f = find_fact(predicate, args);
    return f >= 0 && fact_init[f];
  }

  // --- Ground function instances.
  int function_instance(int function, const int* args);
  int find_function_instance(int function, const int* args) const;
  int num_function_instances() const { return functions_.size(); }
  int function_symbol(int fi) const { return functions_.tuple(fi)[0]; }
  const int* function_args(int fi) const { return functions_.tuple(fi) + 1; }
  int function_arity(int fi) const { return functions_.length(fi) - 1; }
  /// Initial value of a function instance; 0 when not initialised (TFD/M behaviour).
  double initial_value(int fi) const;

 private:
  TupleInterner facts_;
  TupleInterner functions_;
  std::vector<double> function_init_;
  std::vector<char> function_has_init_;
  // deque: objects_of()/object_mask() hand out references that must survive later insertions
  // (rules keep pointers to the domains of all their parameters).
  std::deque<std::vector<int>> domain_cache_objects_;
  std::deque<std::vector<char>> domain_cache_mask_;
  std::vector<std::vector<int>> domain_cache_keys_;
  std::vector<int> scratch_;

  int domain_index(const std::vector<int>& types);
};

}  // namespace attache::symbolic
