#pragma once
// How the :metric turns into operator costs (internal to the grounder).
//
// A function whose every change is an unconditional increase/decrease is a *cost function*; a
// linear metric over cost functions and total-time then decomposes into per-operator costs
// (coefficient × increment, plus the duration for total-time). Cost functions that nothing reads
// leave the state, so (total-cost) does not make every state distinct. Other metrics (maximize,
// non-linear, assigned cost functions) are reported as a warning and searched with unit /
// duration costs.

#include <unordered_map>
#include <utility>
#include <vector>

#include "planner/symbolic/grounding_context.h"
#include "planner/symbolic/task.h"

namespace attache::symbolic {

class MetricAnalysis {
 public:
  MetricAnalysis(GroundingContext& ctx, std::vector<Warning>& warnings);

  /// Scans the domain and decomposes `metric`; call once before the queries below.
  void analyse(const Metric& metric);

  /// Coefficient with which increments of function instance `fi` count as cost (0: none).
  double coefficient(int fi) const;
  /// The instance exists only to accumulate cost or is write-only: not part of the state.
  bool removed_from_state(int fi) const;
  /// Cost expression of an operator: Σ coefficient × increment (`terms`) plus the time part.
  NumericExpression operator_cost(
      const std::vector<std::pair<double, const NumericExpression*>>& terms, bool durative,
      const NumericExpression& duration) const;
  CostKind cost_kind() const { return kind_; }

 private:
  bool linearize(const NumericExpr& e, double factor);

  GroundingContext& ctx_;
  std::vector<Warning>& warnings_;
  std::vector<char> read_;       ///< per function: appears in some expression
  std::vector<char> bad_write_;  ///< per function: assigned/scaled/conditional/module-written
  std::vector<char> module_written_;
  bool domain_has_modules_ = false;
  bool has_durative_ = false;
  bool use_metric_ = false;
  double time_coef_ = 0.0;
  std::unordered_map<int, double> coef_;
  CostKind kind_ = CostKind::Unit;
};

}  // namespace attache::symbolic
