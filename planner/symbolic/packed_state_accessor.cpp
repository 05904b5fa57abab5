#include "planner/symbolic/packed_state_accessor.h"

#include <algorithm>

namespace attache::symbolic {

namespace {
bool name_less(const GroundName& a, const GroundName& b) {
  if (a.symbol != b.symbol) return a.symbol < b.symbol;
  return a.args < b.args;
}
}  // namespace

TaskFactIndex::TaskFactIndex(const GroundTask& task) {
  facts.assign(task.facts.begin(), task.facts.end());
  std::sort(facts.begin(), facts.end(),
            [](const auto& x, const auto& y) { return name_less(x.first, y.first); });
  functions.assign(task.functions.begin(), task.functions.end());
  std::sort(functions.begin(), functions.end(),
            [](const auto& x, const auto& y) { return name_less(x.first, y.first); });
}

bool PackedStateAccessor::predicate_value(int predicate, const std::vector<int>& args) const {
  key_.symbol = predicate;
  key_.args = args;
  const FactInfo info = task_.find_fact(key_);
  switch (info.kind) {
    case FactInfo::Kind::StaticTrue:
      return true;
    case FactInfo::Kind::State:
      return state_.atom(info.atom);
    case FactInfo::Kind::StaticFalse:
      return false;
  }
  return false;
}

bool PackedStateAccessor::fluent_value(int function, const std::vector<int>& args,
                                       double& value) const {
  key_.symbol = function;
  key_.args = args;
  auto it = task_.functions.find(key_);
  if (it == task_.functions.end()) return false;
  value = it->second.kind == FluentInfo::Kind::State ? state_.value(it->second.fluent)
                                                     : it->second.value;
  return true;
}

void PackedStateAccessor::for_each_true_atom(
    const std::function<void(int predicate, const std::vector<int>& args)>& visit) const {
  for (const auto& [name, info] : index_.facts) {
    if (info.kind == FactInfo::Kind::StaticTrue ||
        (info.kind == FactInfo::Kind::State && state_.atom(info.atom))) {
      visit(name.symbol, name.args);
    }
  }
}

void PackedStateAccessor::for_each_fluent(
    const std::function<void(int function, const std::vector<int>& args, double value)>& visit)
    const {
  for (const auto& [name, info] : index_.functions) {
    visit(name.symbol, name.args,
          info.kind == FluentInfo::Kind::State ? state_.value(info.fluent) : info.value);
  }
}

}  // namespace attache::symbolic
