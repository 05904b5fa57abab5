// GroundTask assembly: numbering of state atoms and fluents, operator construction from the raw
// instantiation, goal and lookup tables (see planner/symbolic/grounder.h).

#include <algorithm>
#include <map>

#include "planner/symbolic/grounder_impl.h"
#include "planner/symbolic/numeric_eval.h"

namespace attache::symbolic::detail {

namespace {

bool is_true(const Dnf& d) {
  return d.size() == 1 && d[0].empty();
}

template <class T>
void sort_unique(std::vector<T>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

}  // namespace

void Grounder::remap(NumericExpression& e) const {
  using Op = NumericExpression::Op;
  bool constant = true;
  for (NumericExpression::Instr& in : e.code) {
    if (in.op == Op::Fluent) {
      const FluentId f =
          in.index < static_cast<int>(fluent_of_fi_.size()) ? fluent_of_fi_[in.index] : -1;
      if (f >= 0) {
        in.index = f;
      } else {
        // Never written by any operator: a constant of the task.
        in.value = ctx_.initial_value(in.index);
        in.op = Op::Constant;
        in.index = 0;
      }
    }
    constant = constant && in.op != Op::Fluent && in.op != Op::Duration && in.op != Op::Module;
  }
  if (constant && e.code.size() > 1) {
    e = NumericExpression::constant(evaluate(e, StateView(), 0.0, nullptr));
  }
}

void Grounder::add_literal(const GLiteral& l, RuntimeCondition& rc) const {
  switch (l.kind) {
    case GLiteral::Kind::Atom:
      (l.positive ? rc.pos : rc.neg).push_back(atom_of_fact_[l.index]);
      break;
    case GLiteral::Kind::Numeric: {
      NumericCondition n = inst_.numeric_pool()[l.index];
      remap(n.lhs);
      remap(n.rhs);
      rc.numeric.push_back(std::move(n));
      break;
    }
    case GLiteral::Kind::Module:
      (l.positive ? rc.modules : rc.modules_neg).push_back(l.index);
      break;
  }
}

void Grounder::build_phase(const std::vector<RawEffect>& raw, Phase& phase) const {
  // Group effects by (condition, evaluation time); one group per distinct condition.
  std::map<std::pair<Dnf, bool>, EffectGroup> groups;
  for (const RawEffect& r : raw) {
    EffectGroup* g;
    if (is_true(r.condition)) {
      g = &phase.unconditional;
    } else {
      g = &groups[{r.condition, r.condition_at_start}];
    }
    switch (r.kind) {
      case RawEffect::Kind::Add:
      case RawEffect::Kind::Del: {
        const AtomId a = atom_of_fact_[r.fact];
        if (a < 0) break;  // static or irrelevant
        (r.kind == RawEffect::Kind::Add ? g->add : g->del).push_back(a);
        break;
      }
      case RawEffect::Kind::Numeric: {
        const FluentId f = fluent_of_fi_[r.numeric.target];
        if (f < 0) break;
        NumericEffect e = r.numeric;
        e.target = f;
        remap(e.value);
        g->numeric.push_back(std::move(e));
        break;
      }
      case RawEffect::Kind::Module:
        g->modules.push_back(r.call);
        break;
    }
  }
  auto clean = [](EffectGroup& g) {
    sort_unique(g.add);
    sort_unique(g.del);
    // Add-after-delete: an atom both added and deleted by the same group ends up true.
    std::vector<AtomId> del;
    std::set_difference(g.del.begin(), g.del.end(), g.add.begin(), g.add.end(),
                        std::back_inserter(del));
    g.del.swap(del);
    return !g.add.empty() || !g.del.empty() || !g.numeric.empty() || !g.modules.empty();
  };
  clean(phase.unconditional);
  for (auto& [key, g] : groups) {
    if (!clean(g)) continue;
    const Dnf& dnf = key.first;
    if (dnf.size() == 1) {
      for (const GLiteral& l : dnf[0]) add_literal(l, g.condition);
      g.condition_at_start = key.second;
      phase.conditional.push_back(std::move(g));
    } else if (g.numeric.empty() && g.modules.empty()) {
      // Propositional effects may fire twice harmlessly: one group per disjunct.
      for (const Conjunction& c : dnf) {
        EffectGroup split;
        split.add = g.add;
        split.del = g.del;
        split.condition_at_start = key.second;
        for (const GLiteral& l : c) add_literal(l, split.condition);
        phase.conditional.push_back(std::move(split));
      }
    } else {
      for (const Conjunction& c : dnf) {
        RuntimeCondition alt;
        for (const GLiteral& l : c) add_literal(l, alt);
        g.alternatives.push_back(std::move(alt));
      }
      g.condition_at_start = key.second;
      phase.conditional.push_back(std::move(g));
    }
  }
}

bool Grounder::build_operator(const RawOperator& raw, GroundOperator& op) {
  const Action& a = domain_.actions[raw.action];
  op.name = "(" + a.name;
  for (int o : raw.args) op.name += " " + problem_.objects[o].name;
  op.name += ")";
  op.schema = raw.action;
  op.args = raw.args;
  op.durative = a.durative;

  // What the start phase does unconditionally / may do, for over-all and at-end atoms.
  std::vector<int> start_add, start_del, start_touch;
  if (op.durative) {
    for (const RawEffect& e : raw.start) {
      if (e.kind != RawEffect::Kind::Add && e.kind != RawEffect::Kind::Del) continue;
      if (is_true(e.condition)) {
        (e.kind == RawEffect::Kind::Add ? start_add : start_del).push_back(e.fact);
      } else {
        start_touch.push_back(e.fact);
      }
    }
  }
  auto has = [](const std::vector<int>& v, int f) {
    return std::find(v.begin(), v.end(), f) != v.end();
  };
  for (const GLiteral& l : raw.pre) {
    const bool late = op.durative && l.late;
    if (l.kind == GLiteral::Kind::Atom) {
      const AtomId atom = atom_of_fact_[l.index];
      if (late) {
        if (has(start_add, l.index)) {
          if (!l.positive) return false;  // deleted by nothing, made true at start: never false
          continue;
        }
        if (has(start_del, l.index)) {
          if (l.positive) return false;
          continue;
        }
        if (has(start_touch, l.index)) {
          (l.positive ? op.end.check.pos : op.end.check.neg).push_back(atom);
          continue;
        }
      }
      (l.positive ? op.pre_pos : op.pre_neg).push_back(atom);
      continue;
    }
    add_literal(l, late ? op.end.check : op.start.check);
  }
  sort_unique(op.pre_pos);
  sort_unique(op.pre_neg);
  std::vector<AtomId> both;
  std::set_intersection(op.pre_pos.begin(), op.pre_pos.end(), op.pre_neg.begin(), op.pre_neg.end(),
                        std::back_inserter(both));
  if (!both.empty()) return false;
  build_phase(raw.start, op.start);
  build_phase(raw.end, op.end);
  if (!op.start.has_effects() && !op.end.has_effects()) return false;
  op.duration = raw.duration;
  remap(op.duration);
  op.cost = raw.cost;
  remap(op.cost);
  auto rc_modules = [](const RuntimeCondition& c) {
    bool m = !c.modules.empty() || !c.modules_neg.empty();
    for (const NumericCondition& n : c.numeric)
      m = m || n.lhs.uses_modules() || n.rhs.uses_modules();
    return m;
  };
  bool uses = op.duration.uses_modules() || op.cost.uses_modules() || rc_modules(op.start.check) ||
              rc_modules(op.end.check);
  for (const Phase* ph : {&op.start, &op.end}) {
    uses = uses || !ph->unconditional.modules.empty();
    for (const EffectGroup& g : ph->conditional) {
      uses = uses || !g.modules.empty() || rc_modules(g.condition);
      for (const RuntimeCondition& alt : g.alternatives) uses = uses || rc_modules(alt);
    }
  }
  op.uses_modules = uses;
  return true;
}

GroundTask Grounder::assemble(GroundingStats* stats) {
  GroundTask task;
  task.domain_name = domain_.name;
  task.problem_name = problem_.name;
  for (const TypedName& o : problem_.objects) task.object_names.push_back(o.name);
  for (const PredicateDecl& p : domain_.predicates) task.predicate_names.push_back(p.name);
  for (const FunctionDecl& f : domain_.functions) task.function_names.push_back(f.name);
  task.cost_kind = metric_.cost_kind();

  // Goal, before relevance: its atoms must stay.
  std::vector<int> goal_binding(std::max(problem_.goal_num_slots, 1), -1);
  const GNode goal_node = inst_.condition(problem_.goal, goal_binding, false);
  const Dnf goal = inst_.dnf(goal_node, problem_.goal.where, "the goal");
  status_.resize(ctx_.num_facts(), FactStatus::False);

  // Relevance: without modules nothing can observe an atom that no condition mentions.
  const bool has_modules = !domain_.modules.empty();
  relevant_.assign(ctx_.num_facts(), has_modules ? 1 : 0);
  if (!has_modules) {
    auto mark = [&](const Conjunction& c) {
      for (const GLiteral& l : c) {
        if (l.kind == GLiteral::Kind::Atom) relevant_[l.index] = 1;
      }
    };
    for (const RawOperator& op : raw_) {
      mark(op.pre);
      for (const auto* phase : {&op.start, &op.end}) {
        for (const RawEffect& e : *phase) {
          for (const Conjunction& c : e.condition) mark(c);
        }
      }
    }
    for (const Conjunction& c : goal) mark(c);
  }

  // State atoms, ordered by (predicate, arguments) so ids and printouts are stable.
  std::vector<int> facts;
  for (int f = 0; f < ctx_.num_facts(); ++f) {
    if (status_[f] == FactStatus::Fluent && relevant_[f]) facts.push_back(f);
  }
  auto fact_less = [&](int a, int b) {
    const int pa = ctx_.fact_predicate(a), pb = ctx_.fact_predicate(b);
    if (pa != pb) return pa < pb;
    return std::lexicographical_compare(ctx_.fact_args(a), ctx_.fact_args(a) + ctx_.fact_arity(a),
                                        ctx_.fact_args(b), ctx_.fact_args(b) + ctx_.fact_arity(b));
  };
  std::sort(facts.begin(), facts.end(), fact_less);
  atom_of_fact_.assign(ctx_.num_facts(), -1);
  for (int f : facts) {
    atom_of_fact_[f] = static_cast<AtomId>(task.atoms.size());
    GroundName n;
    n.symbol = ctx_.fact_predicate(f);
    n.args.assign(ctx_.fact_args(f), ctx_.fact_args(f) + ctx_.fact_arity(f));
    task.atoms.push_back(std::move(n));
    if (ctx_.fact_init[f]) task.init_atoms.push_back(atom_of_fact_[f]);
  }

  // State fluents: written by some operator and not reduced to operator costs.
  std::vector<char> written(ctx_.num_function_instances(), 0);
  for (const RawOperator& op : raw_) {
    for (const auto* phase : {&op.start, &op.end}) {
      for (const RawEffect& e : *phase) {
        if (e.kind == RawEffect::Kind::Numeric) written[e.numeric.target] = 1;
        if (e.kind == RawEffect::Kind::Module) {
          for (int fi : inst_.module_call_written(e.call)) written[fi] = 1;
        }
      }
    }
  }
  written.resize(ctx_.num_function_instances(), 0);
  std::vector<int> fis;
  for (int fi = 0; fi < ctx_.num_function_instances(); ++fi) {
    if (written[fi] && !metric_.removed_from_state(fi)) fis.push_back(fi);
  }
  std::sort(fis.begin(), fis.end(), [&](int a, int b) {
    const int sa = ctx_.function_symbol(a), sb = ctx_.function_symbol(b);
    if (sa != sb) return sa < sb;
    return std::lexicographical_compare(
        ctx_.function_args(a), ctx_.function_args(a) + ctx_.function_arity(a),
        ctx_.function_args(b), ctx_.function_args(b) + ctx_.function_arity(b));
  });
  fluent_of_fi_.assign(ctx_.num_function_instances(), -1);
  for (int fi : fis) {
    fluent_of_fi_[fi] = static_cast<FluentId>(task.fluents.size());
    GroundName n;
    n.symbol = ctx_.function_symbol(fi);
    n.args.assign(ctx_.function_args(fi), ctx_.function_args(fi) + ctx_.function_arity(fi));
    task.fluents.push_back(std::move(n));
    task.init_values.push_back(ctx_.initial_value(fi));
  }

  int pruned = pruned_;
  for (const RawOperator& raw : raw_) {
    ctx_.interrupt.poll();
    GroundOperator op;
    if (!build_operator(raw, op)) {
      ++pruned;
      continue;
    }
    task.has_durative = task.has_durative || op.durative;
    task.has_modules = task.has_modules || op.uses_modules;
    task.constant_costs = task.constant_costs && op.cost.is_constant();
    task.operators.push_back(std::move(op));
  }

  // Goal: a conjunction directly; a disjunction through an artificial atom.
  if (goal.size() == 1) {
    RuntimeCondition g;
    for (const GLiteral& l : goal[0]) add_literal(l, g);
    task.goal_pos = g.pos;
    task.goal_neg = g.neg;
    sort_unique(task.goal_pos);
    sort_unique(task.goal_neg);
    g.pos.clear();
    g.neg.clear();
    task.goal_check = std::move(g);
    task.has_modules = task.has_modules || !task.goal_check.modules.empty() ||
                       !task.goal_check.modules_neg.empty();
  } else {
    const AtomId reached = static_cast<AtomId>(task.atoms.size());
    task.predicate_names.push_back("attache-goal-reached");
    GroundName n;
    n.symbol = static_cast<int>(task.predicate_names.size()) - 1;
    task.atoms.push_back(n);
    task.goal_pos = {reached};
    // No disjunct (a goal that is false after grounding): no operator reaches the atom.
    for (const Conjunction& c : goal) {
      GroundOperator op;
      op.name = "(attache-reach-goal)";
      op.artificial = true;
      for (const GLiteral& l : c) {
        if (l.kind == GLiteral::Kind::Atom) {
          (l.positive ? op.pre_pos : op.pre_neg).push_back(atom_of_fact_[l.index]);
        } else {
          add_literal(l, op.start.check);
        }
      }
      sort_unique(op.pre_pos);
      sort_unique(op.pre_neg);
      op.start.unconditional.add.push_back(reached);
      op.cost = NumericExpression::constant(0.0);
      op.uses_modules = !op.start.check.modules.empty() || !op.start.check.modules_neg.empty();
      task.operators.push_back(std::move(op));
    }
  }

  // Module calls.
  for (int c = 0; c < inst_.num_module_calls(); ++c) {
    GroundModuleCall call;
    call.module = inst_.module_of_call(c);
    call.args = inst_.module_call_args(c);
    for (int fi : inst_.module_call_written(c)) {
      call.written.push_back(fi < static_cast<int>(fluent_of_fi_.size()) ? fluent_of_fi_[fi] : -1);
    }
    task.module_calls.push_back(std::move(call));
  }

  // Lookup tables for module callbacks.
  int static_atoms = 0;
  for (int f = 0; f < ctx_.num_facts(); ++f) {
    GroundName n;
    n.symbol = ctx_.fact_predicate(f);
    n.args.assign(ctx_.fact_args(f), ctx_.fact_args(f) + ctx_.fact_arity(f));
    FactInfo info;
    if (!ctx_.fluent_predicate[n.symbol]
            ? ctx_.fact_init[f]
            : f < int(status_.size()) && status_[f] == FactStatus::True) {
      info.kind = FactInfo::Kind::StaticTrue;
      ++static_atoms;
    } else if (atom_of_fact_[f] >= 0) {
      info.kind = FactInfo::Kind::State;
      info.atom = atom_of_fact_[f];
    } else {
      continue;
    }
    task.facts.emplace(std::move(n), info);
  }
  for (int fi = 0; fi < ctx_.num_function_instances(); ++fi) {
    GroundName n;
    n.symbol = ctx_.function_symbol(fi);
    n.args.assign(ctx_.function_args(fi), ctx_.function_args(fi) + ctx_.function_arity(fi));
    FluentInfo info;
    if (fluent_of_fi_[fi] >= 0) {
      info.kind = FluentInfo::Kind::State;
      info.fluent = fluent_of_fi_[fi];
    } else {
      info.value = ctx_.initial_value(fi);
    }
    task.functions.emplace(std::move(n), info);
  }

  if (stats != nullptr) {
    stats->schemas = static_cast<int>(domain_.actions.size());
    stats->reachable_atoms = 0;
    for (int f = 0; f < ctx_.num_facts(); ++f) stats->reachable_atoms += ctx_.fact_reached[f];
    stats->static_atoms = static_atoms;
    stats->candidate_actions = static_cast<int>(candidate_order_.size());
    stats->pruned_actions = pruned;
    stats->operators = task.num_operators();
    stats->state_fluents = task.num_fluents();
    stats->module_calls = static_cast<int>(task.module_calls.size());
  }
  return task;
}

}  // namespace attache::symbolic::detail
