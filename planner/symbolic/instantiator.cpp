#include "planner/symbolic/instantiator.h"

#include <algorithm>
#include <functional>

#include "core/error.h"
#include "planner/symbolic/numeric_eval.h"

namespace attache::symbolic {

namespace {

// A precondition or effect condition whose DNF has more disjuncts than this is rejected with a
// clear message instead of exhausting memory (none of the benchmark domains comes close).
constexpr std::size_t kMaxDisjuncts = 100000;

inline int resolve(const Term& t, const std::vector<int>& binding) {
  return t.kind == Term::Kind::Object ? t.object : binding[t.slot];
}

GNode make(GNode::Kind k) {
  GNode n;
  n.kind = k;
  return n;
}

/// And/Or with constant folding and flattening.
GNode combine(GNode::Kind kind, std::vector<GNode> parts) {
  const GNode::Kind absorbing = kind == GNode::Kind::And ? GNode::Kind::False : GNode::Kind::True;
  const GNode::Kind neutral = kind == GNode::Kind::And ? GNode::Kind::True : GNode::Kind::False;
  GNode out = make(kind);
  for (GNode& p : parts) {
    if (p.kind == absorbing) return make(absorbing);
    if (p.kind == neutral) continue;
    if (p.kind == kind) {
      for (GNode& c : p.children) out.children.push_back(std::move(c));
    } else {
      out.children.push_back(std::move(p));
    }
  }
  if (out.children.empty()) return make(neutral);
  if (out.children.size() == 1) return std::move(out.children[0]);
  return out;
}

CompareOp negate_op(CompareOp op) {
  switch (op) {
    case CompareOp::Less:
      return CompareOp::GreaterEq;
    case CompareOp::LessEq:
      return CompareOp::Greater;
    case CompareOp::GreaterEq:
      return CompareOp::Less;
    case CompareOp::Greater:
      return CompareOp::LessEq;
    case CompareOp::Equal:
      return CompareOp::Equal;  // handled separately (becomes a disjunction)
  }
  return op;
}

void for_each_binding(GroundingContext& ctx, const std::vector<TypedName>& vars,
                      const std::vector<int>& slots, std::vector<int>& binding, std::size_t i,
                      const std::function<void()>& body) {
  if (i == vars.size()) {
    body();
    return;
  }
  for (int o : ctx.objects_of(vars[i].types)) {
    ctx.interrupt.poll();
    binding[slots[i]] = o;
    for_each_binding(ctx, vars, slots, binding, i + 1, body);
  }
}

}  // namespace

bool normalize_conjunction(Conjunction& c) {
  std::sort(c.begin(), c.end());
  c.erase(std::unique(c.begin(), c.end()), c.end());
  for (std::size_t i = 1; i < c.size(); ++i) {
    const GLiteral& a = c[i - 1];
    const GLiteral& b = c[i];
    if (a.kind == b.kind && a.index == b.index && a.late == b.late && a.positive != b.positive) {
      return false;
    }
  }
  return true;
}

Instantiator::Instantiator(GroundingContext& ctx, const std::vector<FactStatus>& status)
    : ctx_(ctx), status_(status) {}

void Instantiator::resolve_args(const std::vector<Term>& terms, const std::vector<int>& binding,
                                std::vector<int>& out) const {
  out.clear();
  for (const Term& t : terms) out.push_back(resolve(t, binding));
}

GNode Instantiator::literal(GLiteral::Kind kind, int index, bool positive, bool late) const {
  GNode n = make(GNode::Kind::Lit);
  n.lit.kind = kind;
  n.lit.index = index;
  n.lit.positive = positive;
  n.lit.late = late;
  return n;
}

GNode Instantiator::condition(const Condition& c, std::vector<int>& binding, bool late) {
  return build(c, binding, false, late);
}

GNode Instantiator::build(const Condition& c, std::vector<int>& binding, bool negated, bool late) {
  using K = Condition::Kind;
  switch (c.kind) {
    case K::True:
      return make(negated ? GNode::Kind::False : GNode::Kind::True);
    case K::And:
    case K::Or: {
      std::vector<GNode> parts;
      parts.reserve(c.children.size());
      const bool is_and = (c.kind == K::And) != negated;
      for (const Condition& ch : c.children) {
        parts.push_back(build(ch, binding, negated, late));
        const GNode::Kind absorbing = is_and ? GNode::Kind::False : GNode::Kind::True;
        if (parts.back().kind == absorbing) return make(absorbing);
      }
      return combine(is_and ? GNode::Kind::And : GNode::Kind::Or, std::move(parts));
    }
    case K::Not:
      return build(c.children[0], binding, !negated, late);
    case K::Imply: {
      // a -> b  ==  !a | b ;  !(a -> b)  ==  a & !b
      std::vector<GNode> parts;
      parts.push_back(build(c.children[0], binding, !negated, late));
      parts.push_back(build(c.children[1], binding, negated, late));
      return combine(negated ? GNode::Kind::And : GNode::Kind::Or, std::move(parts));
    }
    case K::Forall:
    case K::Exists: {
      const bool is_and = (c.kind == K::Forall) != negated;
      const GNode::Kind absorbing = is_and ? GNode::Kind::False : GNode::Kind::True;
      std::vector<GNode> parts;
      bool absorbed = false;
      for_each_binding(ctx_, c.variables, c.var_slots, binding, 0, [&]() {
        if (absorbed) return;
        parts.push_back(build(c.children[0], binding, negated, late));
        if (parts.back().kind == absorbing) absorbed = true;
      });
      if (absorbed) return make(absorbing);
      return combine(is_and ? GNode::Kind::And : GNode::Kind::Or, std::move(parts));
    }
    case K::Atom: {
      resolve_args(c.atom.args, binding, scratch_);
      FactStatus st;
      int f;
      if (!ctx_.fluent_predicate[c.atom.predicate]) {
        st = ctx_.static_true(c.atom.predicate, scratch_.data()) ? FactStatus::True
                                                                 : FactStatus::False;
        f = -1;
      } else {
        f = ctx_.find_fact(c.atom.predicate, scratch_.data());
        st = (f < 0 || f >= static_cast<int>(status_.size())) ? FactStatus::False : status_[f];
      }
      if (st == FactStatus::Fluent) return literal(GLiteral::Kind::Atom, f, !negated, late);
      const bool value = (st == FactStatus::True) != negated;
      return make(value ? GNode::Kind::True : GNode::Kind::False);
    }
    case K::Equals: {
      const bool eq = resolve(c.terms[0], binding) == resolve(c.terms[1], binding);
      return make(eq != negated ? GNode::Kind::True : GNode::Kind::False);
    }
    case K::Compare: {
      NumericExpression lhs = expression(c.exprs[0], binding);
      NumericExpression rhs = expression(c.exprs[1], binding);
      if (lhs.is_constant() && rhs.is_constant()) {
        const bool v = compare(c.op, lhs.constant_value(), rhs.constant_value());
        return make(v != negated ? GNode::Kind::True : GNode::Kind::False);
      }
      if (!negated) {
        return literal(GLiteral::Kind::Numeric, numeric_literal(c.op, lhs, rhs), true, late);
      }
      if (c.op == CompareOp::Equal) {
        std::vector<GNode> parts;
        parts.push_back(literal(GLiteral::Kind::Numeric, numeric_literal(CompareOp::Less, lhs, rhs),
                                true, late));
        parts.push_back(literal(GLiteral::Kind::Numeric,
                                numeric_literal(CompareOp::Greater, lhs, rhs), true, late));
        return combine(GNode::Kind::Or, std::move(parts));
      }
      return literal(GLiteral::Kind::Numeric, numeric_literal(negate_op(c.op), lhs, rhs), true,
                     late);
    }
    case K::Module:
      return literal(GLiteral::Kind::Module, module_call(c.module, binding), !negated, late);
  }
  return make(GNode::Kind::True);
}

int Instantiator::numeric_literal(CompareOp op, NumericExpression lhs, NumericExpression rhs) {
  NumericCondition n;
  n.op = op;
  n.lhs = std::move(lhs);
  n.rhs = std::move(rhs);
  numeric_pool_.push_back(std::move(n));
  return static_cast<int>(numeric_pool_.size()) - 1;
}

int Instantiator::module_call(const ModuleCall& m, const std::vector<int>& binding) {
  std::vector<int> key;
  key.push_back(m.module);
  for (const Term& t : m.args) key.push_back(resolve(t, binding));
  const auto [id, inserted] = module_calls_.intern(key.data(), static_cast<int>(key.size()));
  if (inserted) {
    // Written fluents of effect modules: their arguments are the module's own parameters
    // (slots 0..n-1 of the declaration) or constants.
    const ModuleDecl& decl = ctx_.domain.modules[m.module];
    std::vector<int> call_binding(key.begin() + 1, key.end());
    std::vector<int> written;
    std::vector<int> args;
    for (const FluentTerm& w : decl.written) {
      resolve_args(w.args, call_binding, args);
      written.push_back(ctx_.function_instance(w.function, args.data()));
    }
    written_.push_back(std::move(written));
  }
  return id;
}

std::vector<int> Instantiator::module_call_args(int call) const {
  const int* t = module_calls_.tuple(call);
  return std::vector<int>(t + 1, t + module_calls_.length(call));
}

NumericExpression Instantiator::expression(const NumericExpr& e, const std::vector<int>& binding) {
  NumericExpression out;
  compile(e, binding, out);
  return out;
}

void Instantiator::compile(const NumericExpr& e, const std::vector<int>& binding,
                           NumericExpression& out) {
  using Op = NumericExpression::Op;
  using K = NumericExpr::Kind;
  const std::size_t begin = out.code.size();
  switch (e.kind) {
    case K::Number:
      out.code.push_back({Op::Constant, 0, e.value});
      return;
    case K::Fluent: {
      std::vector<int> args;
      resolve_args(e.fluent.args, binding, args);
      if (!ctx_.fluent_function[e.fluent.function]) {
        const int fi = ctx_.find_function_instance(e.fluent.function, args.data());
        out.code.push_back({Op::Constant, 0, fi < 0 ? 0.0 : ctx_.initial_value(fi)});
      } else {
        out.code.push_back({Op::Fluent, ctx_.function_instance(e.fluent.function, args.data()), 0});
      }
      return;
    }
    case K::Duration:
      out.code.push_back({Op::Duration, 0, 0});
      return;
    case K::TotalTime:
      // Only meaningful in :metric, which the grounder handles itself.
      out.code.push_back({Op::Constant, 0, 0.0});
      return;
    case K::Module:
      out.code.push_back({Op::Module, module_call(e.module, binding), 0});
      return;
    default:
      break;
  }
  Op op = Op::Add;
  switch (e.kind) {
    case K::Add:
      op = Op::Add;
      break;
    case K::Sub:
      op = Op::Sub;
      break;
    case K::Mul:
      op = Op::Mul;
      break;
    case K::Div:
      op = Op::Div;
      break;
    default:
      op = Op::Neg;
      break;
  }
  if (op == Op::Neg || (op == Op::Sub && e.children.size() == 1)) {
    compile(e.children[0], binding, out);
    out.code.push_back({Op::Neg, 0, 0});
  } else {
    for (std::size_t i = 0; i < e.children.size(); ++i) {
      compile(e.children[i], binding, out);
      if (i > 0) out.code.push_back({op, 0, 0});
    }
  }
  // Fold a constant subtree into one instruction.
  bool constant = true;
  for (std::size_t i = begin; i < out.code.size() && constant; ++i) {
    const Op o = out.code[i].op;
    constant = o != Op::Fluent && o != Op::Duration && o != Op::Module;
  }
  if (constant && out.code.size() - begin > 1) {
    NumericExpression sub;
    sub.code.assign(out.code.begin() + begin, out.code.end());
    const double v = evaluate(sub, StateView(), 0.0, nullptr);
    out.code.resize(begin);
    out.code.push_back({Op::Constant, 0, v});
  }
}

Dnf Instantiator::dnf_rec(const GNode& n, std::size_t limit, bool* overflow) {
  switch (n.kind) {
    case GNode::Kind::True:
      return Dnf{Conjunction{}};
    case GNode::Kind::False:
      return Dnf{};
    case GNode::Kind::Lit:
      return Dnf{Conjunction{n.lit}};
    case GNode::Kind::Or: {
      Dnf out;
      for (const GNode& c : n.children) {
        Dnf d = dnf_rec(c, limit, overflow);
        if (*overflow) return {};
        for (Conjunction& conj : d) out.push_back(std::move(conj));
        if (out.size() > limit) {
          *overflow = true;
          return {};
        }
      }
      return out;
    }
    case GNode::Kind::And: {
      Dnf out{Conjunction{}};
      for (const GNode& c : n.children) {
        Dnf d = dnf_rec(c, limit, overflow);
        if (*overflow) return {};
        if (d.empty()) return {};
        if (d.size() == 1) {
          for (Conjunction& conj : out) conj.insert(conj.end(), d[0].begin(), d[0].end());
          continue;
        }
        if (out.size() * d.size() > limit) {
          *overflow = true;
          return {};
        }
        Dnf next;
        next.reserve(out.size() * d.size());
        for (const Conjunction& a : out) {
          for (const Conjunction& b : d) {
            Conjunction conj = a;
            conj.insert(conj.end(), b.begin(), b.end());
            if (normalize_conjunction(conj)) next.push_back(std::move(conj));
          }
        }
        out = std::move(next);
        if (out.empty()) return {};
      }
      return out;
    }
  }
  return {};
}

Dnf Instantiator::dnf(const GNode& n, const SourceLocation& where, const std::string& what) {
  bool overflow = false;
  Dnf d = dnf_rec(n, kMaxDisjuncts, &overflow);
  if (overflow) {
    throw ParseError(where, what + " has more than " + std::to_string(kMaxDisjuncts) +
                                " disjuncts after grounding; simplify the formula");
  }
  Dnf out;
  for (Conjunction& c : d) {
    if (normalize_conjunction(c)) out.push_back(std::move(c));
  }
  // Drop exact duplicate disjuncts (common after quantifier expansion).
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace attache::symbolic
