#include "planner/symbolic/pddl_ast.h"

namespace attache::symbolic {

namespace {

template <class T>
int find_by_name(const std::vector<T>& items, const std::string& name) {
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (items[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace

const char* to_string(ModuleKind kind) {
  switch (kind) {
    case ModuleKind::ConditionChecker:
      return "conditionchecker";
    case ModuleKind::Effect:
      return "effect";
    case ModuleKind::Cost:
      return "cost";
  }
  return "?";
}

const char* to_string(CompareOp op) {
  switch (op) {
    case CompareOp::Less:
      return "<";
    case CompareOp::LessEq:
      return "<=";
    case CompareOp::Equal:
      return "=";
    case CompareOp::GreaterEq:
      return ">=";
    case CompareOp::Greater:
      return ">";
  }
  return "?";
}

bool compare(CompareOp op, double a, double b) {
  switch (op) {
    case CompareOp::Less:
      return a < b;
    case CompareOp::LessEq:
      return a <= b;
    case CompareOp::Equal:
      return a == b;
    case CompareOp::GreaterEq:
      return a >= b;
    case CompareOp::Greater:
      return a > b;
  }
  return false;
}

const char* to_string(TimeSpec t) {
  switch (t) {
    case TimeSpec::None:
      return "";
    case TimeSpec::AtStart:
      return "at start";
    case TimeSpec::OverAll:
      return "over all";
    case TimeSpec::AtEnd:
      return "at end";
  }
  return "?";
}

int Domain::find_type(const std::string& n) const {
  return find_by_name(types, n);
}
int Domain::find_predicate(const std::string& n) const {
  return find_by_name(predicates, n);
}
int Domain::find_function(const std::string& n) const {
  return find_by_name(functions, n);
}
int Domain::find_module(const std::string& n) const {
  return find_by_name(modules, n);
}
int Domain::find_constant(const std::string& n) const {
  return find_by_name(constants, n);
}
int Domain::find_action(const std::string& n) const {
  return find_by_name(actions, n);
}

bool Domain::is_subtype(int type, int ancestor) const {
  if (type == ancestor || ancestor == kObjectType) return true;
  // The parser rejects cycles, so this terminates; hierarchies are a handful of levels deep.
  for (int parent : types[type].parents) {
    if (is_subtype(parent, ancestor)) return true;
  }
  return false;
}

int Problem::find_object(const std::string& n) const {
  return find_by_name(objects, n);
}

}  // namespace attache::symbolic
