#include "planner/symbolic/grounder.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <map>
#include <numeric>

#include "core/error.h"
#include "planner/symbolic/grounder_impl.h"
#include "planner/symbolic/numeric_eval.h"

namespace attache::symbolic::detail {

namespace {

// Instantiation is repeated while facts turn out static; this bound is never reached in practice
// (each pass can only shrink the set of fluent facts) but keeps the loop obviously finite.
constexpr int kMaxStatusPasses = 8;

Dnf and_dnf(const Dnf& a, const Dnf& b) {
  Dnf out;
  for (const Conjunction& x : a) {
    for (const Conjunction& y : b) {
      Conjunction c = x;
      c.insert(c.end(), y.begin(), y.end());
      if (normalize_conjunction(c)) out.push_back(std::move(c));
    }
  }
  return out;
}

}  // namespace

Grounder::Grounder(const Domain& d, const Problem& p, std::vector<Warning>& warnings,
                   const GroundingLimits& limits)
    : domain_(d),
      problem_(p),
      warnings_(warnings),
      ctx_(d, p),
      inst_(ctx_, status_),
      metric_(ctx_, warnings) {
  ctx_.interrupt = GroundingInterrupt(limits);
}

GroundTask Grounder::run(GroundingStats* stats) {
  reach_ = std::make_unique<RelaxedReachability>(ctx_);
  reach_->run();
  metric_.analyse(problem_.metric);
  // Initial classification: reachable fluent facts are variables, everything else is false
  // (static facts are looked up directly by the instantiator).
  status_.assign(ctx_.num_facts(), FactStatus::False);
  for (int f = 0; f < ctx_.num_facts(); ++f) {
    if (ctx_.fluent_predicate[ctx_.fact_predicate(f)] && ctx_.fact_reached[f]) {
      status_[f] = FactStatus::Fluent;
    }
  }
  // Deterministic, readable operator order: by action, then argument objects.
  const TupleInterner& cands = reach_->candidates();
  for (int c = 0; c < cands.size(); ++c) {
    if (reach_->valid(c)) candidate_order_.push_back(c);
  }
  std::sort(candidate_order_.begin(), candidate_order_.end(), [&](int a, int b) {
    return std::lexicographical_compare(cands.tuple(a), cands.tuple(a) + cands.length(a),
                                        cands.tuple(b), cands.tuple(b) + cands.length(b));
  });
  for (int pass = 0; pass < kMaxStatusPasses; ++pass) {
    instantiate_all();
    if (!update_status()) break;
  }
  return assemble(stats);
}

void Grounder::instantiate_all() {
  raw_.clear();
  pruned_ = 0;
  const TupleInterner& cands = reach_->candidates();
  for (int c : candidate_order_) {
    ctx_.interrupt.poll();
    instantiate(c, cands.tuple(c), cands.length(c));
  }
}

NumericExpression Grounder::duration(const Action& a, std::vector<int>& binding) {
  const DurationConstraint* chosen = nullptr;
  // Sequential semantics need one value: the exact one, else the smallest allowed, else the
  // largest allowed (documented in docs/pddl.md).
  for (const DurationConstraint& c : a.duration) {
    if (c.op == CompareOp::Equal) chosen = &c;
  }
  for (const DurationConstraint& c : a.duration) {
    if (chosen == nullptr && (c.op == CompareOp::GreaterEq || c.op == CompareOp::Greater)) {
      chosen = &c;
    }
  }
  for (const DurationConstraint& c : a.duration) {
    if (chosen == nullptr) chosen = &c;
  }
  if (chosen == nullptr) return NumericExpression::constant(0.0);
  return inst_.expression(chosen->value, binding);
}

void Grounder::instantiate(int candidate, const int* key, int len) {
  const Action& a = domain_.actions[key[0]];
  std::vector<int> binding(key + 1, key + len);
  binding.resize(std::max<int>(a.num_slots, len - 1), -1);

  std::vector<GNode> parts;
  for (const TimedCondition& tc : a.conditions) {
    const bool late = tc.when == TimeSpec::OverAll || tc.when == TimeSpec::AtEnd;
    parts.push_back(inst_.condition(tc.condition, binding, late));
    if (parts.back().kind == GNode::Kind::False) {
      ++pruned_;
      return;
    }
  }
  GNode pre;
  pre.kind = GNode::Kind::And;
  pre.children = std::move(parts);
  const Dnf disjuncts = inst_.dnf(pre, a.where, "the precondition of action '" + a.name + "'");
  if (disjuncts.empty()) {
    ++pruned_;
    return;
  }

  RawOperator base;
  base.candidate = candidate;
  base.action = key[0];
  base.args.assign(key + 1, key + len);
  const Dnf unconditional{Conjunction{}};
  for (const TimedEffect& te : a.effects) {
    const bool end_phase = a.durative && te.when == TimeSpec::AtEnd;
    effects(te.effect, binding, unconditional, false, end_phase, end_phase ? base.end : base.start);
  }
  if (a.durative) base.duration = duration(a, binding);

  // Costs: metric increments leave the effects (when nothing reads them) and become the cost.
  std::vector<std::pair<double, const NumericExpression*>> cost_terms;
  for (auto* phase : {&base.start, &base.end}) {
    for (RawEffect& e : *phase) {
      if (e.kind != RawEffect::Kind::Numeric) continue;
      const double coef = metric_.coefficient(e.numeric.target);
      if (coef != 0.0) {
        const double sign = e.numeric.op == NumericEffectOp::Decrease ? -1.0 : 1.0;
        cost_terms.emplace_back(sign * coef, &e.numeric.value);
      }
    }
  }
  base.cost = metric_.operator_cost(cost_terms, a.durative, base.duration);
  for (auto* phase : {&base.start, &base.end}) {
    phase->erase(std::remove_if(phase->begin(), phase->end(),
                                [&](const RawEffect& e) {
                                  return e.kind == RawEffect::Kind::Numeric &&
                                         metric_.removed_from_state(e.numeric.target);
                                }),
                 phase->end());
  }
  if (base.start.empty() && base.end.empty()) {
    ++pruned_;  // no effect at all: applying it can never help
    return;
  }
  for (std::size_t i = 0; i < disjuncts.size(); ++i) {
    if (i + 1 == disjuncts.size()) {
      base.pre = disjuncts[i];
      raw_.push_back(std::move(base));
    } else {
      RawOperator copy = base;
      copy.pre = disjuncts[i];
      raw_.push_back(std::move(copy));
    }
  }
}

void Grounder::effects(const Effect& e, std::vector<int>& binding, const Dnf& condition,
                       bool condition_at_start, bool end_phase, std::vector<RawEffect>& out) {
  using K = Effect::Kind;
  switch (e.kind) {
    case K::And:
      for (const Effect& c : e.children) {
        effects(c, binding, condition, condition_at_start, end_phase, out);
      }
      return;
    case K::Forall: {
      std::function<void(std::size_t)> rec = [&](std::size_t i) {
        if (i == e.variables.size()) {
          effects(e.children[0], binding, condition, condition_at_start, end_phase, out);
          return;
        }
        for (int o : ctx_.objects_of(e.variables[i].types)) {
          ctx_.interrupt.poll();
          binding[e.var_slots[i]] = o;
          rec(i + 1);
        }
      };
      rec(0);
      return;
    }
    case K::When: {
      const GNode c = inst_.condition(e.condition, binding, false);
      if (c.kind == GNode::Kind::False) return;
      const Dnf d = inst_.dnf(c, e.where, "an effect condition");
      const Dnf combined = and_dnf(condition, d);
      if (combined.empty()) return;
      const bool at_start =
          condition_at_start || (end_phase && e.condition_time == TimeSpec::AtStart);
      effects(e.children[0], binding, combined, at_start, end_phase, out);
      return;
    }
    case K::Add:
    case K::Delete: {
      std::vector<int> args;
      inst_.resolve_args(e.atom.args, binding, args);
      RawEffect r;
      r.kind = e.kind == K::Add ? RawEffect::Kind::Add : RawEffect::Kind::Del;
      r.condition = condition;
      r.condition_at_start = condition_at_start;
      r.fact = ctx_.fact(e.atom.predicate, args.data());
      if (r.fact >= static_cast<int>(status_.size())) status_.resize(r.fact + 1, FactStatus::False);
      out.push_back(std::move(r));
      return;
    }
    case K::Assign:
    case K::Increase:
    case K::Decrease:
    case K::ScaleUp:
    case K::ScaleDown: {
      std::vector<int> args;
      inst_.resolve_args(e.fluent.args, binding, args);
      RawEffect r;
      r.kind = RawEffect::Kind::Numeric;
      r.condition = condition;
      r.condition_at_start = condition_at_start;
      r.numeric.target = ctx_.function_instance(e.fluent.function, args.data());
      static const NumericEffectOp ops[] = {NumericEffectOp::Assign, NumericEffectOp::Increase,
                                            NumericEffectOp::Decrease, NumericEffectOp::ScaleUp,
                                            NumericEffectOp::ScaleDown};
      r.numeric.op = ops[static_cast<int>(e.kind) - static_cast<int>(K::Assign)];
      r.numeric.value = inst_.expression(e.value, binding);
      out.push_back(std::move(r));
      return;
    }
    case K::Module: {
      RawEffect r;
      r.kind = RawEffect::Kind::Module;
      r.condition = condition;
      r.condition_at_start = condition_at_start;
      r.call = inst_.module_call(e.module, binding);
      out.push_back(std::move(r));
      return;
    }
  }
}

bool Grounder::update_status() {
  std::vector<char> added(ctx_.num_facts(), 0), deleted(ctx_.num_facts(), 0);
  std::vector<int> end_adds;
  for (const RawOperator& op : raw_) {
    for (const RawEffect& e : op.start) {
      if (e.kind == RawEffect::Kind::Add) added[e.fact] = 1;
    }
    end_adds.clear();
    for (const RawEffect& e : op.end) {
      if (e.kind == RawEffect::Kind::Add) {
        added[e.fact] = 1;
        if (e.condition.size() == 1 && e.condition[0].empty()) end_adds.push_back(e.fact);
      }
      if (e.kind == RawEffect::Kind::Del) deleted[e.fact] = 1;
    }
    for (const RawEffect& e : op.start) {
      if (e.kind != RawEffect::Kind::Del) continue;
      // Sequential semantics: an atom deleted at start and unconditionally re-added at end (a
      // lock such as transport's (ready-loading ?v)) is unchanged by the action as a whole;
      // only the action's own over-all/at-end conditions, end-effect conditions and late module
      // calls can see it false, so it is a deletion only if one of them could look.
      const bool readded = std::find(end_adds.begin(), end_adds.end(), e.fact) != end_adds.end();
      if (!readded || observes_intermediate(op, e.fact)) deleted[e.fact] = 1;
    }
  }
  status_.resize(ctx_.num_facts(), FactStatus::False);
  bool changed = false;
  for (int f = 0; f < ctx_.num_facts(); ++f) {
    if (status_[f] != FactStatus::Fluent) continue;
    if (ctx_.fact_init[f] && !deleted[f]) {
      status_[f] = FactStatus::True;
      changed = true;
    } else if (!ctx_.fact_init[f] && !added[f]) {
      status_[f] = FactStatus::False;
      changed = true;
    }
  }
  return changed;
}

bool Grounder::observes_intermediate(const RawOperator& op, int fact) const {
  // Modules may read any atom through the callbacks, so any module evaluated late looks.
  auto looks = [&](const GLiteral& l) {
    if (l.kind == GLiteral::Kind::Module) return true;
    if (l.kind == GLiteral::Kind::Atom) return l.index == fact;
    const NumericCondition& n = inst_.numeric_pool()[l.index];
    return n.lhs.uses_modules() || n.rhs.uses_modules();
  };
  for (const GLiteral& l : op.pre) {
    if (l.late && looks(l)) return true;
  }
  for (const RawEffect& e : op.end) {
    if (e.kind == RawEffect::Kind::Module) return true;
    if (e.kind == RawEffect::Kind::Numeric && e.numeric.value.uses_modules()) return true;
    if (e.condition_at_start) continue;
    for (const Conjunction& c : e.condition) {
      for (const GLiteral& l : c) {
        if (looks(l)) return true;
      }
    }
  }
  return false;
}

}  // namespace attache::symbolic::detail

namespace attache::symbolic {

const char* to_string(GroundingStatus s) {
  switch (s) {
    case GroundingStatus::Complete:
      return "complete";
    case GroundingStatus::TimedOut:
      return "timed out";
    case GroundingStatus::Cancelled:
      return "cancelled";
  }
  return "?";
}

GroundingLimits GroundingLimits::from_now(double seconds, const CancellationToken* cancel) {
  GroundingLimits l;
  l.cancel = cancel;
  if (seconds > 0) {
    l.deadline = std::chrono::steady_clock::now() +
                 std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                     std::chrono::duration<double>(seconds));
  }
  return l;
}

GroundingStatus ground(const Domain& domain, const Problem& problem, std::vector<Warning>& warnings,
                       const GroundingLimits& limits, GroundTask& task, GroundingStats* stats) {
  const auto t0 = std::chrono::steady_clock::now();
  GroundingStatus status = GroundingStatus::Complete;
  try {
    // A token set before the call stops it at once, however small the task.
    GroundingInterrupt(limits).check();
    detail::Grounder g(domain, problem, warnings, limits);
    task = g.run(stats);
  } catch (const GroundingStopped& stop) {
    status = stop.status;
    task = GroundTask{};
  }
  if (stats != nullptr) {
    stats->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return status;
}

GroundTask ground(const Domain& domain, const Problem& problem, std::vector<Warning>& warnings,
                  GroundingStats* stats) {
  GroundTask task;
  ground(domain, problem, warnings, GroundingLimits{}, task, stats);  // cannot stop: no limits
  return task;
}

}  // namespace attache::symbolic
