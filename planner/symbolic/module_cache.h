#pragma once
// The search's ModuleOracle over the module runtime (planner/symbolic/module_runtime.h), with
// memoization. TFD/M leaves caching to each module; here the planner remembers every result keyed
// by the ground module call (module + arguments), the relaxed flag and exactly the state values
// the module read through the callbacks during the call that produced it.
//
// Per ground call the cache is a decision tree over those reads: a deterministic module that has
// read the same values so far makes the same next read, so a lookup re-reads the first recorded
// location in the current state, follows the branch of its value, and so on until it reaches a
// stored result (a hit) or a value never seen (a miss: the module is called and its reads extend
// the tree). A module that asked for the whole state is keyed by the whole packed state instead.
// Modules flagged ATTACHE_MODULE_NO_CACHE, calls that failed, and reads that contradict the tree
// (a module that is not deterministic) are never cached.

#include <string>
#include <unordered_map>
#include <vector>

#include "planner/symbolic/module_oracle.h"
#include "planner/symbolic/module_runtime.h"
#include "planner/symbolic/packed_state_accessor.h"
#include "planner/symbolic/task.h"

namespace attache::symbolic {

/// Per-module counters of one planning run (declared module = Domain::modules index).
struct ModuleCallCounters {
  long lookups = 0;      ///< evaluations the search asked for
  long cache_hits = 0;   ///< answered from the cache without calling the module
  long calls = 0;        ///< actual module calls
  long failures = 0;     ///< calls that threw or returned a bad result (treated as false)
  double seconds = 0.0;  ///< time spent inside the module
};

class MemoizingModuleOracle final : public ModuleOracle {
 public:
  /// `task` and `runtime` must outlive the oracle. `memoize` = false calls the module every time
  /// (statistics are still kept). Not thread-safe.
  MemoizingModuleOracle(const GroundTask& task, ModuleRuntime& runtime, bool memoize = true);

  double evaluate(ModuleCallId call, const StateView& state, int relaxed) override;
  bool apply_effect(ModuleCallId call, const StateView& state,
                    std::vector<double>& written) override;
  bool supports_relaxed(ModuleCallId call) const override;

  /// Counters of declared module `module`.
  const ModuleCallCounters& counters(int module) const { return counters_[module]; }
  /// Seconds spent inside modules, all together.
  double module_seconds() const;
  /// Messages about failing modules (one per module, at its first failure); cleared by the call.
  std::vector<std::string> take_warnings();
  /// Number of stored results (tree leaves and whole-state entries).
  long cached_results() const { return cached_results_; }

 private:
  /// Where a read value lives in a packed state.
  struct Location {
    enum class Kind : std::uint8_t { Atom, Fluent, Constant };
    Kind kind = Kind::Constant;
    std::int32_t index = 0;
    double constant = 0.0;
    bool operator==(const Location& o) const {
      return kind == o.kind && index == o.index && constant == o.constant;
    }
  };
  /// A tree node: a test of `where` (leaf == false) or a stored result.
  struct Node {
    bool leaf = false;
    Location where;
    std::vector<std::pair<double, std::int32_t>> children;  ///< value -> node
    double cost = 0.0;                                      ///< checkers/cost modules
    bool apply = false;                                     ///< effect modules
    std::int32_t values = -1;  ///< effect modules: offset of the written values in values_
  };
  struct Result {
    double cost = 0.0;
    bool apply = false;
    std::vector<double> written;
  };

  Location locate(const StateRead& r) const;
  double read(const Location& l, const StateView& s) const;
  /// Cached result of (call, relaxed) in `s`, or null.
  bool lookup(ModuleCallId call, int relaxed, const StateView& s, Result* out);
  void store(ModuleCallId call, int relaxed, const StateView& s, const ReadSet& reads,
             const Result& result);
  std::string whole_state_key(ModuleCallId call, int relaxed, const StateView& s) const;
  void note_failure(int module, const std::string& error);

  const GroundTask& task_;
  ModuleRuntime& runtime_;
  bool memoize_;
  TaskFactIndex index_;
  PackedStateAccessor accessor_;
  std::vector<char> cacheable_;  ///< per declared module
  std::vector<ModuleCallCounters> counters_;
  std::vector<char> warned_;
  std::vector<std::string> warnings_;
  /// Root node per (call, relaxed != 0); -1 = nothing stored yet.
  std::vector<std::int32_t> roots_;
  std::vector<char> whole_state_;  ///< per (call, relaxed): results keyed by the whole state
  std::vector<Node> nodes_;
  std::vector<double> values_;
  std::unordered_map<std::string, Result> whole_;
  long cached_results_ = 0;
};

}  // namespace attache::symbolic
