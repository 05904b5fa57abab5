#pragma once
// Instantiation of lifted conditions and expressions under a variable binding (internal to the
// grounder): quantifiers are expanded over the finite object sets, everything known statically is
// folded to true/false, and what remains is brought into disjunctive normal form over literals
// (fluent atoms, numeric comparisons, module conditions).

#include <cstdint>
#include <string>
#include <vector>

#include "planner/symbolic/grounding_context.h"
#include "planner/symbolic/task.h"
#include "planner/symbolic/tuple_interner.h"

namespace attache::symbolic {

/// How the grounder currently classifies a ground fact.
enum class FactStatus : std::uint8_t { False, True, Fluent };

/// A literal of a ground condition. Atoms are GroundingContext fact ids, numeric literals index
/// Instantiator::numeric_pool(), modules are ground module call ids.
struct GLiteral {
  enum class Kind : std::uint8_t { Atom, Numeric, Module };
  Kind kind = Kind::Atom;
  bool positive = true;
  /// Checked in the state after the start effects (over all / at end of a durative action).
  bool late = false;
  int index = -1;

  bool operator<(const GLiteral& o) const {
    if (kind != o.kind) return kind < o.kind;
    if (index != o.index) return index < o.index;
    if (late != o.late) return late < o.late;
    return positive < o.positive;
  }
  bool operator==(const GLiteral& o) const {
    return kind == o.kind && index == o.index && late == o.late && positive == o.positive;
  }
};

using Conjunction = std::vector<GLiteral>;  ///< sorted, no duplicates
using Dnf = std::vector<Conjunction>;       ///< {} = false, {{}} = true

/// A simplified ground formula.
struct GNode {
  enum class Kind : std::uint8_t { True, False, And, Or, Lit };
  Kind kind = Kind::True;
  GLiteral lit;
  std::vector<GNode> children;
};

class Instantiator {
 public:
  /// `status` (one entry per context fact; facts interned later count as False) decides how atoms
  /// are folded. Held by reference: the grounder updates it between passes.
  Instantiator(GroundingContext& ctx, const std::vector<FactStatus>& status);

  /// Ground `c` under `binding` (quantifier slots are scratch). `late` tags the literals.
  GNode condition(const Condition& c, std::vector<int>& binding, bool late);
  /// DNF of `n`; throws ParseError at `where` when it exceeds the size limit.
  Dnf dnf(const GNode& n, const SourceLocation& where, const std::string& what);

  /// Compiles a numeric expression; Op::Fluent instructions carry *function instance* ids of the
  /// context (the grounder renumbers them to state fluents). Constant subtrees are folded.
  NumericExpression expression(const NumericExpr& e, const std::vector<int>& binding);
  /// Id of the ground module call (module, args...).
  int module_call(const ModuleCall& m, const std::vector<int>& binding);

  const std::vector<NumericCondition>& numeric_pool() const { return numeric_pool_; }
  int num_module_calls() const { return module_calls_.size(); }
  int module_of_call(int call) const { return module_calls_.tuple(call)[0]; }
  std::vector<int> module_call_args(int call) const;
  /// Function-instance ids written by an effect module call (-1: not a fluent of the task).
  const std::vector<int>& module_call_written(int call) const { return written_[call]; }

  /// Ground object arguments of a term list.
  void resolve_args(const std::vector<Term>& terms, const std::vector<int>& binding,
                    std::vector<int>& out) const;

 private:
  GNode build(const Condition& c, std::vector<int>& binding, bool negated, bool late);
  GNode literal(GLiteral::Kind kind, int index, bool positive, bool late) const;
  int numeric_literal(CompareOp op, NumericExpression lhs, NumericExpression rhs);
  void compile(const NumericExpr& e, const std::vector<int>& binding, NumericExpression& out);
  Dnf dnf_rec(const GNode& n, std::size_t limit, bool* overflow);

  GroundingContext& ctx_;
  const std::vector<FactStatus>& status_;
  std::vector<NumericCondition> numeric_pool_;
  TupleInterner module_calls_;
  std::vector<std::vector<int>> written_;
  std::vector<int> scratch_;
};

/// Simplifies a conjunction in place (sort, deduplicate); false when it contains an atom and its
/// negation at the same time point.
bool normalize_conjunction(Conjunction& c);

}  // namespace attache::symbolic
