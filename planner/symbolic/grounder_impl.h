#pragma once
// Internal to the grounder (planner/symbolic/grounder.h): the grounding pass object shared by
// grounder.cpp (instantiation) and grounder_assembly.cpp (numbering and GroundTask assembly).

#include <memory>
#include <vector>

#include "planner/symbolic/grounding_context.h"
#include "planner/symbolic/instantiator.h"
#include "planner/symbolic/metric_analysis.h"
#include "planner/symbolic/reachability.h"
#include "planner/symbolic/task.h"

namespace attache::symbolic::detail {

/// One ground effect before grouping.
struct RawEffect {
  enum class Kind : std::uint8_t { Add, Del, Numeric, Module };
  Kind kind = Kind::Add;
  Dnf condition;  ///< {{}} = unconditional
  bool condition_at_start = false;
  int fact = -1;          ///< Add/Del: context fact id
  NumericEffect numeric;  ///< Numeric: target = function instance id (renumbered later)
  int call = -1;          ///< Module
};

/// A ground operator before atom/fluent numbering.
struct RawOperator {
  int candidate = -1;
  int action = -1;
  std::vector<int> args;
  Conjunction pre;
  std::vector<RawEffect> start;
  std::vector<RawEffect> end;
  NumericExpression duration;
  NumericExpression cost;
};

class Grounder {
 public:
  Grounder(const Domain& d, const Problem& p, std::vector<Warning>& warnings,
           const GroundingLimits& limits = {});

  GroundTask run(GroundingStats* stats);

 private:
  void instantiate_all();
  void instantiate(int candidate, const int* key, int len);
  void effects(const Effect& e, std::vector<int>& binding, const Dnf& condition,
               bool condition_at_start, bool end_phase, std::vector<RawEffect>& out);
  NumericExpression duration(const Action& a, std::vector<int>& binding);
  bool update_status();
  /// Whether anything of `op` evaluated between its start and end effects could read `fact`.
  bool observes_intermediate(const RawOperator& op, int fact) const;
  GroundTask assemble(GroundingStats* stats);

  // Assembly helpers.
  void remap(NumericExpression& e) const;
  void add_literal(const GLiteral& l, RuntimeCondition& rc) const;
  bool build_operator(const RawOperator& raw, GroundOperator& op);
  void build_phase(const std::vector<RawEffect>& raw, Phase& phase) const;

  const Domain& domain_;
  const Problem& problem_;
  std::vector<Warning>& warnings_;
  GroundingContext ctx_;
  std::vector<FactStatus> status_;
  Instantiator inst_;
  MetricAnalysis metric_;
  std::unique_ptr<RelaxedReachability> reach_;
  std::vector<RawOperator> raw_;
  std::vector<int> candidate_order_;
  int pruned_ = 0;

  // Assembly state.
  std::vector<AtomId> atom_of_fact_;    ///< -1: not a state atom
  std::vector<FluentId> fluent_of_fi_;  ///< -1: not a state fluent
  std::vector<char> relevant_;
};

}  // namespace attache::symbolic::detail
