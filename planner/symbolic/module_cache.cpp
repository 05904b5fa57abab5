#include "planner/symbolic/module_cache.h"

#include <cstring>

namespace attache::symbolic {

MemoizingModuleOracle::MemoizingModuleOracle(const GroundTask& task, ModuleRuntime& runtime,
                                             bool memoize)
    : task_(task), runtime_(runtime), memoize_(memoize), index_(task), accessor_(task, index_) {
  const int num_modules = static_cast<int>(runtime.domain().modules.size());
  cacheable_.assign(num_modules, 0);
  for (int m = 0; m < num_modules; ++m) cacheable_[m] = runtime.cacheable(m) ? 1 : 0;
  counters_.assign(num_modules, {});
  warned_.assign(num_modules, 0);
  roots_.assign(task.module_calls.size() * 2, -1);
  whole_state_.assign(task.module_calls.size() * 2, 0);
}

bool MemoizingModuleOracle::supports_relaxed(ModuleCallId call) const {
  return runtime_.supports_relaxed(task_.module_calls[call].module);
}

double MemoizingModuleOracle::module_seconds() const {
  double s = 0.0;
  for (const ModuleCallCounters& c : counters_) s += c.seconds;
  return s;
}

std::vector<std::string> MemoizingModuleOracle::take_warnings() {
  std::vector<std::string> out;
  out.swap(warnings_);
  return out;
}

void MemoizingModuleOracle::note_failure(int module, const std::string& error) {
  ++counters_[module].failures;
  if (!warned_[module]) {
    warned_[module] = 1;
    warnings_.push_back(error +
                        " (counted as false; further failures of this module are only "
                        "counted)");
  }
}

MemoizingModuleOracle::Location MemoizingModuleOracle::locate(const StateRead& r) const {
  Location l;
  GroundName n{r.symbol, r.args};
  if (r.kind == StateRead::Kind::Predicate) {
    const FactInfo f = task_.find_fact(n);
    if (f.kind == FactInfo::Kind::State) {
      l.kind = Location::Kind::Atom;
      l.index = f.atom;
    } else {
      l.constant = f.kind == FactInfo::Kind::StaticTrue ? 1.0 : 0.0;
    }
  } else {
    const FluentInfo f = task_.find_function(n);
    if (f.kind == FluentInfo::Kind::State) {
      l.kind = Location::Kind::Fluent;
      l.index = f.fluent;
    } else {
      l.constant = f.value;
    }
  }
  return l;
}

double MemoizingModuleOracle::read(const Location& l, const StateView& s) const {
  switch (l.kind) {
    case Location::Kind::Atom:
      return s.atom(l.index) ? 1.0 : 0.0;
    case Location::Kind::Fluent:
      return s.value(l.index);
    case Location::Kind::Constant:
      return l.constant;
  }
  return 0.0;
}

std::string MemoizingModuleOracle::whole_state_key(ModuleCallId call, int relaxed,
                                                   const StateView& s) const {
  const int words = s.layout().words;
  std::string key(sizeof(std::int32_t) * 2 + sizeof(Word) * std::size_t(words), '\0');
  const std::int32_t head[2] = {call, relaxed};
  std::memcpy(&key[0], head, sizeof head);
  if (words > 0) std::memcpy(&key[sizeof head], s.data(), sizeof(Word) * std::size_t(words));
  return key;
}

bool MemoizingModuleOracle::lookup(ModuleCallId call, int relaxed, const StateView& s,
                                   Result* out) {
  const std::size_t slot = std::size_t(call) * 2 + (relaxed != 0);
  if (whole_state_[slot]) {
    auto it = whole_.find(whole_state_key(call, relaxed, s));
    if (it == whole_.end()) return false;
    *out = it->second;
    return true;
  }
  std::int32_t n = roots_[slot];
  while (n >= 0) {
    const Node& node = nodes_[n];
    if (node.leaf) {
      out->cost = node.cost;
      out->apply = node.apply;
      out->written.clear();
      if (node.values >= 0) {
        const std::size_t k = task_.module_calls[call].written.size();
        out->written.assign(values_.begin() + node.values, values_.begin() + node.values + k);
      }
      return true;
    }
    const double v = read(node.where, s);
    std::int32_t next = -1;
    for (const auto& [value, child] : node.children) {
      if (value == v || (v != v && value != value)) {
        next = child;
        break;
      }
    }
    n = next;
  }
  return false;
}

void MemoizingModuleOracle::store(ModuleCallId call, int relaxed, const StateView& s,
                                  const ReadSet& reads, const Result& result) {
  const std::size_t slot = std::size_t(call) * 2 + (relaxed != 0);
  if (reads.depends_on_whole_state()) {
    whole_state_[slot] = 1;
    if (whole_.emplace(whole_state_key(call, relaxed, s), result).second) ++cached_results_;
    return;
  }
  if (whole_state_[slot]) return;  // an earlier call of this module read the whole state
  // Resolve the reads first; a value that does not match the state means the read set cannot key
  // this result (e.g. a written value the applier could not take from the state).
  std::vector<Location> where;
  where.reserve(reads.reads.size());
  for (const StateRead& r : reads.reads) {
    where.push_back(locate(r));
    const double v = read(where.back(), s);
    if (!(v == r.value)) return;
  }
  auto make_leaf = [&]() {
    Node leaf;
    leaf.leaf = true;
    leaf.cost = result.cost;
    leaf.apply = result.apply;
    if (!result.written.empty()) {
      leaf.values = static_cast<std::int32_t>(values_.size());
      values_.insert(values_.end(), result.written.begin(), result.written.end());
    }
    nodes_.push_back(std::move(leaf));
    ++cached_results_;
    return static_cast<std::int32_t>(nodes_.size()) - 1;
  };
  auto make_test = [&](std::size_t i) {
    Node t;
    t.where = where[i];
    nodes_.push_back(std::move(t));
    return static_cast<std::int32_t>(nodes_.size()) - 1;
  };
  auto make_node = [&](std::size_t i) { return i == where.size() ? make_leaf() : make_test(i); };
  if (roots_[slot] < 0) {
    roots_[slot] = make_node(0);
    if (where.empty()) return;
  }
  std::int32_t n = roots_[slot];
  for (std::size_t i = 0;; ++i) {
    if (nodes_[n].leaf) return;  // already stored (or the module read less this time)
    if (i == where.size() || !(nodes_[n].where == where[i])) return;  // not deterministic
    const double v = reads.reads[i].value;
    std::int32_t next = -1;
    for (const auto& [value, child] : nodes_[n].children) {
      if (value == v) next = child;
    }
    if (next < 0) {
      const std::int32_t child = make_node(i + 1);
      nodes_[n].children.emplace_back(v, child);
      next = child;
      if (i + 1 == where.size()) return;
    }
    n = next;
  }
}

double MemoizingModuleOracle::evaluate(ModuleCallId call, const StateView& state, int relaxed) {
  const GroundModuleCall& gc = task_.module_calls[call];
  ModuleCallCounters& c = counters_[gc.module];
  ++c.lookups;
  const bool use_cache = memoize_ && cacheable_[gc.module];
  Result r;
  if (use_cache && lookup(call, relaxed, state, &r)) {
    ++c.cache_hits;
    return r.cost;
  }
  accessor_.set_state(state);
  const CheckResult res = runtime_.check(gc.module, gc.args, accessor_, relaxed);
  ++c.calls;
  c.seconds += res.seconds;
  if (res.status != ModuleCallStatus::Ok) {
    note_failure(gc.module, res.error);
    return kInfinity;
  }
  r.cost = res.cost;
  if (use_cache) store(call, relaxed, state, res.reads, r);
  return res.cost;
}

bool MemoizingModuleOracle::apply_effect(ModuleCallId call, const StateView& state,
                                         std::vector<double>& written) {
  const GroundModuleCall& gc = task_.module_calls[call];
  ModuleCallCounters& c = counters_[gc.module];
  ++c.lookups;
  const bool use_cache = memoize_ && cacheable_[gc.module];
  Result r;
  if (use_cache && lookup(call, 0, state, &r)) {
    ++c.cache_hits;
    if (r.apply) written = r.written;
    return r.apply;
  }
  accessor_.set_state(state);
  const EffectResult res = runtime_.apply_effect(gc.module, gc.args, accessor_, written);
  ++c.calls;
  c.seconds += res.seconds;
  if (res.status != ModuleCallStatus::Ok) {
    note_failure(gc.module, res.error);
    return false;
  }
  r.apply = res.apply;
  if (res.apply) r.written = written;
  if (use_cache) store(call, 0, state, res.reads, r);
  return res.apply;
}

}  // namespace attache::symbolic
