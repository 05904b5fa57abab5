// Domain half of the PDDL/M reader; the problem half is pddl_problem_parser.cpp.
#include "planner/symbolic/pddl_parser.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include "planner/symbolic/pddl_formula_parser.h"
#include "planner/symbolic/pddl_lexer.h"

namespace attache::symbolic {

using detail::expect_symbol;
using detail::FormulaContext;
using detail::FormulaParser;
using detail::Scope;

namespace {

/// Requirements we implement or can safely ignore (:action-costs is plain numeric fluents).
const char* const kKnownRequirements[] = {":strips",
                                          ":typing",
                                          ":negative-preconditions",
                                          ":disjunctive-preconditions",
                                          ":equality",
                                          ":existential-preconditions",
                                          ":universal-preconditions",
                                          ":quantified-preconditions",
                                          ":conditional-effects",
                                          ":adl",
                                          ":fluents",
                                          ":numeric-fluents",
                                          ":durative-actions",
                                          ":duration-inequalities",
                                          ":action-costs",
                                          ":modules",
                                          ":object-fluents-free"};

/// Domain sections that do not repeat.
const char* const kSingleSections[] = {":requirements", ":types",     ":constants",
                                       ":predicates",   ":functions", ":modules"};

bool known_requirement(const std::string& r) {
  for (const char* k : kKnownRequirements) {
    if (r == k) return true;
  }
  return false;
}

class DomainParser {
 public:
  DomainParser(const std::string& file, std::vector<Warning>& warnings)
      : file_(file), warnings_(warnings), formulas_(domain_, nullptr, warnings) {}

  Domain parse(const std::string& text);

 private:
  void requirements(const SExpr& s);
  void types(const SExpr& s);
  void check_type_cycles();
  void constants(const SExpr& s);
  void predicates(const SExpr& s);
  void functions(const SExpr& s);
  void modules(const SExpr& s);
  void module(const SExpr& m);
  void action(const SExpr& s, bool durative);
  std::vector<DurationConstraint> duration(const SExpr& e, Scope& scope);

  std::string file_;
  std::vector<Warning>& warnings_;
  Domain domain_;
  FormulaParser formulas_;
};

Domain DomainParser::parse(const std::string& text) {
  const std::vector<SExpr> top = read_sexprs(text, file_);
  if (top.empty()) {
    throw ParseError({file_, 1, 1}, "empty file: expected (define (domain name) ...)");
  }
  const SExpr& def = top[0];
  if (!def.is_form("define") || def.children.size() < 2) {
    throw ParseError(def.where, "expected (define (domain name) ...), found " + def.describe());
  }
  if (top.size() > 1) {
    throw ParseError(top[1].where, "unexpected text after the domain definition");
  }
  const SExpr& header = def.children[1];
  if (header.is_form("problem")) {
    throw ParseError(header.where,
                     "this is a problem file; expected a domain (define (domain name) ...)");
  }
  if (!header.is_form("domain") || header.children.size() != 2 || !header.children[1].is_symbol()) {
    throw ParseError(header.where, "expected (domain name), found " + header.describe());
  }
  domain_.name = header.children[1].lower;
  domain_.file = file_;
  domain_.where = def.where;
  domain_.types.push_back(TypeDecl{"object", {}, def.where});

  // Sections may come in any order in real files; resolve them in dependency order.
  std::map<std::string, const SExpr*> single;
  std::vector<std::pair<const SExpr*, bool>> actions;
  for (std::size_t i = 2; i < def.children.size(); ++i) {
    const SExpr& s = def.children[i];
    if (!s.is_list() || s.children.empty() || !s.children[0].is_symbol() ||
        s.children[0].lower.empty() || s.children[0].lower[0] != ':') {
      throw ParseError(
          s.where, "expected a domain section such as (:predicates ...), found " + s.describe());
    }
    const std::string& key = s.children[0].lower;
    bool is_single = false;
    for (const char* k : kSingleSections) is_single = is_single || key == k;
    if (is_single) {
      if (single.count(key)) {
        throw ParseError(
            s.where, "duplicate " + key + " section (first at " + single[key]->where.str() + ")");
      }
      single[key] = &s;
    } else if (key == ":action" || key == ":durative-action") {
      actions.push_back({&s, key == ":durative-action"});
    } else if (key == ":derived") {
      throw ParseError(s.where, "derived predicates (:derived) are not supported");
    } else if (key == ":constraints") {
      throw ParseError(s.where, "state-trajectory constraints (:constraints) are not supported");
    } else if (key == ":timeless") {
      warnings_.push_back({s.where, "(:timeless ...) is obsolete PDDL 1.2 and is ignored"});
    } else {
      throw ParseError(s.children[0].where,
                       "unknown domain section '" + s.children[0].text +
                           "' (expected :requirements, :types, :constants, :predicates, "
                           ":functions, :modules, :action or :durative-action)");
    }
  }
  using Step = std::pair<const char*, void (DomainParser::*)(const SExpr&)>;
  const Step steps[] = {
      {":requirements", &DomainParser::requirements}, {":types", &DomainParser::types},
      {":constants", &DomainParser::constants},       {":predicates", &DomainParser::predicates},
      {":functions", &DomainParser::functions},       {":modules", &DomainParser::modules}};
  for (const auto& [key, fn] : steps) {
    auto it = single.find(key);
    if (it != single.end()) (this->*fn)(*it->second);
  }
  for (const auto& [s, durative] : actions) action(*s, durative);
  return std::move(domain_);
}

void DomainParser::requirements(const SExpr& s) {
  for (std::size_t i = 1; i < s.children.size(); ++i) {
    const std::string& r = expect_symbol(s.children[i], "a requirement such as :typing");
    if (!known_requirement(r)) {
      warnings_.push_back(
          {s.children[i].where, "unknown requirement '" + s.children[i].text + "' ignored"});
    }
    domain_.requirements.insert(r);
  }
}

void DomainParser::types(const SExpr& s) {
  struct Pending {
    const SExpr* name;
    std::vector<const SExpr*> parents;
  };
  std::vector<Pending> declared;
  std::size_t untyped = 0;  // entries at the end of `declared` still waiting for "- parent"
  const auto& items = s.children;
  for (std::size_t i = 1; i < items.size(); ++i) {
    const SExpr& item = items[i];
    if (item.is("-")) {
      if (i + 1 >= items.size()) throw ParseError(item.where, "expected a type after '-'");
      if (untyped == 0) throw ParseError(item.where, "'-' must follow the types it derives");
      const SExpr& p = items[++i];
      std::vector<const SExpr*> parents;
      if (p.is_symbol()) {
        parents.push_back(&p);
      } else if (p.is_form("either") && p.children.size() >= 2) {
        for (std::size_t k = 1; k < p.children.size(); ++k) {
          expect_symbol(p.children[k], "a type name inside (either ...)");
          parents.push_back(&p.children[k]);
        }
      } else {
        throw ParseError(p.where, "expected a supertype name, found " + p.describe());
      }
      for (std::size_t k = declared.size() - untyped; k < declared.size(); ++k) {
        declared[k].parents = parents;
      }
      untyped = 0;
      continue;
    }
    expect_symbol(item, "a type name");
    declared.push_back(Pending{&item, {}});
    ++untyped;
  }
  // Declare every name first so that supertypes may be declared after their subtypes.
  for (const Pending& d : declared) {
    const std::string& n = d.name->lower;
    if (n == "object") {
      if (!d.parents.empty())
        throw ParseError(d.name->where, "'object' is the root type and has no supertype");
      continue;
    }
    const int existing = domain_.find_type(n);
    if (existing >= 0) {
      throw ParseError(d.name->where, "type '" + d.name->text + "' is declared twice (first at " +
                                          domain_.types[existing].where.str() + ")");
    }
    domain_.types.push_back(TypeDecl{n, {}, d.name->where});
  }
  for (const Pending& d : declared) {
    if (d.name->lower == "object") continue;
    const int t = domain_.find_type(d.name->lower);
    for (const SExpr* p : d.parents) {
      int parent = domain_.find_type(p->lower);
      if (parent < 0) {
        warnings_.push_back({p->where, "type '" + p->text +
                                           "' is used as a supertype but never declared; "
                                           "declaring it as a subtype of 'object' (TFD/M "
                                           "accepts this)"});
        domain_.types.push_back(TypeDecl{p->lower, {kObjectType}, p->where});
        parent = static_cast<int>(domain_.types.size()) - 1;
      }
      domain_.types[t].parents.push_back(parent);
    }
  }
  for (std::size_t t = 1; t < domain_.types.size(); ++t) {
    if (domain_.types[t].parents.empty()) domain_.types[t].parents.push_back(kObjectType);
  }
  check_type_cycles();
}

void DomainParser::check_type_cycles() {
  // 0 = unvisited, 1 = on the current path, 2 = done.
  std::vector<int> state(domain_.types.size(), 0);
  std::function<void(int)> visit = [&](int t) {
    state[t] = 1;
    for (int p : domain_.types[t].parents) {
      if (state[p] == 1) {
        throw ParseError(domain_.types[t].where, "type '" + domain_.types[t].name +
                                                     "' is its own supertype (cycle through '" +
                                                     domain_.types[p].name + "')");
      }
      if (state[p] == 0) visit(p);
    }
    state[t] = 2;
  };
  for (std::size_t t = 0; t < domain_.types.size(); ++t) {
    if (state[t] == 0) visit(static_cast<int>(t));
  }
}

void DomainParser::constants(const SExpr& s) {
  domain_.constants = formulas_.typed_list(s.children, 1, s.children.size(), false);
}

void DomainParser::predicates(const SExpr& s) {
  for (std::size_t i = 1; i < s.children.size(); ++i) {
    const SExpr& p = s.children[i];
    if (!p.is_list() || p.children.empty() || !p.children[0].is_symbol()) {
      throw ParseError(
          p.where, "expected a predicate declaration (name ?x - type ...), found " + p.describe());
    }
    const SExpr& name = p.children[0];
    const int existing = domain_.find_predicate(name.lower);
    if (existing >= 0) {
      throw ParseError(name.where, "predicate '" + name.text + "' is declared twice (first at " +
                                       domain_.predicates[existing].where.str() + ")");
    }
    domain_.predicates.push_back(PredicateDecl{
        name.lower, formulas_.typed_list(p.children, 1, p.children.size(), true, false, true),
        p.where});
  }
}

void DomainParser::functions(const SExpr& s) {
  std::size_t untyped = 0;
  for (std::size_t i = 1; i < s.children.size(); ++i) {
    const SExpr& f = s.children[i];
    if (f.is("-")) {
      if (i + 1 >= s.children.size() || untyped == 0) {
        throw ParseError(f.where, "expected '- number' after function declarations");
      }
      const SExpr& type = s.children[++i];
      if (!type.is("number")) {
        throw ParseError(
            type.where,
            "object fluents are not supported; expected '- number', found " + type.describe());
      }
      untyped = 0;
      continue;
    }
    if (!f.is_list() || f.children.empty() || !f.children[0].is_symbol()) {
      throw ParseError(
          f.where, "expected a function declaration (name ?x - type ...), found " + f.describe());
    }
    const SExpr& name = f.children[0];
    if (domain_.find_function(name.lower) >= 0) {
      throw ParseError(name.where, "function '" + name.text + "' is declared twice");
    }
    if (domain_.find_predicate(name.lower) >= 0) {
      throw ParseError(name.where, "'" + name.text + "' is already declared as a predicate");
    }
    domain_.functions.push_back(FunctionDecl{
        name.lower, formulas_.typed_list(f.children, 1, f.children.size(), true, false, true),
        f.where});
    ++untyped;
  }
}

void DomainParser::modules(const SExpr& s) {
  for (std::size_t i = 1; i < s.children.size(); ++i) module(s.children[i]);
}

void DomainParser::module(const SExpr& m) {
  if (!m.is_list() || m.children.empty() || !m.children[0].is_symbol()) {
    throw ParseError(m.where,
                     "expected a module declaration (name ?x - type ... kind "
                     "function@library), found " +
                         m.describe());
  }
  const auto& c = m.children;
  const SExpr& name = c[0];
  if (name.is("subplan_generator")) {
    warnings_.push_back(
        {m.where, "subplan generator modules are not used by Attaché and are ignored"});
    return;
  }
  if (domain_.find_module(name.lower) >= 0) {
    throw ParseError(name.where, "module '" + name.text + "' is declared twice");
  }
  ModuleDecl decl;
  decl.name = name.lower;
  decl.where = m.where;
  std::size_t i = 1;
  while (i < c.size()) {
    if (c[i].is("-")) {
      i += 2;
    } else if (c[i].is_symbol() && !c[i].lower.empty() && c[i].lower[0] == '?') {
      ++i;
    } else {
      break;
    }
  }
  if (i > c.size()) throw ParseError(c.back().where, "expected a type after '-'");
  // TFD/M's own crewplanning domain names an undeclared type here (`CrewMemeber`): accept it.
  decl.params = formulas_.typed_list(c, 1, i, true, /*undeclared_type_is_object=*/true);
  Scope scope;
  for (const TypedName& p : decl.params) scope.push(p);
  std::vector<FluentTerm> written;
  for (; i < c.size() && c[i].is_list(); ++i) written.push_back(formulas_.fluent_term(c[i], scope));
  if (i >= c.size()) {
    throw ParseError(m.where, "module '" + name.text +
                                  "': expected the module kind (conditionchecker, effect or "
                                  "cost) and function@library");
  }
  const SExpr& kind = c[i];
  if (kind.is("conditionchecker")) {
    decl.kind = ModuleKind::ConditionChecker;
  } else if (kind.is("effect")) {
    decl.kind = ModuleKind::Effect;
  } else if (kind.is("cost")) {
    decl.kind = ModuleKind::Cost;
  } else {
    throw ParseError(
        kind.where,
        "expected a module kind (conditionchecker, effect or cost), found " + kind.describe());
  }
  if (!written.empty() && decl.kind != ModuleKind::Effect) {
    throw ParseError(c[i - 1].where, "only effect modules list the fluents they write");
  }
  decl.written = std::move(written);
  if (++i >= c.size() || !c[i].is_symbol()) {
    throw ParseError(i < c.size() ? c[i].where : kind.where,
                     "expected function@library after the module kind");
  }
  const std::string& call = c[i].text;
  const std::size_t at = call.find('@');
  if (at == std::string::npos || at == 0 || at + 1 >= call.size()) {
    throw ParseError(
        c[i].where,
        "expected function@library (e.g. checkTransit@libTraj.so), found '" + call + "'");
  }
  decl.function = call.substr(0, at);
  decl.library = call.substr(at + 1);
  if (i + 1 < c.size()) {
    throw ParseError(c[i + 1].where,
                     "unexpected " + c[i + 1].describe() + " after the module's function@library");
  }
  domain_.modules.push_back(std::move(decl));
}

std::vector<DurationConstraint> DomainParser::duration(const SExpr& e, Scope& scope) {
  std::vector<DurationConstraint> out;
  if (e.is_form("and")) {
    for (std::size_t i = 1; i < e.children.size(); ++i) {
      std::vector<DurationConstraint> part = duration(e.children[i], scope);
      out.insert(out.end(), part.begin(), part.end());
    }
    return out;
  }
  const char* form = "(= ?duration expression)";
  if (!e.is_list() || e.children.size() != 3 || !e.children[0].is_symbol() ||
      !e.children[1].is("?duration")) {
    throw ParseError(
        e.where, std::string("expected a duration constraint ") + form + ", found " + e.describe());
  }
  const std::string& op = e.children[0].lower;
  DurationConstraint d;
  d.where = e.where;
  if (op == "=") {
    d.op = CompareOp::Equal;
  } else if (op == "<=") {
    d.op = CompareOp::LessEq;
  } else if (op == ">=") {
    d.op = CompareOp::GreaterEq;
  } else {
    throw ParseError(e.children[0].where, "expected =, <= or >= in a duration constraint, found '" +
                                              e.children[0].text + "'");
  }
  d.value = formulas_.expression(e.children[2], scope, FormulaContext{false, false, "duration"});
  out.push_back(std::move(d));
  return out;
}

void DomainParser::action(const SExpr& s, bool durative) {
  const auto& c = s.children;
  if (c.size() < 2 || !c[1].is_symbol()) {
    throw ParseError(s.where, "expected an action name after " + c[0].text);
  }
  Action a;
  a.name = c[1].lower;
  a.durative = durative;
  a.where = s.where;
  if (domain_.find_action(a.name) >= 0) {
    throw ParseError(c[1].where, "action '" + c[1].text + "' is declared twice");
  }
  std::map<std::string, const SExpr*> keys;
  for (std::size_t i = 2; i < c.size(); i += 2) {
    const SExpr& key = c[i];
    const bool ok = durative
                        ? (key.is(":parameters") || key.is(":duration") || key.is(":condition") ||
                           key.is(":effect"))
                        : (key.is(":parameters") || key.is(":precondition") || key.is(":effect"));
    if (!ok) {
      throw ParseError(key.where, "unexpected " + key.describe() + " in " + c[0].lower + " '" +
                                      a.name + "' (expected " +
                                      (durative ? ":parameters, :duration, :condition or :effect"
                                                : ":parameters, :precondition or :effect") +
                                      ")");
    }
    if (i + 1 >= c.size()) throw ParseError(key.where, "missing value after " + key.text);
    if (keys.count(key.lower)) throw ParseError(key.where, "duplicate " + key.text);
    keys[key.lower] = &c[i + 1];
  }
  Scope scope;
  if (keys.count(":parameters")) {
    const SExpr& p = *keys[":parameters"];
    if (!p.is_list()) throw ParseError(p.where, "expected a parameter list (?x - type ...)");
    a.params = formulas_.typed_list(p.children, 0, p.children.size(), true);
    for (const TypedName& v : a.params) scope.push(v);
  }
  const FormulaContext ctx{durative, false, "action " + a.name};
  if (durative) {
    if (!keys.count(":duration")) {
      throw ParseError(s.where, "durative action '" + a.name + "' has no :duration");
    }
    a.duration = duration(*keys[":duration"], scope);
    if (keys.count(":condition"))
      a.conditions = formulas_.timed_conditions(*keys[":condition"], scope, ctx);
    if (keys.count(":effect")) a.effects = formulas_.timed_effects(*keys[":effect"], scope, ctx);
  } else {
    if (keys.count(":precondition")) {
      a.conditions.push_back(
          {TimeSpec::None, formulas_.condition(*keys[":precondition"], scope, ctx)});
    }
    if (keys.count(":effect")) {
      a.effects.push_back({TimeSpec::None, formulas_.effect(*keys[":effect"], scope, ctx)});
    }
  }
  a.num_slots = scope.num_slots();
  domain_.actions.push_back(std::move(a));
}

}  // namespace

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileNotFoundError(path, std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw FileNotFoundError(path, "read error");
  return ss.str();
}

Domain parse_domain(const std::string& text, const std::string& file,
                    std::vector<Warning>& warnings) {
  return DomainParser(file, warnings).parse(text);
}

Domain parse_domain_file(const std::string& path, std::vector<Warning>& warnings) {
  return parse_domain(read_text_file(path), path, warnings);
}

}  // namespace attache::symbolic
