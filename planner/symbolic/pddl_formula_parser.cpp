#include "planner/symbolic/pddl_formula_parser.h"

#include <cctype>
#include <cstdlib>

namespace attache::symbolic::detail {

namespace {

bool is_variable_name(const std::string& s) {
  return !s.empty() && s[0] == '?';
}

bool is_time_word(const SExpr& e) {
  return e.is("start") || e.is("end");
}

/// Unwraps an And with one child; keeps the tree small for consumers.
Condition simplify(Condition c) {
  if (c.kind == Condition::Kind::And && c.children.size() == 1) return std::move(c.children[0]);
  return c;
}

Effect simplify(Effect e) {
  if (e.kind == Effect::Kind::And && e.children.size() == 1) return std::move(e.children[0]);
  return e;
}

std::string article(const std::string& word) {
  const char c = word.empty() ? 'x' : static_cast<char>(std::tolower(word[0]));
  const bool vowel = c == 'a' || c == 'e' || c == 'i' || c == 'o' || c == 'u';
  return (vowel ? "an " : "a ") + word;
}

}  // namespace

// ---- helpers --------------------------------------------------------------------------------

void expect_list_size(const SExpr& e, std::size_t n, const std::string& form) {
  if (!e.is_list() || e.children.size() != n) {
    throw ParseError(e.where, "expected " + form + ", found " + e.describe());
  }
}

const std::string& expect_symbol(const SExpr& e, const std::string& what) {
  if (!e.is_symbol()) throw ParseError(e.where, "expected " + what + ", found " + e.describe());
  return e.lower;
}

int Scope::push(const TypedName& v) {
  vars_.push_back(Var{v.name, v.types, next_slot_});
  return next_slot_++;
}

void Scope::pop(std::size_t n) {
  vars_.resize(vars_.size() - n);
}

const Scope::Var* Scope::find(const std::string& name) const {
  for (auto it = vars_.rbegin(); it != vars_.rend(); ++it) {
    if (it->name == name) return &*it;
  }
  return nullptr;
}

std::string Scope::names() const {
  std::string out;
  for (const Var& v : vars_) {
    if (!out.empty()) out += ", ";
    out += v.name;
  }
  return out;
}

FormulaParser::FormulaParser(const Domain& domain, const Problem* problem,
                             std::vector<Warning>& warnings)
    : domain_(domain), problem_(problem), warnings_(warnings) {}

bool FormulaParser::is_number(const SExpr& e, double* value) {
  if (!e.is_symbol() || e.text.empty()) return false;
  const std::string& s = e.text;
  std::size_t i = (s[0] == '-' || s[0] == '+') ? 1 : 0;
  // Reject "inf", "nan", "-" and hex that strtod would accept: PDDL numbers are decimal.
  if (i >= s.size() || !(std::isdigit(static_cast<unsigned char>(s[i])) || s[i] == '.')) {
    return false;
  }
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size()) return false;
  if (value) *value = v;
  return true;
}

std::string FormulaParser::type_phrase(const std::vector<int>& types) const {
  if (types.size() == 1) return article(domain_.types[types[0]].name);
  std::string out = "(either";
  for (int t : types) out += " " + domain_.types[t].name;
  return out + ")";
}

const std::vector<int>& FormulaParser::object_types(int object) const {
  return problem_ ? problem_->objects[object].types : domain_.constants[object].types;
}

int FormulaParser::find_object(const std::string& name) const {
  return problem_ ? problem_->find_object(name) : domain_.find_constant(name);
}

// ---- typed lists ----------------------------------------------------------------------------

std::vector<int> FormulaParser::type_ref(const SExpr& e, bool undeclared_type_is_object) {
  std::vector<const SExpr*> names;
  if (e.is_symbol()) {
    names.push_back(&e);
  } else if (e.is_form("either") && e.children.size() >= 2) {
    for (std::size_t i = 1; i < e.children.size(); ++i) {
      expect_symbol(e.children[i], "a type name inside (either ...)");
      names.push_back(&e.children[i]);
    }
  } else {
    throw ParseError(e.where, "expected a type name or (either type...), found " + e.describe());
  }
  std::vector<int> types;
  for (const SExpr* n : names) {
    int t = domain_.find_type(n->lower);
    if (t < 0) {
      if (!undeclared_type_is_object) {
        throw ParseError(n->where, "undefined type '" + n->text + "' (declare it in :types)");
      }
      warnings_.push_back({n->where, "type '" + n->text +
                                         "' is not declared; treating it as 'object' "
                                         "(TFD/M accepts this)"});
      t = kObjectType;
    }
    types.push_back(t);
  }
  return types;
}

std::vector<TypedName> FormulaParser::typed_list(const std::vector<SExpr>& items, std::size_t begin,
                                                 std::size_t end, bool variables,
                                                 bool undeclared_type_is_object,
                                                 bool allow_repeats) {
  std::vector<TypedName> out;
  std::size_t pending = 0;  // names at the end of `out` still waiting for their type
  for (std::size_t i = begin; i < end; ++i) {
    const SExpr& item = items[i];
    if (item.is("-")) {
      if (i + 1 >= end) throw ParseError(item.where, "expected a type after '-'");
      if (pending == 0) throw ParseError(item.where, "'-' must follow the names it types");
      const std::vector<int> types = type_ref(items[++i], undeclared_type_is_object);
      for (std::size_t k = out.size() - pending; k < out.size(); ++k) out[k].types = types;
      pending = 0;
      continue;
    }
    const std::string what = variables ? "a variable (?name)" : "a name";
    if (!item.is_symbol())
      throw ParseError(item.where, "expected " + what + ", found " + item.describe());
    if (variables != is_variable_name(item.lower)) {
      throw ParseError(item.where, "expected " + what + ", found '" + item.text + "'");
    }
    for (const TypedName& prev : out) {
      if (prev.name == item.lower && !allow_repeats) {
        throw ParseError(item.where, "'" + item.text +
                                         "' is declared twice in this list (first at " +
                                         prev.where.str() + ")");
      }
    }
    out.push_back(TypedName{item.lower, {kObjectType}, item.where});
    ++pending;
  }
  return out;
}

// ---- terms ----------------------------------------------------------------------------------

Term FormulaParser::term(const SExpr& e, const Scope& scope) {
  if (!e.is_symbol()) {
    throw ParseError(e.where, "expected a variable or object name, found " + e.describe() +
                                  " (nested function terms are not supported)");
  }
  Term t;
  t.name = e.lower;
  t.where = e.where;
  if (is_variable_name(e.lower)) {
    const Scope::Var* v = scope.find(e.lower);
    if (!v) {
      const std::string visible = scope.names();
      throw ParseError(e.where, "undefined variable " + e.text +
                                    (visible.empty() ? std::string(" (no variables are in scope)")
                                                     : " (in scope: " + visible + ")"));
    }
    t.kind = Term::Kind::Variable;
    t.slot = v->slot;
    return t;
  }
  t.kind = Term::Kind::Object;
  t.object = find_object(e.lower);
  if (t.object < 0) {
    throw ParseError(e.where,
                     problem_ ? "undefined object '" + e.text + "'"
                              : "undefined constant '" + e.text + "' (declare it in :constants)");
  }
  return t;
}

void FormulaParser::check_arguments(const std::vector<Term>& args,
                                    const std::vector<TypedName>& params, const std::string& what,
                                    const SourceLocation& call_site, const Scope& scope) {
  if (args.size() != params.size()) {
    throw ParseError(call_site, what + " takes " + std::to_string(params.size()) + " argument" +
                                    (params.size() == 1 ? "" : "s") + ", got " +
                                    std::to_string(args.size()));
  }
  for (std::size_t i = 0; i < args.size(); ++i) {
    const Term& a = args[i];
    const std::vector<int>& want = params[i].types;
    bool ok = false;
    if (a.kind == Term::Kind::Variable) {
      // A variable whose type overlaps the parameter's is fine: the atom is simply false for
      // bindings outside it (what Fast Downward and TFD/M do). Disjoint types are a mistake.
      const std::vector<int>& have = scope.find(a.name)->types;
      for (int h : have) {
        for (int w : want) ok = ok || domain_.is_subtype(h, w) || domain_.is_subtype(w, h);
      }
      if (!ok) {
        throw ParseError(a.where, "argument " + std::to_string(i + 1) + " of " + what +
                                      " must be " + type_phrase(want) + ", but " + a.name + " is " +
                                      type_phrase(have));
      }
    } else {
      const std::vector<int>& have = object_types(a.object);
      for (int h : have) {
        for (int w : want) ok = ok || domain_.is_subtype(h, w);
      }
      if (!ok) {
        throw ParseError(a.where, "argument " + std::to_string(i + 1) + " of " + what +
                                      " must be " + type_phrase(want) + ", but '" + a.name +
                                      "' is " + type_phrase(have));
      }
    }
  }
}

Atom FormulaParser::atom(const SExpr& e, const Scope& scope) {
  if (!e.is_list() || e.children.empty() || !e.children[0].is_symbol()) {
    throw ParseError(e.where, "expected an atom (predicate args...), found " + e.describe());
  }
  const SExpr& head = e.children[0];
  Atom a;
  a.where = e.where;
  a.predicate = domain_.find_predicate(head.lower);
  if (a.predicate < 0) {
    if (domain_.find_function(head.lower) >= 0) {
      throw ParseError(head.where, "'" + head.text +
                                       "' is a numeric function, not a predicate (compare it, "
                                       "e.g. (> (" +
                                       head.text + " ...) 0))");
    }
    if (domain_.find_module(head.lower) >= 0) {
      throw ParseError(
          head.where,
          "'" + head.text + "' is a module; call it in square brackets: [" + head.text + " ...]");
    }
    throw ParseError(head.where, "undefined predicate '" + head.text + "'");
  }
  for (std::size_t i = 1; i < e.children.size(); ++i) a.args.push_back(term(e.children[i], scope));
  check_arguments(a.args, domain_.predicates[a.predicate].params, "predicate '" + head.lower + "'",
                  head.where, scope);
  return a;
}

FluentTerm FormulaParser::fluent_term(const SExpr& e, const Scope& scope) {
  if (!e.is_list() || e.children.empty() || !e.children[0].is_symbol()) {
    throw ParseError(e.where,
                     "expected a numeric fluent (function args...), found " + e.describe());
  }
  const SExpr& head = e.children[0];
  FluentTerm f;
  f.where = e.where;
  f.function = domain_.find_function(head.lower);
  if (f.function < 0) {
    if (domain_.find_predicate(head.lower) >= 0) {
      throw ParseError(head.where, "'" + head.text + "' is a predicate, not a numeric function");
    }
    throw ParseError(head.where,
                     "undefined function '" + head.text + "' (declare it in :functions)");
  }
  for (std::size_t i = 1; i < e.children.size(); ++i) f.args.push_back(term(e.children[i], scope));
  check_arguments(f.args, domain_.functions[f.function].params, "function '" + head.lower + "'",
                  head.where, scope);
  return f;
}

bool FormulaParser::is_module_form(const SExpr& e) const {
  return e.is_bracket() || (e.is_list() && e.children.size() == 1 && e.children[0].is_bracket());
}

const SExpr& FormulaParser::module_bracket(const SExpr& e) const {
  return e.is_bracket() ? e : e.children[0];
}

ModuleCall FormulaParser::module_call(const SExpr& e, const Scope& scope,
                                      const std::vector<ModuleKind>& allowed, const char* role) {
  const SExpr& b = module_bracket(e);
  if (b.children.empty() || !b.children[0].is_symbol()) {
    throw ParseError(b.where, "expected a module name after '['");
  }
  const SExpr& head = b.children[0];
  ModuleCall call;
  call.where = b.where;
  call.module = domain_.find_module(head.lower);
  if (call.module < 0) {
    throw ParseError(head.where, "undefined module '" + head.text + "' (declare it in :modules)");
  }
  const ModuleDecl& decl = domain_.modules[call.module];
  bool kind_ok = false;
  for (ModuleKind k : allowed) kind_ok = kind_ok || k == decl.kind;
  if (!kind_ok) {
    std::string want;
    for (ModuleKind k : allowed) want += (want.empty() ? "" : " or ") + std::string(to_string(k));
    throw ParseError(head.where, "module '" + head.text + "' is declared as " +
                                     to_string(decl.kind) + " at " + decl.where.str() + "; " +
                                     role + " needs a " + want + " module");
  }
  for (std::size_t i = 1; i < b.children.size(); ++i)
    call.args.push_back(term(b.children[i], scope));
  check_arguments(call.args, decl.params, "module '" + head.lower + "'", head.where, scope);
  return call;
}

void FormulaParser::bind_variables(const SExpr& list, Scope& scope, std::vector<TypedName>& vars,
                                   std::vector<int>& slots) {
  if (!list.is_list()) {
    throw ParseError(list.where,
                     "expected a variable list (?x - type ...), found " + list.describe());
  }
  vars = typed_list(list.children, 0, list.children.size(), /*variables=*/true);
  for (const TypedName& v : vars) slots.push_back(scope.push(v));
}

// ---- conditions -----------------------------------------------------------------------------

TimeSpec FormulaParser::time_spec_of(const SExpr& e) {
  if (!e.is_list() || e.children.size() != 3) return TimeSpec::None;
  const SExpr& a = e.children[0];
  const SExpr& b = e.children[1];
  if (a.is("at") && is_time_word(b) && !e.children[2].is_symbol()) {
    return b.is("start") ? TimeSpec::AtStart : TimeSpec::AtEnd;
  }
  if (a.is("over") && b.is("all")) return TimeSpec::OverAll;
  return TimeSpec::None;
}

Condition FormulaParser::condition(const SExpr& e, Scope& scope, const FormulaContext& ctx) {
  Condition c;
  c.where = e.where;
  if (e.is_symbol()) {
    throw ParseError(e.where, "expected a condition in parentheses, found " + e.describe());
  }
  if (is_module_form(e)) {
    c.kind = Condition::Kind::Module;
    c.module =
        module_call(e, scope, {ModuleKind::ConditionChecker, ModuleKind::Cost}, "a condition");
    return c;
  }
  if (e.children.empty()) return c;  // () = true
  const SExpr& head = e.children[0];
  if (!head.is_symbol()) {
    throw ParseError(head.where, "expected a predicate or connective, found " + head.describe());
  }
  if (time_spec_of(e) != TimeSpec::None) {
    throw ParseError(e.where, "time specifier '" + head.text + " " + e.children[1].text +
                                  "' is only allowed at the top of a durative action's "
                                  ":condition or :effect");
  }
  const std::string& h = head.lower;
  const std::size_t n = e.children.size();
  if (h == "and" || h == "or") {
    c.kind = h == "and" ? Condition::Kind::And : Condition::Kind::Or;
    for (std::size_t i = 1; i < n; ++i) c.children.push_back(condition(e.children[i], scope, ctx));
    return c;
  }
  if (h == "not") {
    expect_list_size(e, 2, "(not condition)");
    c.kind = Condition::Kind::Not;
    c.children.push_back(condition(e.children[1], scope, ctx));
    return c;
  }
  if (h == "imply") {
    expect_list_size(e, 3, "(imply condition condition)");
    c.kind = Condition::Kind::Imply;
    c.children.push_back(condition(e.children[1], scope, ctx));
    c.children.push_back(condition(e.children[2], scope, ctx));
    return c;
  }
  if (h == "exists" || h == "forall") {
    expect_list_size(e, 3, "(" + h + " (?x - type ...) condition)");
    c.kind = h == "exists" ? Condition::Kind::Exists : Condition::Kind::Forall;
    bind_variables(e.children[1], scope, c.variables, c.var_slots);
    c.children.push_back(condition(e.children[2], scope, ctx));
    scope.pop(c.variables.size());
    return c;
  }
  if (h == "preference") {
    throw ParseError(head.where, "preferences (PDDL 3) are not supported");
  }
  if (h == "=" || h == "<" || h == "<=" || h == ">" || h == ">=") {
    expect_list_size(e, 3, "(" + h + " a b)");
    const SExpr& l = e.children[1];
    const SExpr& r = e.children[2];
    const bool object_equality = h == "=" && l.is_symbol() && r.is_symbol() && !is_number(l) &&
                                 !is_number(r) &&
                                 !(ctx.durative && (l.is("?duration") || r.is("?duration")));
    if (object_equality) {
      c.kind = Condition::Kind::Equals;
      c.terms.push_back(term(l, scope));
      c.terms.push_back(term(r, scope));
      return c;
    }
    c.kind = Condition::Kind::Compare;
    c.op = h == "="    ? CompareOp::Equal
           : h == "<"  ? CompareOp::Less
           : h == "<=" ? CompareOp::LessEq
           : h == ">"  ? CompareOp::Greater
                       : CompareOp::GreaterEq;
    c.exprs.push_back(expression(l, scope, ctx));
    c.exprs.push_back(expression(r, scope, ctx));
    return c;
  }
  c.kind = Condition::Kind::Atom;
  c.atom = atom(e, scope);
  return c;
}

// ---- effects --------------------------------------------------------------------------------

Effect FormulaParser::effect(const SExpr& e, Scope& scope, const FormulaContext& ctx) {
  Effect f;
  f.where = e.where;
  if (e.is_symbol()) {
    throw ParseError(e.where, "expected an effect in parentheses, found " + e.describe());
  }
  if (is_module_form(e)) {
    f.kind = Effect::Kind::Module;
    f.module = module_call(e, scope, {ModuleKind::Effect}, "an effect");
    return f;
  }
  if (e.children.empty()) return f;  // () = no effect
  const SExpr& head = e.children[0];
  if (!head.is_symbol()) {
    throw ParseError(head.where,
                     "expected a predicate or effect keyword, found " + head.describe());
  }
  if (time_spec_of(e) != TimeSpec::None) {
    throw ParseError(e.where, "time specifier '" + head.text + " " + e.children[1].text +
                                  "' is only allowed at the top of a durative action's "
                                  ":condition or :effect");
  }
  const std::string& h = head.lower;
  if (h == "and") {
    for (std::size_t i = 1; i < e.children.size(); ++i) {
      f.children.push_back(effect(e.children[i], scope, ctx));
    }
    return f;
  }
  if (h == "not") {
    expect_list_size(e, 2, "(not (predicate args...))");
    f.kind = Effect::Kind::Delete;
    f.atom = atom(e.children[1], scope);
    return f;
  }
  if (h == "forall") {
    expect_list_size(e, 3, "(forall (?x - type ...) effect)");
    f.kind = Effect::Kind::Forall;
    bind_variables(e.children[1], scope, f.variables, f.var_slots);
    f.children.push_back(effect(e.children[2], scope, ctx));
    scope.pop(f.variables.size());
    return f;
  }
  if (h == "when") {
    expect_list_size(e, 3, "(when condition effect)");
    f.kind = Effect::Kind::When;
    f.condition = condition(e.children[1], scope, ctx);
    f.children.push_back(effect(e.children[2], scope, ctx));
    return f;
  }
  const std::pair<const char*, Effect::Kind> numeric[] = {{"assign", Effect::Kind::Assign},
                                                          {"increase", Effect::Kind::Increase},
                                                          {"decrease", Effect::Kind::Decrease},
                                                          {"scale-up", Effect::Kind::ScaleUp},
                                                          {"scale-down", Effect::Kind::ScaleDown}};
  for (const auto& [word, kind] : numeric) {
    if (h == word) {
      expect_list_size(e, 3, "(" + h + " (function args...) expression)");
      f.kind = kind;
      f.fluent = fluent_term(e.children[1], scope);
      f.value = expression(e.children[2], scope, ctx);
      return f;
    }
  }
  f.kind = Effect::Kind::Add;
  f.atom = atom(e, scope);
  return f;
}

// ---- numeric expressions --------------------------------------------------------------------

NumericExpr FormulaParser::expression(const SExpr& e, Scope& scope, const FormulaContext& ctx) {
  NumericExpr x;
  x.where = e.where;
  if (e.is_symbol()) {
    if (is_number(e, &x.value)) {
      x.kind = NumericExpr::Kind::Number;
      return x;
    }
    if (e.is("?duration") && ctx.durative && !scope.find("?duration")) {
      x.kind = NumericExpr::Kind::Duration;
      return x;
    }
    if (e.is("#t")) throw ParseError(e.where, "continuous effects (#t) are not supported");
    if (is_variable_name(e.lower)) {
      throw ParseError(e.where, e.text + " is an object variable; expected a numeric expression");
    }
    if (domain_.find_function(e.lower) >= 0) {
      throw ParseError(e.where, "a function is used in parentheses: write (" + e.text + ")");
    }
    throw ParseError(e.where, "expected a number or numeric expression, found " + e.describe());
  }
  if (is_module_form(e)) {
    x.kind = NumericExpr::Kind::Module;
    x.module = module_call(e, scope, {ModuleKind::Cost}, "a numeric expression");
    return x;
  }
  if (e.children.empty()) throw ParseError(e.where, "expected a numeric expression, found ()");
  const SExpr& head = e.children[0];
  const std::size_t n = e.children.size();
  if (head.is("+") || head.is("*") || head.is("-") || head.is("/")) {
    const char op = head.text[0];
    if (op == '-' && n == 2) {
      x.kind = NumericExpr::Kind::Neg;
    } else if ((op == '-' || op == '/') && n != 3) {
      throw ParseError(e.where, std::string("expected (") + op + " a b), found " + e.describe());
    } else if (n < 3) {
      throw ParseError(e.where,
                       std::string("expected (") + op + " a b ...), found " + e.describe());
    } else {
      x.kind = op == '+'   ? NumericExpr::Kind::Add
               : op == '*' ? NumericExpr::Kind::Mul
               : op == '-' ? NumericExpr::Kind::Sub
                           : NumericExpr::Kind::Div;
    }
    for (std::size_t i = 1; i < n; ++i) x.children.push_back(expression(e.children[i], scope, ctx));
    return x;
  }
  if (head.is("total-time") && n == 1 && domain_.find_function("total-time") < 0) {
    if (!ctx.metric) throw ParseError(e.where, "(total-time) is only allowed in :metric");
    x.kind = NumericExpr::Kind::TotalTime;
    return x;
  }
  x.kind = NumericExpr::Kind::Fluent;
  x.fluent = fluent_term(e, scope);
  return x;
}

// ---- durative actions -----------------------------------------------------------------------

namespace {

/// What timed conditions and timed effects share: an empty list, (and ...) and
/// (forall (?x - type ...) body) around the timed parts, the forall's usage text `forall_usage`;
/// `bind(vars, wrapper)` binds a forall's variables, `recurse(child)` walks a part. Returns
/// false for anything else, which the caller parses.
template <class Node, class Bind, class Recurse>
bool timed_structure(const SExpr& e, Scope& scope, std::vector<Node>& wrappers,
                     const char* forall_usage, const Bind& bind, const Recurse& recurse) {
  if (e.is_list() && e.children.empty()) return true;
  if (e.is_form("and")) {
    for (std::size_t i = 1; i < e.children.size(); ++i) recurse(e.children[i]);
    return true;
  }
  if (!e.is_form("forall")) return false;
  expect_list_size(e, 3, forall_usage);
  Node w;
  w.kind = Node::Kind::Forall;
  w.where = e.where;
  bind(e.children[1], w);
  const std::size_t bound = w.variables.size();
  wrappers.push_back(std::move(w));
  recurse(e.children[2]);
  wrappers.pop_back();
  scope.pop(bound);
  return true;
}

/// Puts `node` (parsed from the timed part `e`) inside its enclosing wrappers, innermost last,
/// and adds it to the conjunction of its time specifier in `out`.
template <class Node>
void add_timed(Node node, const std::vector<Node>& wrappers, TimeSpec when, const SExpr& e,
               std::map<TimeSpec, Node>& out) {
  for (auto it = wrappers.rbegin(); it != wrappers.rend(); ++it) {
    Node w = *it;
    w.children = {std::move(node)};
    node = std::move(w);
  }
  Node& slot = out[when];
  slot.kind = Node::Kind::And;
  if (slot.children.empty()) slot.where = e.where;
  slot.children.push_back(std::move(node));
}

}  // namespace

void FormulaParser::collect_timed_conditions(const SExpr& e, Scope& scope,
                                             const FormulaContext& ctx,
                                             std::vector<Condition>& wrappers,
                                             std::map<TimeSpec, Condition>& out) {
  const auto bind = [&](const SExpr& vars, Condition& w) {
    bind_variables(vars, scope, w.variables, w.var_slots);
  };
  const auto recurse = [&](const SExpr& child) {
    collect_timed_conditions(child, scope, ctx, wrappers, out);
  };
  if (timed_structure(e, scope, wrappers, "(forall (?x - type ...) timed-condition)", bind,
                      recurse)) {
    return;
  }
  const TimeSpec when = time_spec_of(e);
  if (when == TimeSpec::None) {
    throw ParseError(e.where,
                     "expected a timed condition (at start ...), (over all ...) or "
                     "(at end ...), found " +
                         e.describe());
  }
  add_timed(condition(e.children[2], scope, ctx), wrappers, when, e, out);
}

std::vector<TimedCondition> FormulaParser::timed_conditions(const SExpr& e, Scope& scope,
                                                            const FormulaContext& ctx) {
  std::vector<Condition> wrappers;
  std::map<TimeSpec, Condition> out;
  collect_timed_conditions(e, scope, ctx, wrappers, out);
  std::vector<TimedCondition> result;
  for (auto& [when, c] : out) result.push_back(TimedCondition{when, simplify(std::move(c))});
  return result;
}

void FormulaParser::collect_timed_effects(const SExpr& e, Scope& scope, const FormulaContext& ctx,
                                          std::vector<Effect>& wrappers,
                                          std::map<TimeSpec, Effect>& out) {
  const auto bind = [&](const SExpr& vars, Effect& w) {
    bind_variables(vars, scope, w.variables, w.var_slots);
  };
  const auto recurse = [&](const SExpr& child) {
    collect_timed_effects(child, scope, ctx, wrappers, out);
  };
  if (timed_structure(e, scope, wrappers, "(forall (?x - type ...) timed-effect)", bind, recurse)) {
    return;
  }
  if (e.is_form("when")) {
    expect_list_size(e, 3, "(when timed-condition timed-effect)");
    const std::vector<TimedCondition> conds = timed_conditions(e.children[1], scope, ctx);
    if (conds.size() > 1) {
      throw ParseError(e.children[1].where,
                       "a conditional effect's condition must use a single time specifier");
    }
    Effect w;
    w.kind = Effect::Kind::When;
    w.where = e.where;
    if (!conds.empty()) {
      if (conds[0].when == TimeSpec::OverAll) {
        throw ParseError(e.children[1].where,
                         "(over all ...) is not allowed in a conditional effect's condition");
      }
      w.condition = conds[0].condition;
      w.condition_time = conds[0].when;
    }
    wrappers.push_back(std::move(w));
    collect_timed_effects(e.children[2], scope, ctx, wrappers, out);
    wrappers.pop_back();
    return;
  }
  const TimeSpec when = time_spec_of(e);
  if (when == TimeSpec::OverAll) {
    throw ParseError(e.where, "continuous effects (over all ...) are not supported");
  }
  if (when == TimeSpec::None) {
    throw ParseError(
        e.where, "expected a timed effect (at start ...) or (at end ...), found " + e.describe());
  }
  add_timed(effect(e.children[2], scope, ctx), wrappers, when, e, out);
}

std::vector<TimedEffect> FormulaParser::timed_effects(const SExpr& e, Scope& scope,
                                                      const FormulaContext& ctx) {
  std::vector<Effect> wrappers;
  std::map<TimeSpec, Effect> out;
  collect_timed_effects(e, scope, ctx, wrappers, out);
  std::vector<TimedEffect> result;
  for (auto& [when, f] : out) result.push_back(TimedEffect{when, simplify(std::move(f))});
  return result;
}

}  // namespace attache::symbolic::detail
