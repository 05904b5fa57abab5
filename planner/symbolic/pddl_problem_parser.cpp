// Problem half of the PDDL/M reader (see pddl_parser.h).
#include <map>
#include <set>

#include "planner/symbolic/pddl_formula_parser.h"
#include "planner/symbolic/pddl_lexer.h"
#include "planner/symbolic/pddl_parser.h"

namespace attache::symbolic {

using detail::expect_list_size;
using detail::expect_symbol;
using detail::FormulaContext;
using detail::FormulaParser;
using detail::Scope;

namespace {

/// Functions that conventionally start at 0 without being initialised (IPC :action-costs).
bool implicitly_zero(const std::string& function) {
  return function == "total-cost";
}

class ProblemParser {
 public:
  ProblemParser(const std::string& file, const Domain& domain, std::vector<Warning>& warnings)
      : file_(file), domain_(domain), warnings_(warnings), formulas_(domain, &problem_, warnings) {}

  Problem parse(const std::string& text);

 private:
  void objects(const SExpr& s);
  void init(const SExpr& s);
  void init_value(const SExpr& e);
  void goal(const SExpr& s);
  void metric(const SExpr& s);
  std::vector<ModuleOption> module_options(const SExpr& s);
  void warn_uninitialised_functions();
  void warn_undeclared_functions();

  std::string file_;
  const Domain& domain_;
  std::vector<Warning>& warnings_;
  Problem problem_;
  FormulaParser formulas_;
  /// Undeclared functions given values in :init: first location and number of values.
  std::map<std::string, std::pair<SourceLocation, int>> undeclared_functions_;
};

Problem ProblemParser::parse(const std::string& text) {
  const std::vector<SExpr> top = read_sexprs(text, file_);
  if (top.empty()) {
    throw ParseError({file_, 1, 1}, "empty file: expected (define (problem name) ...)");
  }
  const SExpr& def = top[0];
  if (!def.is_form("define") || def.children.size() < 2) {
    throw ParseError(def.where, "expected (define (problem name) ...), found " + def.describe());
  }
  if (top.size() > 1) {
    throw ParseError(top[1].where, "unexpected text after the problem definition");
  }
  const SExpr& header = def.children[1];
  if (header.is_form("domain")) {
    throw ParseError(header.where,
                     "this is a domain file; expected a problem (define (problem name) ...)");
  }
  if (!header.is_form("problem") || header.children.size() != 2 ||
      !header.children[1].is_symbol()) {
    throw ParseError(header.where, "expected (problem name), found " + header.describe());
  }
  problem_.name = header.children[1].lower;
  problem_.file = file_;
  problem_.where = def.where;

  std::map<std::string, const SExpr*> sections;
  for (std::size_t i = 2; i < def.children.size(); ++i) {
    const SExpr& s = def.children[i];
    if (!s.is_list() || s.children.empty() || !s.children[0].is_symbol()) {
      throw ParseError(s.where,
                       "expected a problem section such as (:init ...), found " + s.describe());
    }
    const std::string& key = s.children[0].lower;
    static const std::set<std::string> known = {
        ":domain", ":requirements", ":objects",       ":init",
        ":goal",   ":metric",       ":moduleoptions", ":moduleexitoptions"};
    if (key == ":constraints") {
      throw ParseError(s.where, "state-trajectory constraints (:constraints) are not supported");
    }
    if (key == ":length") {
      warnings_.push_back({s.where, "(:length ...) is obsolete and ignored"});
      continue;
    }
    if (!known.count(key)) {
      throw ParseError(s.children[0].where,
                       "unknown problem section '" + s.children[0].text +
                           "' (expected :domain, :requirements, :objects, :init, :goal, :metric, "
                           ":moduleoptions or :moduleexitoptions)");
    }
    if (sections.count(key)) {
      throw ParseError(
          s.where, "duplicate " + key + " section (first at " + sections[key]->where.str() + ")");
    }
    sections[key] = &s;
  }
  if (sections.count(":domain")) {
    const SExpr& d = *sections[":domain"];
    expect_list_size(d, 2, "(:domain name)");
    problem_.domain_name = expect_symbol(d.children[1], "a domain name");
    if (problem_.domain_name != domain_.name) {
      warnings_.push_back({d.children[1].where, "problem is for domain '" + problem_.domain_name +
                                                    "' but the domain file defines '" +
                                                    domain_.name + "'"});
    }
  }
  if (sections.count(":requirements")) {
    for (std::size_t i = 1; i < sections[":requirements"]->children.size(); ++i) {
      expect_symbol(sections[":requirements"]->children[i], "a requirement such as :typing");
    }
  }
  // The domain's constants are objects too, and come first (Term::object indexes this list).
  problem_.objects = domain_.constants;
  if (sections.count(":objects")) objects(*sections[":objects"]);
  if (sections.count(":init")) init(*sections[":init"]);
  if (!sections.count(":goal")) throw ParseError(def.where, "the problem has no (:goal ...)");
  goal(*sections[":goal"]);
  if (sections.count(":metric")) metric(*sections[":metric"]);
  if (sections.count(":moduleoptions")) {
    problem_.module_options = module_options(*sections[":moduleoptions"]);
  }
  if (sections.count(":moduleexitoptions")) {
    problem_.module_exit_options = module_options(*sections[":moduleexitoptions"]);
  }
  warn_undeclared_functions();
  warn_uninitialised_functions();
  return std::move(problem_);
}

void ProblemParser::objects(const SExpr& s) {
  const std::vector<TypedName> objs =
      formulas_.typed_list(s.children, 1, s.children.size(), /*variables=*/false);
  for (const TypedName& o : objs) {
    const int existing = problem_.find_object(o.name);
    if (existing >= 0) {
      // IPC problems sometimes repeat the domain's constants as objects; harmless if the types
      // agree, so merge (Fast Downward does the same).
      if (existing < static_cast<int>(domain_.constants.size()) &&
          problem_.objects[existing].types == o.types) {
        warnings_.push_back(
            {o.where, "object '" + o.name + "' repeats a domain constant; using the constant"});
        continue;
      }
      throw ParseError(o.where, "object '" + o.name + "' is declared twice (first at " +
                                    problem_.objects[existing].where.str() + ")");
    }
    problem_.objects.push_back(o);
  }
}

void ProblemParser::init(const SExpr& s) {
  Scope no_variables;
  std::set<std::vector<int>> seen_atoms;
  for (std::size_t i = 1; i < s.children.size(); ++i) {
    const SExpr& e = s.children[i];
    if (e.is_form("=")) {
      init_value(e);
      continue;
    }
    if (e.is_form("at") && e.children.size() == 3 && FormulaParser::is_number(e.children[1])) {
      throw ParseError(e.where, "timed initial literals (at time literal) are not supported");
    }
    if (e.is_form("not")) {
      // Closed-world assumption: negative initial literals only restate the default.
      expect_list_size(e, 2, "(not (predicate objects...))");
      formulas_.atom(e.children[1], no_variables);
      continue;
    }
    Atom a = formulas_.atom(e, no_variables);
    std::vector<int> key{a.predicate};
    for (const Term& t : a.args) key.push_back(t.object);
    if (!seen_atoms.insert(key).second) continue;  // duplicates are harmless
    problem_.init.push_back(std::move(a));
  }
}

void ProblemParser::init_value(const SExpr& e) {
  expect_list_size(e, 3, "(= (function objects...) number)");
  const SExpr& f = e.children[1];
  if (!f.is_list() || f.children.empty() || !f.children[0].is_symbol()) {
    throw ParseError(f.where, "expected (function objects...), found " + f.describe());
  }
  double value = 0.0;
  if (!FormulaParser::is_number(e.children[2], &value)) {
    throw ParseError(e.children[2].where, "expected a number, found " + e.children[2].describe());
  }
  const SExpr& name = f.children[0];
  if (domain_.find_function(name.lower) < 0 && domain_.find_predicate(name.lower) < 0) {
    // TFD/M's transport-modules problems initialise `fuel-demand`, which the domain never
    // declares; TFD/M ignores such values, and so do we.
    auto& [first, count] = undeclared_functions_[name.lower];
    if (count++ == 0) first = name.where;
    return;
  }
  Scope no_variables;
  FluentValue v{formulas_.fluent_term(f, no_variables), value};
  for (FluentValue& old : problem_.init_values) {
    if (old.fluent.function != v.fluent.function) continue;
    bool same = true;
    for (std::size_t k = 0; k < old.fluent.args.size(); ++k) {
      same = same && old.fluent.args[k].object == v.fluent.args[k].object;
    }
    if (same) {
      throw ParseError(e.where, "this fluent is already initialised at " + old.fluent.where.str());
    }
  }
  problem_.init_values.push_back(std::move(v));
}

void ProblemParser::goal(const SExpr& s) {
  expect_list_size(s, 2, "(:goal condition)");
  Scope scope;
  problem_.goal = formulas_.condition(s.children[1], scope, FormulaContext{false, false, "goal"});
  problem_.goal_num_slots = scope.num_slots();
}

void ProblemParser::metric(const SExpr& s) {
  expect_list_size(s, 3, "(:metric minimize|maximize expression)");
  const SExpr& dir = s.children[1];
  if (dir.is("minimize")) {
    problem_.metric.direction = Metric::Direction::Minimize;
  } else if (dir.is("maximize")) {
    problem_.metric.direction = Metric::Direction::Maximize;
  } else {
    throw ParseError(dir.where, "expected minimize or maximize, found " + dir.describe());
  }
  Scope scope;
  problem_.metric.expr =
      formulas_.expression(s.children[2], scope, FormulaContext{false, true, "metric"});
  problem_.metric.where = s.where;
}

std::vector<ModuleOption> ProblemParser::module_options(const SExpr& s) {
  std::vector<ModuleOption> out;
  for (std::size_t i = 1; i < s.children.size(); ++i) {
    const SExpr& e = s.children[i];
    if (!e.is_list() || e.children.empty() || !e.children[0].is_symbol()) {
      throw ParseError(e.where, "expected (function@library arguments...), found " + e.describe());
    }
    const std::string& call = e.children[0].text;
    const std::size_t at = call.find('@');
    if (at == std::string::npos || at == 0 || at + 1 >= call.size()) {
      throw ParseError(
          e.children[0].where,
          "expected function@library (e.g. initModule@libTraj.so), found '" + call + "'");
    }
    ModuleOption o;
    o.function = call.substr(0, at);
    o.library = call.substr(at + 1);
    o.where = e.where;
    for (std::size_t k = 1; k < e.children.size(); ++k) {
      if (!e.children[k].is_symbol()) {
        throw ParseError(
            e.children[k].where,
            "module option arguments must be plain words, found " + e.children[k].describe());
      }
      o.args.push_back(e.children[k].text);
    }
    out.push_back(std::move(o));
  }
  return out;
}

void ProblemParser::warn_undeclared_functions() {
  for (const auto& [name, info] : undeclared_functions_) {
    warnings_.push_back({info.first, "function '" + name + "' is not declared in the domain; its " +
                                         std::to_string(info.second) + " initial value" +
                                         (info.second == 1 ? " is" : "s are") +
                                         " ignored (TFD/M accepts this)"});
  }
}

void ProblemParser::warn_uninitialised_functions() {
  std::vector<bool> initialised(domain_.functions.size(), false);
  for (const FluentValue& v : problem_.init_values) initialised[v.fluent.function] = true;
  for (std::size_t f = 0; f < domain_.functions.size(); ++f) {
    if (initialised[f] || implicitly_zero(domain_.functions[f].name)) continue;
    warnings_.push_back({domain_.functions[f].where,
                         "function '" + domain_.functions[f].name + "' is never initialised in " +
                             file_ + "; its values are read as 0 (TFD/M behaviour)"});
  }
}

}  // namespace

Problem parse_problem(const std::string& text, const std::string& file, const Domain& domain,
                      std::vector<Warning>& warnings) {
  return ProblemParser(file, domain, warnings).parse(text);
}

Problem parse_problem_file(const std::string& path, const Domain& domain,
                           std::vector<Warning>& warnings) {
  return parse_problem(read_text_file(path), path, domain, warnings);
}

}  // namespace attache::symbolic
