#include "planner/symbolic/lifted_evaluator.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace attache::symbolic {

namespace {

constexpr double kUndefined = std::numeric_limits<double>::quiet_NaN();

std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

void explain(Explanation* why, std::string reason, const SourceLocation& where) {
  if (why) *why = Explanation{std::move(reason), where};
}

}  // namespace

LiftedEvaluator::LiftedEvaluator(const Domain& domain, const Problem& problem,
                                 ModuleRuntime* modules)
    : domain_(domain), problem_(problem), modules_(modules) {}

std::vector<int> LiftedEvaluator::ground(const std::vector<Term>& args, const Bindings& b) const {
  std::vector<int> out;
  out.reserve(args.size());
  for (const Term& t : args) out.push_back(t.kind == Term::Kind::Variable ? b[t.slot] : t.object);
  return out;
}

bool LiftedEvaluator::object_has_type(int object, const std::vector<int>& types) const {
  for (int have : problem_.objects[object].types) {
    for (int want : types) {
      if (domain_.is_subtype(have, want)) return true;
    }
  }
  return false;
}

const std::vector<int>& LiftedEvaluator::objects_of(const std::vector<int>& types) {
  auto it = objects_by_types_.find(types);
  if (it != objects_by_types_.end()) return it->second;
  std::vector<int> out;
  for (std::size_t o = 0; o < problem_.objects.size(); ++o) {
    if (object_has_type(static_cast<int>(o), types)) out.push_back(static_cast<int>(o));
  }
  return objects_by_types_.emplace(types, std::move(out)).first->second;
}

std::string LiftedEvaluator::atom_string(int predicate, const std::vector<int>& args) const {
  std::string s = "(" + domain_.predicates[predicate].name;
  for (int o : args) s += " " + problem_.objects[o].name;
  return s + ")";
}

std::string LiftedEvaluator::fluent_string(int function, const std::vector<int>& args) const {
  std::string s = "(" + domain_.functions[function].name;
  for (int o : args) s += " " + problem_.objects[o].name;
  return s + ")";
}

std::string LiftedEvaluator::module_string(int module, const std::vector<int>& args) const {
  std::string s = "[" + domain_.modules[module].name;
  for (int o : args) s += " " + problem_.objects[o].name;
  return s + "]";
}

std::vector<std::string> LiftedEvaluator::take_warnings() {
  std::vector<std::string> out;
  out.swap(warnings_);
  return out;
}

double LiftedEvaluator::module_value(const ModuleCall& call, const LiftedState& s,
                                     const Bindings& b, Explanation* why) {
  const std::vector<int> args = ground(call.args, b);
  const ModuleDecl& decl = domain_.modules[call.module];
  CheckResult r = modules_->check(call.module, args, s);
  if (r.status != ModuleCallStatus::Ok) {
    warnings_.push_back(r.error);
    explain(why, module_string(call.module, args) + " failed: " + r.error, call.where);
    return kUndefined;
  }
  if (!r.holds()) {
    explain(why,
            module_string(call.module, args) + " does not hold (" + decl.function + "@" +
                decl.library + " returned INFINITE_COST)",
            call.where);
    return kUndefined;
  }
  return r.cost;
}

double LiftedEvaluator::value(const NumericExpr& e, const LiftedState& s, const Bindings& b,
                              double duration, Explanation* why, double total_time) {
  using K = NumericExpr::Kind;
  switch (e.kind) {
    case K::Number:
      return e.value;
    case K::Fluent:
      return s.value(e.fluent.function, ground(e.fluent.args, b));
    case K::Duration:
      return duration;
    case K::TotalTime:
      return total_time;
    case K::Module:
      return module_value(e.module, s, b, why);
    case K::Neg:
      return -value(e.children[0], s, b, duration, why, total_time);
    case K::Add:
    case K::Sub:
    case K::Mul:
    case K::Div:
      break;
  }
  double acc = value(e.children[0], s, b, duration, why, total_time);
  for (std::size_t i = 1; i < e.children.size(); ++i) {
    const double v = value(e.children[i], s, b, duration, why, total_time);
    if (std::isnan(acc) || std::isnan(v)) return kUndefined;
    if (e.kind == K::Add) {
      acc += v;
    } else if (e.kind == K::Sub) {
      acc -= v;
    } else if (e.kind == K::Mul) {
      acc *= v;
    } else if (v == 0.0) {
      explain(why, "division by zero", e.children[i].where);
      return kUndefined;
    } else {
      acc /= v;
    }
  }
  if (e.kind == K::Sub && e.children.size() == 1) acc = -acc;
  return acc;
}

bool LiftedEvaluator::quantified(const Condition& c, std::size_t var, const LiftedState& s,
                                 Bindings& b, double duration, Explanation* why) {
  const bool forall = c.kind == Condition::Kind::Forall;
  if (var == c.variables.size())
    return holds(c.children[0], s, b, duration, forall ? why : nullptr);
  const int slot = c.var_slots[var];
  for (int o : objects_of(c.variables[var].types)) {
    b[slot] = o;
    const bool r = quantified(c, var + 1, s, b, duration, why);
    if (forall && !r) {
      if (why)
        why->reason = c.variables[var].name + " = " + problem_.objects[o].name + ": " + why->reason;
      b[slot] = -1;
      return false;
    }
    if (!forall && r) {
      b[slot] = -1;
      return true;
    }
  }
  b[slot] = -1;
  return forall;
}

bool LiftedEvaluator::holds(const Condition& c, const LiftedState& s, Bindings& b, double duration,
                            Explanation* why) {
  using K = Condition::Kind;
  switch (c.kind) {
    case K::True:
      return true;
    case K::And:
      for (const Condition& child : c.children) {
        if (!holds(child, s, b, duration, why)) return false;
      }
      return true;
    case K::Or:
      for (const Condition& child : c.children) {
        if (holds(child, s, b, duration, nullptr)) return true;
      }
      explain(why, "none of the alternatives of (or ...) holds", c.where);
      return false;
    case K::Not:
      if (!holds(c.children[0], s, b, duration, nullptr)) return true;
      if (c.children[0].kind == K::Atom) {
        const Atom& a = c.children[0].atom;
        explain(why, atom_string(a.predicate, ground(a.args, b)) + " is true but must be false",
                c.where);
      } else if (c.children[0].kind == K::Equals) {
        const std::vector<int> args = ground(c.children[0].terms, b);
        explain(why,
                "(= " + problem_.objects[args[0]].name + " " + problem_.objects[args[1]].name +
                    ") is true but must be false",
                c.where);
      } else {
        explain(why, "a negated condition holds", c.where);
      }
      return false;
    case K::Imply:
      if (!holds(c.children[0], s, b, duration, nullptr)) return true;
      return holds(c.children[1], s, b, duration, why);
    case K::Exists:
      if (quantified(c, 0, s, b, duration, why)) return true;
      explain(why, "no binding of the (exists ...) variables makes it true", c.where);
      return false;
    case K::Forall:
      return quantified(c, 0, s, b, duration, why);
    case K::Atom: {
      const std::vector<int> args = ground(c.atom.args, b);
      if (s.holds(c.atom.predicate, args)) return true;
      explain(why, atom_string(c.atom.predicate, args) + " is false", c.where);
      return false;
    }
    case K::Equals: {
      const std::vector<int> args = ground(c.terms, b);
      if (args[0] == args[1]) return true;
      explain(why,
              "(= " + problem_.objects[args[0]].name + " " + problem_.objects[args[1]].name +
                  ") is false",
              c.where);
      return false;
    }
    case K::Compare: {
      Explanation inner;
      const double l = value(c.exprs[0], s, b, duration, &inner);
      const double r = value(c.exprs[1], s, b, duration, &inner);
      if (std::isnan(l) || std::isnan(r)) {
        explain(why, "comparison is undefined: " + inner.reason, inner.where);
        return false;
      }
      if (compare(c.op, l, r)) return true;
      explain(why,
              std::string("numeric condition (") + to_string(c.op) + " " + number(l) + " " +
                  number(r) + ") is false",
              c.where);
      return false;
    }
    case K::Module:
      return !std::isnan(module_value(c.module, s, b, why));
  }
  return false;
}

void LiftedEvaluator::collect_forall(const Effect& e, std::size_t var, const LiftedState& s,
                                     const LiftedState& start_state, Bindings& b, double duration,
                                     EffectBatch& out) {
  if (var == e.variables.size()) {
    collect(e.children[0], s, start_state, b, duration, out);
    return;
  }
  const int slot = e.var_slots[var];
  for (int o : objects_of(e.variables[var].types)) {
    b[slot] = o;
    collect_forall(e, var + 1, s, start_state, b, duration, out);
  }
  b[slot] = -1;
}

void LiftedEvaluator::collect(const Effect& e, const LiftedState& s, const LiftedState& start_state,
                              Bindings& b, double duration, EffectBatch& out) {
  using K = Effect::Kind;
  switch (e.kind) {
    case K::And:
      for (const Effect& child : e.children) collect(child, s, start_state, b, duration, out);
      return;
    case K::Add:
      out.add.emplace_back(e.atom.predicate, ground(e.atom.args, b));
      return;
    case K::Delete:
      out.del.emplace_back(e.atom.predicate, ground(e.atom.args, b));
      return;
    case K::Forall:
      collect_forall(e, 0, s, start_state, b, duration, out);
      return;
    case K::When: {
      const LiftedState& cs = e.condition_time == TimeSpec::AtStart ? start_state : s;
      if (holds(e.condition, cs, b, duration, nullptr)) {
        collect(e.children[0], s, start_state, b, duration, out);
      }
      return;
    }
    case K::Assign:
    case K::Increase:
    case K::Decrease:
    case K::ScaleUp:
    case K::ScaleDown: {
      Explanation why;
      const double v = value(e.value, s, b, duration, &why);
      const std::vector<int> target = ground(e.fluent.args, b);
      if (std::isnan(v)) {
        if (!out.failed) {
          out.failed = true;
          out.why = Explanation{"the new value of " + fluent_string(e.fluent.function, target) +
                                    " is undefined: " + why.reason,
                                why.where.line ? why.where : e.where};
        }
        return;
      }
      if (e.kind == K::ScaleDown && v == 0.0 && !out.failed) {
        out.failed = true;
        out.why = Explanation{
            "(scale-down " + fluent_string(e.fluent.function, target) + " 0) divides by zero",
            e.where};
        return;
      }
      out.numeric.push_back(EffectBatch::Update{GroundKey(e.fluent.function, target), e.kind, v});
      return;
    }
    case K::Module: {
      const std::vector<int> args = ground(e.module.args, b);
      const auto targets = modules_->written_fluents(e.module.module, args);
      std::vector<double> written;
      for (const auto& [f, a] : targets) written.push_back(s.value(f, a));
      EffectResult r = modules_->apply_effect(e.module.module, args, s, written);
      if (r.status != ModuleCallStatus::Ok) {
        warnings_.push_back(r.error + " (effect ignored)");
        return;
      }
      if (!r.apply) return;
      for (std::size_t i = 0; i < targets.size(); ++i) {
        out.numeric.push_back(EffectBatch::Update{GroundKey(targets[i].first, targets[i].second),
                                                  K::Assign, written[i]});
      }
      return;
    }
  }
}

void LiftedEvaluator::apply(const EffectBatch& batch, LiftedState& s) {
  for (const GroundKey& a : batch.del) s.remove(a.first, a.second);
  for (const GroundKey& a : batch.add) s.add(a.first, a.second);
  for (const EffectBatch::Update& u : batch.numeric) {
    const double old = s.value(u.target.first, u.target.second);
    double v = u.value;
    switch (u.op) {
      case Effect::Kind::Increase:
        v = old + u.value;
        break;
      case Effect::Kind::Decrease:
        v = old - u.value;
        break;
      case Effect::Kind::ScaleUp:
        v = old * u.value;
        break;
      case Effect::Kind::ScaleDown:
        v = u.value == 0.0 ? kUndefined : old / u.value;
        break;
      default:
        break;
    }
    s.set_value(u.target.first, u.target.second, v);
  }
}

}  // namespace attache::symbolic
