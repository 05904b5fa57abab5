#pragma once
// Relaxed reachability for grounding (internal to the grounder): a semi-naive Datalog-style
// fixpoint over the positive atoms of action preconditions. Each newly reached atom is joined with
// the atoms reached before it against every precondition that mentions its predicate, so every
// ground action is found once, when the last of its precondition atoms arrives. Parts of a
// precondition that are not plain positive atoms (quantifiers, disjunctions, negations, numeric
// tests, modules) are evaluated three-valued against the static facts and otherwise assumed to
// hold; the result is an over-approximation of the reachable atoms and actions, which the grounder
// then simplifies.

#include <vector>

#include "planner/symbolic/grounding_context.h"

namespace attache::symbolic {

/// Three-valued truth for conditions under partial knowledge.
enum class Tri : std::uint8_t { False, True, Unknown };

/// Kleene evaluation of `c` where only static predicates/functions are known; `binding` maps
/// variable slots to objects (quantifier slots are used as scratch).
Tri evaluate_static(GroundingContext& ctx, const Condition& c, std::vector<int>& binding);

/// Value of a numeric expression whose functions are all static; false when it is not.
bool evaluate_static_number(GroundingContext& ctx, const NumericExpr& e,
                            const std::vector<int>& binding, double* value);

class RelaxedReachability {
 public:
  explicit RelaxedReachability(GroundingContext& ctx);

  /// Runs the fixpoint; afterwards ctx.fact_reached marks the reachable fluent atoms.
  void run();

  /// Ground actions found: (action, args...) tuples; valid() says whether the static part of its
  /// precondition can hold.
  const TupleInterner& candidates() const { return candidates_; }
  bool valid(int candidate) const { return candidate_valid_[candidate]; }

 private:
  struct Pattern {
    int predicate;
    std::vector<Term> args;
    bool is_static;
  };
  struct Rule {
    int action;
    int num_params;
    std::vector<Pattern> body;
    std::vector<std::pair<Term, Term>> equal;      ///< top-level (= a b)
    std::vector<std::pair<Term, Term>> not_equal;  ///< top-level (not (= a b))
    std::vector<const std::vector<char>*> param_mask;
    std::vector<const std::vector<int>*> param_domain;
    std::vector<std::vector<int>> order;  ///< per trigger body position: join order of the rest
    std::vector<int> full_order;          ///< join order with nothing bound (no fluent trigger)
  };
  struct Tuples {
    int arity = 0;
    std::vector<int> flat;
    std::vector<std::vector<std::vector<int>>> by_pos;  ///< [position][object] -> tuple indices
    int count() const {
      return arity == 0 ? static_cast<int>(flat.size()) : int(flat.size()) / arity;
    }
  };

  void build_rule(int action);
  std::vector<int> join_order(const Rule& r, int trigger) const;
  void add_tuple(int predicate, const int* args);
  void join(const Rule& r, const std::vector<int>& order, std::size_t depth,
            std::vector<int>& binding);
  void enumerate_free(const Rule& r, int param, std::vector<int>& binding);
  void emit(const Rule& r, std::vector<int>& binding);
  bool bind_pattern(const Rule& r, const Pattern& p, const int* tuple, std::vector<int>& binding,
                    std::vector<int>& newly_bound);
  void relaxed_adds(const Effect& e, std::vector<int>& binding);

  GroundingContext& ctx_;
  std::vector<Rule> rules_;
  std::vector<std::vector<std::pair<int, int>>> triggers_;  ///< predicate -> (rule, position)
  std::vector<Tuples> tuples_;                              ///< per predicate: reached so far
  std::vector<int> queue_;
  std::size_t queue_head_ = 0;
  TupleInterner candidates_;
  std::vector<char> candidate_valid_;
  std::vector<int> key_;
  std::vector<int> args_;
};

}  // namespace attache::symbolic
