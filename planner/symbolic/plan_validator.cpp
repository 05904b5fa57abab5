#include "planner/symbolic/plan_validator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace attache::symbolic {

namespace {

std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

const char* phase_name(TimeSpec t) {
  switch (t) {
    case TimeSpec::None:
      return "precondition";
    case TimeSpec::AtStart:
      return "at-start condition";
    case TimeSpec::OverAll:
      return "over-all condition";
    case TimeSpec::AtEnd:
      return "at-end condition";
  }
  return "condition";
}

const char* effect_phase_name(TimeSpec t) {
  switch (t) {
    case TimeSpec::AtStart:
      return "at-start effect";
    case TimeSpec::AtEnd:
      return "at-end effect";
    default:
      return "effect";
  }
}

}  // namespace

PlanValidator::PlanValidator(const Domain& domain, const Problem& problem, ModuleRuntime* modules,
                             ValidationOptions options)
    : domain_(domain), problem_(problem), options_(options), eval_(domain, problem, modules) {}

std::string PlanValidator::check_step_header(const PlanStep& step, const LiftedState& s,
                                             double previous_start, double previous_end,
                                             StepTimes& times, SourceLocation& culprit) {
  const Action& a = domain_.actions[step.action];
  const double tol = options_.time_tolerance;
  times.start = step.has_start ? step.start : previous_end;
  if (times.start < previous_start - tol) {
    return "starts at " + number(times.start) + ", before the previous step (" +
           number(previous_start) + "); steps must be listed in time order";
  }
  if (times.start < previous_end - tol) {
    return "starts at " + number(times.start) + " but the previous step ends at " +
           number(previous_end) + ": plans have sequential semantics (no two actions overlap)";
  }
  for (std::size_t i = 0; i < step.args.size(); ++i) {
    const TypedName& p = a.params[i];
    if (!eval_.object_has_type(step.args[i], p.types)) {
      culprit = p.where;
      std::string want;
      for (int t : p.types) want += (want.empty() ? "" : " or ") + domain_.types[t].name;
      return "argument " + std::to_string(i + 1) + " (" + p.name + ") must be of type " + want +
             ", but '" + problem_.objects[step.args[i]].name + "' is not";
    }
  }
  if (!a.durative) {
    times.duration = step.has_duration ? step.duration : kPlainActionDuration;
    return "";
  }
  // Durations from expressions (possibly cost modules) in the state the action starts in.
  Bindings b(a.num_slots, -1);
  std::copy(step.args.begin(), step.args.end(), b.begin());
  bool have_exact = false;
  double exact = 0.0;
  double lower = 0.0;
  double upper = HUGE_VAL;
  for (const DurationConstraint& d : a.duration) {
    Explanation why;
    const double v = eval_.value(d.value, s, b, 0.0, &why);
    if (std::isnan(v)) {
      culprit = why.where.line ? why.where : d.where;
      return "the duration is undefined: " + why.reason;
    }
    if (d.op == CompareOp::Equal) {
      have_exact = true;
      exact = v;
    } else if (d.op == CompareOp::GreaterEq) {
      lower = std::max(lower, v);
    } else {
      upper = std::min(upper, v);
    }
  }
  if (step.has_duration) {
    times.duration = step.duration;
  } else if (have_exact) {
    times.duration = exact;
  } else {
    times.duration = lower;
  }
  const double slack = tol * std::max(1.0, std::fabs(times.duration));
  if (have_exact && std::fabs(times.duration - exact) > slack) {
    culprit = a.duration.front().where;
    return "duration " + number(times.duration) +
           " in the plan, but the action's :duration gives " + number(exact);
  }
  if (times.duration < lower - slack || times.duration > upper + slack) {
    culprit = a.duration.front().where;
    return "duration " + number(times.duration) + " violates the action's :duration bounds [" +
           number(lower) + ", " + (std::isinf(upper) ? std::string("inf") : number(upper)) + "]";
  }
  return "";
}

bool PlanValidator::check_conditions(const Action& action, TimeSpec when, const LiftedState& s,
                                     Bindings& b, double duration, ValidationResult& r) {
  for (const TimedCondition& c : action.conditions) {
    if (c.when != when) continue;
    Explanation why;
    if (!eval_.holds(c.condition, s, b, duration, &why)) {
      r.reason = std::string(phase_name(when)) + ": " + why.reason;
      r.culprit_where = why.where;
      return false;
    }
  }
  return true;
}

bool PlanValidator::apply_effects(const Action& action, TimeSpec when, LiftedState& s,
                                  const LiftedState& start_state, Bindings& b, double duration,
                                  ValidationResult& r) {
  EffectBatch batch;
  for (const TimedEffect& e : action.effects) {
    if (e.when == when) eval_.collect(e.effect, s, start_state, b, duration, batch);
  }
  if (batch.failed) {
    r.reason = std::string(effect_phase_name(when)) + ": " + batch.why.reason;
    r.culprit_where = batch.why.where;
    return false;
  }
  LiftedEvaluator::apply(batch, s);
  return true;
}

ValidationResult PlanValidator::validate(const Plan& plan) {
  ValidationResult r;
  LiftedState state = LiftedState::initial(problem_);
  double previous_start = 0.0;
  double previous_end = 0.0;
  auto finish = [&](ValidationResult& res) -> ValidationResult& {
    for (std::string& w : eval_.take_warnings()) res.warnings.push_back(std::move(w));
    res.final_state = state;
    return res;
  };
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const PlanStep& step = plan.steps[i];
    const Action& a = domain_.actions[step.action];
    auto fail = [&]() -> ValidationResult {
      r.valid = false;
      r.failed_step = static_cast<int>(i);
      r.step_where = step.where;
      return std::move(finish(r));
    };
    StepTimes times;
    SourceLocation culprit;
    const std::string header =
        check_step_header(step, state, previous_start, previous_end, times, culprit);
    if (!header.empty()) {
      r.reason = header;
      r.culprit_where = culprit;
      return fail();
    }
    Bindings b(a.num_slots, -1);
    std::copy(step.args.begin(), step.args.end(), b.begin());
    const double d = times.duration;
    if (!a.durative) {
      const LiftedState before = state;
      if (!check_conditions(a, TimeSpec::None, state, b, d, r)) return fail();
      if (!apply_effects(a, TimeSpec::None, state, before, b, d, r)) return fail();
    } else {
      const LiftedState start_state = state;
      if (!check_conditions(a, TimeSpec::AtStart, state, b, d, r)) return fail();
      if (!apply_effects(a, TimeSpec::AtStart, state, start_state, b, d, r)) return fail();
      if (!check_conditions(a, TimeSpec::OverAll, state, b, d, r)) return fail();
      if (!check_conditions(a, TimeSpec::AtEnd, state, b, d, r)) return fail();
      if (!apply_effects(a, TimeSpec::AtEnd, state, start_state, b, d, r)) return fail();
    }
    r.starts.push_back(times.start);
    r.durations.push_back(d);
    ++r.steps_applied;
    previous_start = times.start;
    previous_end = times.start + d;
    r.makespan = std::max(r.makespan, previous_end);
  }
  Bindings goal_bindings(problem_.goal_num_slots, -1);
  Explanation why;
  if (!eval_.holds(problem_.goal, state, goal_bindings, 0.0, &why)) {
    r.valid = false;
    r.reason = "the goal is not reached: " + why.reason;
    r.culprit_where = why.where;
    r.step_where = problem_.goal.where;
    return std::move(finish(r));
  }
  r.valid = true;
  if (problem_.metric.direction != Metric::Direction::None) {
    Bindings none;
    Explanation metric_why;
    r.metric = eval_.value(problem_.metric.expr, state, none, 0.0, &metric_why, r.makespan);
    r.has_metric = !std::isnan(r.metric);
    if (!r.has_metric) r.warnings.push_back("the :metric is undefined: " + metric_why.reason);
  }
  return std::move(finish(r));
}

}  // namespace attache::symbolic
