#include "planner/symbolic/metric_analysis.h"

#include <functional>

namespace attache::symbolic {

MetricAnalysis::MetricAnalysis(GroundingContext& ctx, std::vector<Warning>& warnings)
    : ctx_(ctx), warnings_(warnings) {}

void MetricAnalysis::analyse(const Metric& metric) {
  const Domain& d = ctx_.domain;
  read_.assign(d.functions.size(), 0);
  bad_write_.assign(d.functions.size(), 0);
  module_written_.assign(d.functions.size(), 0);
  domain_has_modules_ = !d.modules.empty();
  std::function<void(const NumericExpr&)> reads = [&](const NumericExpr& e) {
    if (e.kind == NumericExpr::Kind::Fluent) read_[e.fluent.function] = 1;
    for (const NumericExpr& c : e.children) reads(c);
  };
  std::function<void(const Condition&)> cond = [&](const Condition& c) {
    for (const NumericExpr& e : c.exprs) reads(e);
    for (const Condition& ch : c.children) cond(ch);
  };
  std::function<void(const Effect&, bool)> eff = [&](const Effect& e, bool conditional) {
    switch (e.kind) {
      case Effect::Kind::When:
        cond(e.condition);
        eff(e.children[0], true);
        return;
      case Effect::Kind::Increase:
      case Effect::Kind::Decrease:
        reads(e.value);
        if (conditional) bad_write_[e.fluent.function] = 1;
        return;
      case Effect::Kind::Assign:
      case Effect::Kind::ScaleUp:
      case Effect::Kind::ScaleDown:
        reads(e.value);
        bad_write_[e.fluent.function] = 1;
        // Scaling reads the old value.
        if (e.kind != Effect::Kind::Assign) read_[e.fluent.function] = 1;
        return;
      case Effect::Kind::Module:
        for (const FluentTerm& w : d.modules[e.module.module].written) {
          bad_write_[w.function] = 1;
          module_written_[w.function] = 1;
        }
        return;
      default:
        for (const Effect& c : e.children) eff(c, conditional);
    }
  };
  for (const Action& a : d.actions) {
    has_durative_ = has_durative_ || a.durative;
    for (const TimedCondition& tc : a.conditions) cond(tc.condition);
    for (const TimedEffect& te : a.effects) eff(te.effect, false);
    for (const DurationConstraint& dc : a.duration) reads(dc.value);
  }
  cond(ctx_.problem.goal);

  use_metric_ = false;
  time_coef_ = 0.0;
  coef_.clear();
  if (metric.direction == Metric::Direction::Maximize) {
    warnings_.push_back({metric.where,
                         "maximising metrics are not optimised by the heuristic search; "
                         "operators are ranked by unit cost / duration instead"});
  } else if (metric.direction == Metric::Direction::Minimize) {
    if (linearize(metric.expr, 1.0)) {
      use_metric_ = true;
    } else {
      coef_.clear();
      time_coef_ = 0.0;
      warnings_.push_back({metric.where,
                           "the metric is not a linear sum of total-time and functions changed "
                           "only by unconditional increase/decrease; operators are ranked by "
                           "unit cost / duration instead"});
    }
  }
  if (use_metric_) {
    kind_ = coef_.empty() ? CostKind::TotalTime : CostKind::Metric;
  } else {
    kind_ = has_durative_ ? CostKind::TotalTime : CostKind::Unit;
  }
}

bool MetricAnalysis::linearize(const NumericExpr& e, double factor) {
  switch (e.kind) {
    case NumericExpr::Kind::Number:
      return true;  // constant offsets do not change which plan is cheaper
    case NumericExpr::Kind::TotalTime:
      time_coef_ += factor;
      return true;
    case NumericExpr::Kind::Fluent: {
      const int f = e.fluent.function;
      if (!ctx_.fluent_function[f]) return true;  // static: a constant
      if (bad_write_[f]) return false;
      std::vector<int> args;
      for (const Term& t : e.fluent.args) args.push_back(t.object);
      coef_[ctx_.function_instance(f, args.data())] += factor;
      return true;
    }
    case NumericExpr::Kind::Add:
      for (const NumericExpr& c : e.children) {
        if (!linearize(c, factor)) return false;
      }
      return true;
    case NumericExpr::Kind::Sub:
      if (e.children.size() == 1) return linearize(e.children[0], -factor);
      return linearize(e.children[0], factor) && linearize(e.children[1], -factor);
    case NumericExpr::Kind::Neg:
      return linearize(e.children[0], -factor);
    case NumericExpr::Kind::Mul:
    case NumericExpr::Kind::Div: {
      // Linear only when all but one factor are numbers.
      double k = 1.0;
      const NumericExpr* var = nullptr;
      for (std::size_t i = 0; i < e.children.size(); ++i) {
        const NumericExpr& c = e.children[i];
        if (c.kind == NumericExpr::Kind::Number) {
          if (e.kind == NumericExpr::Kind::Div && i > 0) {
            if (c.value == 0.0) return false;
            k /= c.value;
          } else {
            k *= c.value;
          }
        } else {
          if (var != nullptr || (e.kind == NumericExpr::Kind::Div && i > 0)) return false;
          var = &c;
        }
      }
      return var == nullptr || linearize(*var, factor * k);
    }
    default:
      return false;
  }
}

double MetricAnalysis::coefficient(int fi) const {
  if (!use_metric_) return 0.0;
  auto it = coef_.find(fi);
  return it == coef_.end() ? 0.0 : it->second;
}

bool MetricAnalysis::removed_from_state(int fi) const {
  const int f = ctx_.function_symbol(fi);
  if (read_[f] || bad_write_[f] || module_written_[f]) return false;
  // Write-only counters: modules may read any function through the callbacks, so with modules
  // only the metric's own cost functions leave the state.
  return !domain_has_modules_ || coefficient(fi) != 0.0;
}

NumericExpression MetricAnalysis::operator_cost(
    const std::vector<std::pair<double, const NumericExpression*>>& terms, bool durative,
    const NumericExpression& duration) const {
  using Op = NumericExpression::Op;
  if (!use_metric_) {
    return durative ? duration : NumericExpression::constant(1.0);
  }
  NumericExpression out = NumericExpression::constant(0.0);
  bool constant = true;
  double value = 0.0;
  auto add_term = [&](double k, const NumericExpression& e) {
    if (k == 0.0) return;
    if (e.is_constant()) {
      value += k * e.constant_value();
      return;
    }
    constant = false;
    out.code.insert(out.code.end(), e.code.begin(), e.code.end());
    out.code.push_back({Op::Constant, 0, k});
    out.code.push_back({Op::Mul, 0, 0});
    out.code.push_back({Op::Add, 0, 0});
  };
  for (const auto& [k, e] : terms) add_term(k, *e);
  if (time_coef_ != 0.0) {
    add_term(time_coef_, durative ? duration : NumericExpression::constant(1.0));
  }
  if (constant) return NumericExpression::constant(value);
  out.code.push_back({Op::Constant, 0, value});
  out.code.push_back({Op::Add, 0, 0});
  return out;
}

}  // namespace attache::symbolic
