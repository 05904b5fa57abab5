#include "planner/symbolic/task.h"

namespace attache::symbolic {

std::size_t GroundNameHash::operator()(const GroundName& n) const {
  // FNV-1a over the symbol and arguments: names are short, so this is cheap and well mixed.
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](std::uint64_t v) {
    h ^= v;
    h *= 1099511628211ull;
  };
  mix(static_cast<std::uint64_t>(n.symbol));
  for (int a : n.args) mix(static_cast<std::uint64_t>(a) + 0x9e37u);
  return static_cast<std::size_t>(h);
}

NumericExpression NumericExpression::constant(double v) {
  NumericExpression e;
  e.code.push_back({Op::Constant, 0, v});
  return e;
}

bool NumericExpression::uses_modules() const {
  for (const Instr& i : code) {
    if (i.op == Op::Module) return true;
  }
  return false;
}

bool Phase::has_effects() const {
  const EffectGroup& u = unconditional;
  return !u.add.empty() || !u.del.empty() || !u.numeric.empty() || !u.modules.empty() ||
         !conditional.empty();
}

namespace {

std::string name_string(const std::string& symbol, const std::vector<int>& args,
                        const std::vector<std::string>& objects) {
  std::string s = "(" + symbol;
  for (int a : args) {
    s += ' ';
    s += objects[a];
  }
  s += ')';
  return s;
}

}  // namespace

std::string GroundTask::predicate_string(const GroundName& n) const {
  return name_string(predicate_names[n.symbol], n.args, object_names);
}

std::string GroundTask::function_string(const GroundName& n) const {
  return name_string(function_names[n.symbol], n.args, object_names);
}

FactInfo GroundTask::find_fact(const GroundName& n) const {
  auto it = facts.find(n);
  return it == facts.end() ? FactInfo{} : it->second;
}

FluentInfo GroundTask::find_function(const GroundName& n) const {
  auto it = functions.find(n);
  if (it != functions.end()) return it->second;
  FluentInfo undefined;
  undefined.value = 0.0;  // TFD/M reads uninitialised functions as 0 (see pddl_ast.h, Problem)
  return undefined;
}

}  // namespace attache::symbolic
