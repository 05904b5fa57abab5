#include "planner/symbolic/reachability.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "planner/symbolic/numeric_eval.h"

namespace attache::symbolic {

namespace {

inline int resolve(const Term& t, const std::vector<int>& binding) {
  return t.kind == Term::Kind::Object ? t.object : binding[t.slot];
}

Tri negate(Tri v) {
  if (v == Tri::True) return Tri::False;
  if (v == Tri::False) return Tri::True;
  return Tri::Unknown;
}

/// Calls `body` for every binding of `vars` (slots `slots`); stops when it returns false.
bool for_each_binding(GroundingContext& ctx, const std::vector<TypedName>& vars,
                      const std::vector<int>& slots, std::vector<int>& binding, std::size_t i,
                      const std::function<bool()>& body) {
  if (i == vars.size()) return body();
  for (int o : ctx.objects_of(vars[i].types)) {
    ctx.interrupt.poll();
    binding[slots[i]] = o;
    if (!for_each_binding(ctx, vars, slots, binding, i + 1, body)) return false;
  }
  return true;
}

}  // namespace

bool evaluate_static_number(GroundingContext& ctx, const NumericExpr& e,
                            const std::vector<int>& binding, double* value) {
  switch (e.kind) {
    case NumericExpr::Kind::Number:
      *value = e.value;
      return true;
    case NumericExpr::Kind::Fluent: {
      if (ctx.fluent_function[e.fluent.function]) return false;
      int args[16];
      std::vector<int> big;
      int* a = args;
      if (e.fluent.args.size() > 16) {
        big.resize(e.fluent.args.size());
        a = big.data();
      }
      for (std::size_t i = 0; i < e.fluent.args.size(); ++i)
        a[i] = resolve(e.fluent.args[i], binding);
      const int fi = ctx.find_function_instance(e.fluent.function, a);
      *value = fi < 0 ? 0.0 : ctx.initial_value(fi);
      return true;
    }
    case NumericExpr::Kind::Duration:
    case NumericExpr::Kind::TotalTime:
    case NumericExpr::Kind::Module:
      return false;
    default:
      break;
  }
  std::vector<double> vals(e.children.size());
  for (std::size_t i = 0; i < e.children.size(); ++i) {
    if (!evaluate_static_number(ctx, e.children[i], binding, &vals[i])) return false;
  }
  switch (e.kind) {
    case NumericExpr::Kind::Add: {
      double s = 0;
      for (double v : vals) s += v;
      *value = s;
      return true;
    }
    case NumericExpr::Kind::Sub:
      *value = vals.size() == 1 ? -vals[0] : vals[0] - vals[1];
      return true;
    case NumericExpr::Kind::Mul: {
      double s = 1;
      for (double v : vals) s *= v;
      *value = s;
      return true;
    }
    case NumericExpr::Kind::Div:
      *value = vals[1] == 0.0 ? std::nan("") : vals[0] / vals[1];
      return true;
    case NumericExpr::Kind::Neg:
      *value = -vals[0];
      return true;
    default:
      return false;
  }
}

Tri evaluate_static(GroundingContext& ctx, const Condition& c, std::vector<int>& binding) {
  switch (c.kind) {
    case Condition::Kind::True:
      return Tri::True;
    case Condition::Kind::And: {
      Tri r = Tri::True;
      for (const Condition& ch : c.children) {
        const Tri v = evaluate_static(ctx, ch, binding);
        if (v == Tri::False) return Tri::False;
        if (v == Tri::Unknown) r = Tri::Unknown;
      }
      return r;
    }
    case Condition::Kind::Or: {
      Tri r = Tri::False;
      for (const Condition& ch : c.children) {
        const Tri v = evaluate_static(ctx, ch, binding);
        if (v == Tri::True) return Tri::True;
        if (v == Tri::Unknown) r = Tri::Unknown;
      }
      return r;
    }
    case Condition::Kind::Not:
      return negate(evaluate_static(ctx, c.children[0], binding));
    case Condition::Kind::Imply: {
      const Tri a = negate(evaluate_static(ctx, c.children[0], binding));
      if (a == Tri::True) return Tri::True;
      const Tri b = evaluate_static(ctx, c.children[1], binding);
      if (b == Tri::True) return Tri::True;
      return (a == Tri::False && b == Tri::False) ? Tri::False : Tri::Unknown;
    }
    case Condition::Kind::Forall:
    case Condition::Kind::Exists: {
      const bool all = c.kind == Condition::Kind::Forall;
      Tri r = all ? Tri::True : Tri::False;
      for_each_binding(ctx, c.variables, c.var_slots, binding, 0, [&]() {
        const Tri v = evaluate_static(ctx, c.children[0], binding);
        if (v == (all ? Tri::False : Tri::True)) {
          r = v;
          return false;
        }
        if (v == Tri::Unknown) r = Tri::Unknown;
        return true;
      });
      return r;
    }
    case Condition::Kind::Atom: {
      if (ctx.fluent_predicate[c.atom.predicate]) return Tri::Unknown;
      int args[16];
      std::vector<int> big;
      int* a = args;
      if (c.atom.args.size() > 16) {
        big.resize(c.atom.args.size());
        a = big.data();
      }
      for (std::size_t i = 0; i < c.atom.args.size(); ++i) a[i] = resolve(c.atom.args[i], binding);
      return ctx.static_true(c.atom.predicate, a) ? Tri::True : Tri::False;
    }
    case Condition::Kind::Equals:
      return resolve(c.terms[0], binding) == resolve(c.terms[1], binding) ? Tri::True : Tri::False;
    case Condition::Kind::Compare: {
      double a, b;
      if (evaluate_static_number(ctx, c.exprs[0], binding, &a) &&
          evaluate_static_number(ctx, c.exprs[1], binding, &b)) {
        return compare(c.op, a, b) ? Tri::True : Tri::False;
      }
      return Tri::Unknown;
    }
    case Condition::Kind::Module:
      return Tri::Unknown;
  }
  return Tri::Unknown;
}

RelaxedReachability::RelaxedReachability(GroundingContext& ctx) : ctx_(ctx) {
  const Domain& d = ctx.domain;
  tuples_.resize(d.predicates.size());
  triggers_.resize(d.predicates.size());
  for (std::size_t p = 0; p < d.predicates.size(); ++p) {
    Tuples& t = tuples_[p];
    t.arity = static_cast<int>(d.predicates[p].params.size());
    t.by_pos.assign(t.arity, std::vector<std::vector<int>>(ctx.num_objects));
  }
  for (std::size_t a = 0; a < d.actions.size(); ++a) build_rule(static_cast<int>(a));
}

namespace {

void collect_start_add_predicates(const Effect& e, std::vector<char>& out) {
  if (e.kind == Effect::Kind::Add) out[e.atom.predicate] = 1;
  for (const Effect& c : e.children) collect_start_add_predicates(c, out);
}

}  // namespace

void RelaxedReachability::build_rule(int action) {
  const Action& a = ctx_.domain.actions[action];
  Rule r;
  r.action = action;
  r.num_params = static_cast<int>(a.params.size());
  for (const TypedName& p : a.params) {
    r.param_mask.push_back(&ctx_.object_mask(p.types));
    r.param_domain.push_back(&ctx_.objects_of(p.types));
  }
  std::vector<char> start_adds(ctx_.domain.predicates.size(), 0);
  for (const TimedEffect& te : a.effects) {
    if (te.when == TimeSpec::AtStart) collect_start_add_predicates(te.effect, start_adds);
  }
  auto params_only = [&](const std::vector<Term>& args) {
    for (const Term& t : args) {
      if (t.kind == Term::Kind::Variable && t.slot >= r.num_params) return false;
    }
    return true;
  };
  std::function<void(const Condition&, bool)> collect = [&](const Condition& c, bool late) {
    switch (c.kind) {
      case Condition::Kind::And:
        for (const Condition& ch : c.children) collect(ch, late);
        break;
      case Condition::Kind::Atom:
        // An over-all/at-end atom may be provided by the action's own start effects.
        if (late && start_adds[c.atom.predicate]) break;
        if (!params_only(c.atom.args)) break;
        r.body.push_back({c.atom.predicate, c.atom.args, !ctx_.fluent_predicate[c.atom.predicate]});
        break;
      case Condition::Kind::Equals:
        if (params_only(c.terms)) r.equal.emplace_back(c.terms[0], c.terms[1]);
        break;
      case Condition::Kind::Not:
        if (c.children[0].kind == Condition::Kind::Equals && params_only(c.children[0].terms)) {
          r.not_equal.emplace_back(c.children[0].terms[0], c.children[0].terms[1]);
        }
        break;
      default:
        break;  // handled three-valued when the candidate is emitted
    }
  };
  for (const TimedCondition& tc : a.conditions) {
    collect(tc.condition, tc.when == TimeSpec::OverAll || tc.when == TimeSpec::AtEnd);
  }
  // Deduplicate identical patterns (e.g. the same atom at start and over all).
  std::vector<Pattern> unique;
  for (Pattern& p : r.body) {
    bool dup = false;
    for (const Pattern& q : unique) {
      if (q.predicate != p.predicate) continue;
      bool same = true;
      for (std::size_t i = 0; i < p.args.size(); ++i) {
        const Term& x = p.args[i];
        const Term& y = q.args[i];
        same = same && x.kind == y.kind &&
               (x.kind == Term::Kind::Object ? x.object == y.object : x.slot == y.slot);
      }
      dup = dup || same;
    }
    if (!dup) unique.push_back(std::move(p));
  }
  r.body = std::move(unique);
  r.full_order = join_order(r, -1);
  for (std::size_t i = 0; i < r.body.size(); ++i) r.order.push_back(join_order(r, int(i)));
  const int index = static_cast<int>(rules_.size());
  for (std::size_t i = 0; i < r.body.size(); ++i) {
    if (!r.body[i].is_static) triggers_[r.body[i].predicate].emplace_back(index, int(i));
  }
  rules_.push_back(std::move(r));
}

std::vector<int> RelaxedReachability::join_order(const Rule& r, int trigger) const {
  std::vector<char> bound(r.num_params, 0);
  std::vector<char> used(r.body.size(), 0);
  auto bind_vars = [&](const Pattern& p) {
    for (const Term& t : p.args) {
      if (t.kind == Term::Kind::Variable) bound[t.slot] = 1;
    }
  };
  if (trigger >= 0) {
    used[trigger] = 1;
    bind_vars(r.body[trigger]);
  }
  std::vector<int> order;
  for (std::size_t step = 0; step < r.body.size(); ++step) {
    int best = -1;
    long best_score = 0;
    for (std::size_t i = 0; i < r.body.size(); ++i) {
      if (used[i]) continue;
      const Pattern& p = r.body[i];
      int nb = 0;
      int nfree = 0;
      for (const Term& t : p.args) {
        if (t.kind == Term::Kind::Object || bound[t.slot]) {
          ++nb;
        } else {
          ++nfree;
        }
      }
      // Fully bound tests first (pure look-ups), then patterns with bound arguments (index
      // look-ups), static before fluent, fewer free variables first.
      const long score =
          (nfree == 0 ? 1000000L : 0L) + nb * 1000L + (p.is_static ? 100L : 0L) - nfree;
      if (best < 0 || score > best_score) {
        best = static_cast<int>(i);
        best_score = score;
      }
    }
    if (best < 0) break;
    used[best] = 1;
    bind_vars(r.body[best]);
    order.push_back(best);
  }
  return order;
}

void RelaxedReachability::add_tuple(int predicate, const int* args) {
  Tuples& t = tuples_[predicate];
  const int index = t.arity == 0 ? static_cast<int>(t.flat.size()) : t.count();
  if (t.arity == 0) {
    t.flat.push_back(0);  // a marker: zero-ary predicates have one possible tuple
  } else {
    t.flat.insert(t.flat.end(), args, args + t.arity);
  }
  for (int pos = 0; pos < t.arity; ++pos) t.by_pos[pos][args[pos]].push_back(index);
}

bool RelaxedReachability::bind_pattern(const Rule& r, const Pattern& p, const int* tuple,
                                       std::vector<int>& binding, std::vector<int>& newly_bound) {
  for (std::size_t i = 0; i < p.args.size(); ++i) {
    const Term& t = p.args[i];
    const int o = tuple[i];
    if (t.kind == Term::Kind::Object) {
      if (t.object != o) return false;
    } else if (binding[t.slot] >= 0) {
      if (binding[t.slot] != o) return false;
    } else {
      if (!(*r.param_mask[t.slot])[o]) return false;
      binding[t.slot] = o;
      newly_bound.push_back(t.slot);
    }
  }
  return true;
}

void RelaxedReachability::join(const Rule& r, const std::vector<int>& order, std::size_t depth,
                               std::vector<int>& binding) {
  if (depth == order.size()) {
    enumerate_free(r, 0, binding);
    return;
  }
  const Pattern& p = r.body[order[depth]];
  const Tuples& t = tuples_[p.predicate];
  const int n = t.arity == 0 ? static_cast<int>(t.flat.size()) : t.count();
  if (n == 0) return;
  if (t.arity == 0) {
    join(r, order, depth + 1, binding);
    return;
  }
  const std::vector<int>* list = nullptr;
  for (std::size_t i = 0; i < p.args.size() && list == nullptr; ++i) {
    const Term& a = p.args[i];
    const int o = a.kind == Term::Kind::Object ? a.object : binding[a.slot];
    if (o >= 0) list = &t.by_pos[i][o];
  }
  std::vector<int> newly;
  auto try_tuple = [&](int idx) {
    ctx_.interrupt.poll();
    newly.clear();
    if (bind_pattern(r, p, &t.flat[std::size_t(idx) * t.arity], binding, newly)) {
      join(r, order, depth + 1, binding);
    }
    for (int s : newly) binding[s] = -1;
  };
  if (list != nullptr) {
    // Copy the size: the list does not grow during a join, but be explicit about the bound.
    const std::size_t m = list->size();
    for (std::size_t k = 0; k < m; ++k) try_tuple((*list)[k]);
  } else {
    for (int idx = 0; idx < n; ++idx) try_tuple(idx);
  }
}

void RelaxedReachability::enumerate_free(const Rule& r, int param, std::vector<int>& binding) {
  while (param < r.num_params && binding[param] >= 0) ++param;
  if (param == r.num_params) {
    emit(r, binding);
    return;
  }
  for (int o : *r.param_domain[param]) {
    ctx_.interrupt.poll();
    binding[param] = o;
    enumerate_free(r, param + 1, binding);
  }
  binding[param] = -1;
}

void RelaxedReachability::emit(const Rule& r, std::vector<int>& binding) {
  for (const auto& [x, y] : r.equal) {
    if (resolve(x, binding) != resolve(y, binding)) return;
  }
  for (const auto& [x, y] : r.not_equal) {
    if (resolve(x, binding) == resolve(y, binding)) return;
  }
  key_.assign(1, r.action);
  key_.insert(key_.end(), binding.begin(), binding.begin() + r.num_params);
  const auto [id, inserted] = candidates_.intern(key_.data(), static_cast<int>(key_.size()));
  if (!inserted) return;
  const Action& a = ctx_.domain.actions[r.action];
  // Quantifier slots are scratch for the evaluation; work on a copy sized to the action.
  std::vector<int> full(binding.begin(), binding.begin() + r.num_params);
  full.resize(std::max(a.num_slots, r.num_params), -1);
  bool ok = true;
  for (const TimedCondition& tc : a.conditions) {
    if (evaluate_static(ctx_, tc.condition, full) == Tri::False) {
      ok = false;
      break;
    }
  }
  candidate_valid_.push_back(ok ? 1 : 0);
  if (!ok) return;
  for (const TimedEffect& te : a.effects) relaxed_adds(te.effect, full);
}

void RelaxedReachability::relaxed_adds(const Effect& e, std::vector<int>& binding) {
  switch (e.kind) {
    case Effect::Kind::And:
      for (const Effect& c : e.children) relaxed_adds(c, binding);
      break;
    case Effect::Kind::Forall:
      for_each_binding(ctx_, e.variables, e.var_slots, binding, 0, [&]() {
        relaxed_adds(e.children[0], binding);
        return true;
      });
      break;
    case Effect::Kind::When:
      if (evaluate_static(ctx_, e.condition, binding) != Tri::False) {
        relaxed_adds(e.children[0], binding);
      }
      break;
    case Effect::Kind::Add: {
      args_.clear();
      for (const Term& t : e.atom.args) args_.push_back(resolve(t, binding));
      const int f = ctx_.fact(e.atom.predicate, args_.data());
      if (!ctx_.fact_reached[f]) {
        ctx_.fact_reached[f] = 1;
        queue_.push_back(f);
      }
      break;
    }
    default:
      break;
  }
}

void RelaxedReachability::run() {
  const Domain& d = ctx_.domain;
  // Static predicates are fully known; fluent ones start from the initial state.
  const int initial_facts = ctx_.num_facts();
  for (int f = 0; f < initial_facts; ++f) {
    if (!ctx_.fact_init[f]) continue;
    const int p = ctx_.fact_predicate(f);
    if (ctx_.fluent_predicate[p]) {
      if (!ctx_.fact_reached[f]) {
        ctx_.fact_reached[f] = 1;
        queue_.push_back(f);
      }
    } else {
      add_tuple(p, ctx_.fact_args(f));
    }
  }
  std::vector<int> binding;
  for (const Rule& r : rules_) {
    bool has_fluent = false;
    for (const Pattern& p : r.body) has_fluent = has_fluent || !p.is_static;
    if (has_fluent) continue;
    binding.assign(std::max(d.actions[r.action].num_slots, r.num_params), -1);
    join(r, r.full_order, 0, binding);
  }
  while (queue_head_ < queue_.size()) {
    ctx_.interrupt.poll();
    const int f = queue_[queue_head_++];
    const int p = ctx_.fact_predicate(f);
    // Copy the arguments: interning during the joins may reallocate the fact pool.
    std::vector<int> args(ctx_.fact_args(f), ctx_.fact_args(f) + ctx_.fact_arity(f));
    add_tuple(p, args.data());
    for (const auto& [ri, pos] : triggers_[p]) {
      const Rule& r = rules_[ri];
      binding.assign(std::max(d.actions[r.action].num_slots, r.num_params), -1);
      std::vector<int> newly;
      if (!bind_pattern(r, r.body[pos], args.data(), binding, newly)) continue;
      join(r, r.order[pos], 0, binding);
    }
  }
}

}  // namespace attache::symbolic
