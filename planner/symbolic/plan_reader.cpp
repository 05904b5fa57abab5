#include "planner/symbolic/plan_reader.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "planner/symbolic/pddl_lexer.h"
#include "planner/symbolic/pddl_parser.h"

namespace attache::symbolic {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

/// A finite, non-negative number, or false.
bool parse_time(const std::string& text, double& out) {
  if (text.empty()) return false;
  errno = 0;
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return errno == 0 && end == text.c_str() + text.size() && std::isfinite(out) && out >= 0.0;
}

class PlanParser {
 public:
  PlanParser(const std::string& text, const std::string& file, const Domain& domain,
             const Problem& problem)
      : lexer_(text, file), domain_(domain), problem_(problem) {
    plan_.file = file;
    advance();
  }

  Plan parse() {
    while (tok_.kind != Token::Kind::End) step();
    return std::move(plan_);
  }

 private:
  void advance() { tok_ = lexer_.next(); }

  [[noreturn]] void fail(const std::string& message) const {
    throw ParseError(tok_.where, message + ", found " + describe());
  }

  std::string describe() const {
    switch (tok_.kind) {
      case Token::Kind::LParen:
        return "'('";
      case Token::Kind::RParen:
        return "')'";
      case Token::Kind::LBracket:
        return "'['";
      case Token::Kind::RBracket:
        return "']'";
      case Token::Kind::Symbol:
        return "'" + tok_.text + "'";
      case Token::Kind::End:
        break;
    }
    return "the end of the file";
  }

  void step() {
    PlanStep s;
    s.where = tok_.where;
    if (tok_.kind == Token::Kind::Symbol) {
      // "0.000:" lexes as one symbol; "0.000 :" as two.
      std::string t = tok_.text;
      const bool glued = !t.empty() && t.back() == ':';
      if (glued) t.pop_back();
      if (!parse_time(t, s.start)) {
        fail("expected a plan step such as '0.000: (action args) [duration]'");
      }
      advance();
      if (!glued) {
        if (tok_.kind != Token::Kind::Symbol || tok_.text != ":") {
          fail("expected ':' after the start time");
        }
        advance();
      }
      s.has_start = true;
    }
    if (tok_.kind != Token::Kind::LParen) fail("expected '(' opening the action");
    const SourceLocation open_at = tok_.where;
    advance();
    if (tok_.kind != Token::Kind::Symbol) fail("expected an action name");
    s.action = domain_.find_action(lower(tok_.text));
    if (s.action < 0) {
      throw ParseError(tok_.where, "undefined action '" + tok_.text + "' (the domain '" +
                                       domain_.name + "' declares no such action)");
    }
    const Action& a = domain_.actions[s.action];
    const SourceLocation name_at = tok_.where;
    advance();
    while (tok_.kind == Token::Kind::Symbol) {
      const int o = problem_.find_object(lower(tok_.text));
      if (o < 0) throw ParseError(tok_.where, "undefined object '" + tok_.text + "'");
      s.args.push_back(o);
      advance();
    }
    if (tok_.kind == Token::Kind::End) {
      throw ParseError(open_at, "unexpected end of file: this '(' is never closed");
    }
    if (tok_.kind != Token::Kind::RParen) fail("expected an object name or ')'");
    if (s.args.size() != a.params.size()) {
      throw ParseError(name_at, "action '" + a.name + "' takes " + std::to_string(a.params.size()) +
                                    " argument" + (a.params.size() == 1 ? "" : "s") + ", got " +
                                    std::to_string(s.args.size()));
    }
    advance();
    if (tok_.kind == Token::Kind::LBracket) {
      advance();
      if (tok_.kind != Token::Kind::Symbol || !parse_time(tok_.text, s.duration)) {
        fail("expected a non-negative duration inside [ ]");
      }
      advance();
      if (tok_.kind != Token::Kind::RBracket) fail("expected ']' after the duration");
      advance();
      s.has_duration = true;
    }
    plan_.steps.push_back(std::move(s));
  }

  Lexer lexer_;
  const Domain& domain_;
  const Problem& problem_;
  Plan plan_;
  Token tok_;
};

}  // namespace

Plan read_plan(const std::string& text, const std::string& file, const Domain& domain,
               const Problem& problem) {
  return PlanParser(text, file, domain, problem).parse();
}

Plan read_plan_file(const std::string& path, const Domain& domain, const Problem& problem) {
  return read_plan(read_text_file(path), path, domain, problem);
}

std::string step_action_string(const Domain& domain, const Problem& problem, const PlanStep& step) {
  std::string s = "(" + domain.actions[step.action].name;
  for (int o : step.args) s += " " + problem.objects[o].name;
  return s + ")";
}

std::string format_ipc_step(const Domain& domain, const Problem& problem, double start,
                            const PlanStep& step, double duration) {
  char time[64];
  char dur[64];
  std::snprintf(time, sizeof time, "%.3f", start);
  std::snprintf(dur, sizeof dur, "%.3f", duration);
  return std::string(time) + ": " + step_action_string(domain, problem, step) + " [" + dur + "]";
}

}  // namespace attache::symbolic
