#include "planner/symbolic/operator_applier.h"

#include <cassert>

#include "planner/symbolic/numeric_eval.h"

namespace attache::symbolic {

OperatorApplier::OperatorApplier(const GroundTask& task, const StateLayout& layout,
                                 ModuleOracle* modules)
    : task_(task), layout_(layout), modules_(modules), mid_(&layout) {}

bool OperatorApplier::start_numeric_holds(const GroundOperator& op, const StateView& state) const {
  // Durations are only known after the module/expression is evaluated; conditions that use
  // ?duration are therefore deferred to apply().
  for (const NumericCondition& n : op.start.check.numeric) {
    if (n.lhs.uses_modules() || n.rhs.uses_modules()) continue;
    bool uses_duration = false;
    for (const auto* e : {&n.lhs, &n.rhs}) {
      for (const auto& in : e->code) uses_duration |= in.op == NumericExpression::Op::Duration;
    }
    if (uses_duration) continue;
    if (!compare(n.op, evaluate(n.lhs, state, 0.0, nullptr), evaluate(n.rhs, state, 0.0, nullptr)))
      return false;
  }
  return true;
}

bool OperatorApplier::group_fires(const EffectGroup& g, const StateView& phase_state,
                                  const StateView& start_state, double duration) {
  const StateView& s = g.condition_at_start ? start_state : phase_state;
  auto holds = [&](const RuntimeCondition& c) {
    return atom_conditions_hold(c, s) && numeric_conditions_hold(c, s, duration, modules_) &&
           ((c.modules.empty() && c.modules_neg.empty()) || module_conditions_hold(c, s, modules_));
  };
  if (!holds(g.condition)) return false;
  if (g.alternatives.empty()) return true;
  for (const RuntimeCondition& alt : g.alternatives) {
    if (holds(alt)) return true;
  }
  return false;
}

void OperatorApplier::run_phase(const Phase& phase, const StateView& phase_state,
                                const StateView& start_state, double duration, StateBuffer& out) {
  // PDDL: every condition and right-hand side is evaluated in the state the phase begins in, then
  // deletes are applied before adds.
  firing_.clear();
  firing_.push_back(&phase.unconditional);
  for (const EffectGroup& g : phase.conditional) {
    if (group_fires(g, phase_state, start_state, duration)) firing_.push_back(&g);
  }
  numeric_updates_.clear();
  for (const EffectGroup* g : firing_) {
    for (const NumericEffect& e : g->numeric) {
      numeric_updates_.emplace_back(e.target, evaluate(e.value, phase_state, duration, modules_));
    }
  }
  // Effect modules see the phase's start state and write absolute values.
  std::size_t module_updates_begin = numeric_updates_.size();
  for (const EffectGroup* g : firing_) {
    for (ModuleCallId m : g->modules) {
      const GroundModuleCall& call = task_.module_calls[m];
      written_.assign(call.written.size(), 0.0);
      for (std::size_t i = 0; i < call.written.size(); ++i) {
        if (call.written[i] >= 0) written_[i] = phase_state.value(call.written[i]);
      }
      assert(modules_ != nullptr);
      if (!modules_->apply_effect(m, phase_state, written_)) continue;
      for (std::size_t i = 0; i < call.written.size(); ++i) {
        if (call.written[i] >= 0) numeric_updates_.emplace_back(call.written[i], written_[i]);
      }
    }
  }
  for (const EffectGroup* g : firing_) {
    for (AtomId a : g->del) out.clear_atom(a);
  }
  for (const EffectGroup* g : firing_) {
    for (AtomId a : g->add) out.set_atom(a);
  }
  std::size_t k = 0;
  for (const EffectGroup* g : firing_) {
    for (const NumericEffect& e : g->numeric) {
      const double v = numeric_updates_[k++].second;
      out.set_value(e.target, apply_numeric_op(e.op, out.value(e.target), v));
    }
  }
  for (std::size_t i = module_updates_begin; i < numeric_updates_.size(); ++i) {
    out.set_value(numeric_updates_[i].first, numeric_updates_[i].second);
  }
}

bool OperatorApplier::apply(const GroundOperator& op, const StateView& state, StateBuffer& out,
                            AppliedStep* step) {
  double duration = 0.0;
  if (op.durative) {
    duration = evaluate(op.duration, state, 0.0, modules_);
    // A cost module answering INFINITE_COST (or an undefined value) means "cannot be done".
    if (!(duration < kInfinity) || duration < 0.0) return false;
  }
  const RuntimeCondition& sc = op.start.check;
  if (!atom_conditions_hold(sc, state)) return false;
  if (!numeric_conditions_hold(sc, state, duration, modules_)) return false;
  if ((!sc.modules.empty() || !sc.modules_neg.empty()) &&
      !module_conditions_hold(sc, state, modules_))
    return false;
  const double cost = op.cost.is_constant() ? op.cost.constant_value()
                                            : evaluate(op.cost, state, duration, modules_);
  if (!(cost < kInfinity)) return false;

  out.assign(state.data());
  run_phase(op.start, state, state, duration, out);
  if (op.durative) {
    mid_.assign(out.data());
    const StateView mid = mid_.view();
    const RuntimeCondition& ec = op.end.check;
    if (!atom_conditions_hold(ec, mid) || !numeric_conditions_hold(ec, mid, duration, modules_) ||
        ((!ec.modules.empty() || !ec.modules_neg.empty()) &&
         !module_conditions_hold(ec, mid, modules_))) {
      return false;
    }
    run_phase(op.end, mid, state, duration, out);
  }
  if (step != nullptr) {
    step->duration = duration;
    step->cost = cost;
  }
  return true;
}

}  // namespace attache::symbolic
