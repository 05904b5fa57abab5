#include "planner/symbolic/planner.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

#include "core/error.h"
#include "planner/symbolic/eager_search.h"
#include "planner/symbolic/ff_heuristic.h"
#include "planner/symbolic/grounder.h"
#include "planner/symbolic/lazy_search.h"
#include "planner/symbolic/module_cache.h"
#include "planner/symbolic/module_runtime.h"
#include "planner/symbolic/packed_state_accessor.h"
#include "planner/symbolic/pair_filtered_heuristic.h"
#include "planner/symbolic/successor_generator.h"

namespace attache::symbolic {

namespace {

constexpr std::size_t kBytesPerKilobyte = 1024;
constexpr double kPlainActionDuration = 1.0;
// Plan costs closer than this are equal (durations are printed with three decimals).
constexpr double kCostEpsilon = 1e-6;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Runs one search configuration; fills status, plan operators and statistics.
struct SearchRun {
  SearchStatus status = SearchStatus::Unsolvable;
  std::vector<OperatorId> plan;
  SearchStatistics stats;
  std::string name;
  std::int64_t solving_expanded = 0;  ///< expansions of the search that gave `status`
};

SearchRun run_search(const GroundTask& task, const SuccessorGenerator& gen, ModuleOracle* oracle,
                     const SearchLimits& limits, SearchAlgorithm algorithm, double weight,
                     bool preferred, bool with_goalcount, HeuristicCost cost_type, bool pair_check,
                     bool novelty = false, bool defer_non_preferred = false,
                     bool defer_preferred = false, bool lookahead = false) {
  FFHeuristic ff(task, cost_type, oracle);
  GoalCountHeuristic gc(task);
  std::unique_ptr<PairFilteredHeuristic> filtered;
  std::vector<Heuristic*> hs{&ff};
  if (pair_check) {
    filtered = std::make_unique<PairFilteredHeuristic>(ff, task);
    hs[0] = filtered.get();
  }
  if (with_goalcount) hs.push_back(&gc);
  std::unique_ptr<SearchEngine> engine;
  SearchRun run;
  if (algorithm == SearchAlgorithm::LazyGreedy) {
    LazySearchOptions o;
    o.heuristics = hs;
    o.preferred_operators = preferred;
    engine = std::make_unique<LazySearch>(task, gen, oracle, limits, o);
    run.name = "lazy-gbfs";
  } else {
    EagerSearchOptions o;
    o.heuristics = hs;
    o.preferred_operators = preferred;
    o.novelty_list = novelty && algorithm == SearchAlgorithm::EagerGreedy;
    o.defer_non_preferred = defer_non_preferred && algorithm == SearchAlgorithm::EagerGreedy;
    o.defer_preferred = o.defer_non_preferred && defer_preferred;
    o.lookahead = lookahead && algorithm == SearchAlgorithm::EagerGreedy;
    if (algorithm == SearchAlgorithm::WeightedAStar) {
      o.weight = weight;
      char buf[64];
      std::snprintf(buf, sizeof buf, "wastar:%g", weight);
      run.name = buf;
    } else {
      run.name = "gbfs";
    }
    engine = std::make_unique<EagerSearch>(task, gen, oracle, limits, o);
  }
  const char* ff_name = cost_type == HeuristicCost::One ? "ff-unit" : "ff";
  if (with_goalcount) {
    run.name +=
        std::string("(") + ff_name + (preferred ? ",goalcount)" : ",goalcount,no-preferred)");
  } else if (cost_type == HeuristicCost::One) {
    run.name += "(ff-unit)";
  }
  if (novelty && algorithm == SearchAlgorithm::EagerGreedy) run.name += "+novelty";
  if (defer_non_preferred && algorithm == SearchAlgorithm::EagerGreedy) {
    run.name += defer_preferred ? "+deferred(all)" : "+deferred";
  }
  if (lookahead && algorithm == SearchAlgorithm::EagerGreedy) run.name += "+lookahead";
  run.status = engine->run();
  run.plan = engine->plan();
  run.stats = engine->statistics();
  run.solving_expanded = run.stats.expanded;
  return run;
}

void add(SearchStatistics& a, const SearchStatistics& b) {
  a.expanded += b.expanded;
  a.generated += b.generated;
  a.evaluated += b.evaluated;
  a.heuristic_calls += b.heuristic_calls;
  a.dead_ends += b.dead_ends;
  a.reopened += b.reopened;
  a.registered_states += b.registered_states;
  a.rejected_by_conditions += b.rejected_by_conditions;
  a.retired_heuristics += b.retired_heuristics;
  a.deferred += b.deferred;
  a.lookahead_states += b.lookahead_states;
  a.lookahead_steps += b.lookahead_steps;
  a.search_seconds += b.search_seconds;
}

/// Replays the plan to get durations and costs in the states the steps are applied in.
void timeline(const GroundTask& task, ModuleOracle* oracle, const std::vector<OperatorId>& ops,
              PlanResult& r) {
  StateLayout layout(task);
  StateBuffer state = make_initial_state(task, &layout);
  StateBuffer next(&layout);
  OperatorApplier applier(task, layout, oracle);
  double t = 0.0;
  r.cost = 0.0;
  for (OperatorId o : ops) {
    const GroundOperator& op = task.operators[o];
    AppliedStep step;
    // The search applied exactly these operators from the initial state, so this cannot fail
    // unless a module is not deterministic; the step is still reported then.
    if (applier.apply(op, state.view(), next, &step)) state.assign(next.data());
    if (op.artificial) continue;
    PlannedStep s;
    s.op = o;
    s.schema = op.schema;
    s.args = op.args;
    s.name = op.name;
    s.durative = op.durative;
    s.start = t;
    s.duration = op.durative ? step.duration : kPlainActionDuration;
    t += s.duration;
    r.cost += step.cost;
    r.steps.push_back(std::move(s));
  }
  r.makespan = t;
}

/// True when every operator costs the same: a unit-cost search then is the cost-sensitive one.
bool unit_costs(const GroundTask& task) {
  if (task.cost_kind == CostKind::Unit) return true;
  if (!task.constant_costs) return false;
  double first = -1.0;
  for (const GroundOperator& op : task.operators) {
    if (op.artificial) continue;
    const double c = op.cost.constant_value();
    if (first < 0) first = c;
    if (c != first) return false;
  }
  return true;
}

/// The configuration of `options` (one search, or the portfolio's search and restart) with the
/// given heuristic cost type, within `limits` counted from `t0`.
SearchRun run_configuration(const GroundTask& task, const SuccessorGenerator& generator,
                            ModuleOracle* oracle, const PlannerOptions& options,
                            const SearchLimits& base, std::chrono::steady_clock::time_point t0,
                            HeuristicCost cost_type, bool eager_restart) {
  auto remaining = [&](double spent) {
    return base.time_limit_seconds > 0 ? std::max(base.time_limit_seconds - spent, 1e-3) : 0.0;
  };
  SearchLimits limits = base;
  limits.time_limit_seconds = remaining(seconds_since(t0));
  const bool restart =
      options.algorithm == SearchAlgorithm::LazyGreedy && options.restart_after_expansions > 0;
  if (restart && (limits.node_limit <= 0 || limits.node_limit > options.restart_after_expansions)) {
    limits.node_limit = options.restart_after_expansions;
  }
  // The caller's stall limit (base.stall_limit) bounds every search; the restart's own stall
  // trigger may only make the first search stop earlier. Overwriting it dropped the caller's
  // limit from the first search, and restart_stall_expansions = 0 then meant no limit at all.
  const bool restart_stall =
      restart && options.restart_stall_expansions > 0 &&
      (base.stall_limit <= 0 || options.restart_stall_expansions < base.stall_limit);
  if (restart_stall) limits.stall_limit = options.restart_stall_expansions;
  SearchRun run = run_search(task, generator, oracle, limits, options.algorithm, options.weight,
                             options.preferred_operators, options.goal_count, cost_type,
                             options.pair_dead_end_check, options.novelty_list);
  // A stop before the expansion budget is a stall; when the stall limit was the caller's, the
  // caller's limit ended the run (as with base.node_limit) and nothing restarts.
  const bool caller_stall_stop = !restart_stall && base.stall_limit > 0 &&
                                 run.status == SearchStatus::NodeLimit &&
                                 (limits.node_limit <= 0 || run.stats.expanded < limits.node_limit);
  if (restart && run.status == SearchStatus::NodeLimit && !caller_stall_stop &&
      (base.node_limit <= 0 || run.stats.expanded < base.node_limit)) {
    // The first configuration stalled: search again without the preferred-operator queues,
    // which are what holds greedy search in a deep local minimum, with the rest of the budget.
    // With eager_restart (unit-cost search on a task with varied costs), and when the first
    // search dropped the goal count because most states were dead ends, the second search is
    // eager GBFS with the preferred operators: it evaluates every successor before queueing
    // it, where lazy search queues them under the parent's value and then pops long runs of
    // dead ends or plateau states (crew planning p16: lazy FF + goal count does not solve it in
    // 230 000 expansions, eager in about 100; transport p24: 1 400; peg solitaire p29, where
    // half of the evaluated boards are dead ends: lazy FF alone not in 200 000, eager FF + goal
    // count in 22 000).
    const bool dead_end_heavy = run.stats.retired_heuristics > 0;
    // After a plateau stall (not a dead-end-heavy search) the restart alternates the novelty list
    // and evaluates its successors only when they are popped (with plateau_defer_preferred; else
    // only the non-preferred ones): it then explores far more states per FF evaluation
    // (transport p27: 94 000 evaluations and 28 s of CPU with the preferred ones evaluated
    // first, instead of 174 000 and 42 s evaluating all; ~25 successors per expansion; p28:
    // 30 000 evaluations deferring all, 81 000 deferring the non-preferred).
    const bool plateau = options.plateau_restart && !dead_end_heavy;
    const bool novelty = options.novelty_list || plateau;
    SearchLimits second = base;
    second.time_limit_seconds = remaining(seconds_since(t0));
    if (second.node_limit > 0) second.node_limit -= run.stats.expanded;
    const SearchRun again =
        eager_restart || dead_end_heavy
            ? run_search(task, generator, oracle, second, SearchAlgorithm::EagerGreedy,
                         options.weight, true, options.goal_count, cost_type,
                         options.pair_dead_end_check, novelty, plateau,
                         plateau && options.plateau_defer_preferred,
                         plateau && options.plateau_lookahead)
            : run_search(task, generator, oracle, second, SearchAlgorithm::LazyGreedy,
                         options.weight, false, options.goal_count, cost_type,
                         options.pair_dead_end_check);
    add(run.stats, again.stats);
    run.solving_expanded = again.stats.expanded;
    run.stats.restarts = 1;
    run.status = again.status;
    run.plan = again.plan;
    run.name += " then " + again.name;
  }
  return run;
}

}  // namespace

void parse_search_algorithm(const std::string& text_in, PlannerOptions& o) {
  if (text_in == "portfolio" || text_in == "portfolio(novelty)") {
    const PlannerOptions defaults;
    o.algorithm = defaults.algorithm;
    o.preferred_operators = defaults.preferred_operators;
    o.goal_count = defaults.goal_count;
    o.restart_after_expansions = defaults.restart_after_expansions;
    o.restart_stall_expansions = defaults.restart_stall_expansions;
    o.distance_first = true;
    o.pair_dead_end_check = true;
    o.plateau_restart = true;
    o.novelty_list = text_in != "portfolio";
    return;
  }
  std::string text = text_in;
  bool goal_count = false;
  bool novelty = false;
  const std::size_t paren = text.find('(');
  if (paren != std::string::npos) {
    std::string hs = text.substr(paren);
    const std::string kNovelty = ",novelty)";
    if (hs.size() > kNovelty.size() &&
        hs.compare(hs.size() - kNovelty.size(), kNovelty.size(), kNovelty) == 0 &&
        text.rfind("gbfs(", 0) == 0) {
      novelty = true;
      hs = hs.substr(0, hs.size() - kNovelty.size()) + ")";
    }
    if (hs == "(ff,goalcount)") {
      goal_count = true;
    } else if (hs != "(ff)") {
      throw UsageError("--search: unknown heuristics '" + text.substr(paren) +
                       "' (expected (ff) or (ff,goalcount), e.g. lazy-gbfs(ff,goalcount); gbfs "
                       "also takes (ff,novelty) and (ff,goalcount,novelty))");
    }
    text = text.substr(0, paren);
  }
  if (text == "lazy-gbfs") {
    o.algorithm = SearchAlgorithm::LazyGreedy;
  } else if (text == "gbfs") {
    o.algorithm = SearchAlgorithm::EagerGreedy;
  } else if (text.rfind("wastar:", 0) == 0) {
    const std::string w = text.substr(7);
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(w, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != w.size() || !(v > 0.0) || !(v < kInfinity)) {
      throw UsageError("--search wastar:W needs a positive weight W, got '" + w + "'");
    }
    o.algorithm = SearchAlgorithm::WeightedAStar;
    o.weight = v;
  } else {
    throw UsageError("--search: unknown algorithm '" + text_in +
                     "' (expected portfolio, lazy-gbfs, gbfs or wastar:W, the last three "
                     "optionally with (ff,goalcount))");
  }
  o.goal_count = goal_count;
  o.novelty_list = novelty;
  o.preferred_operators = true;
  o.restart_after_expansions = 0;
  o.distance_first = false;
  o.pair_dead_end_check = false;
  o.plateau_restart = false;
}

std::size_t peak_memory_bytes() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) {
      std::istringstream in(line.substr(6));
      std::size_t kb = 0;
      in >> kb;
      return kb * kBytesPerKilobyte;
    }
  }
  return 0;
}

PlanResult plan_ground(const Domain& domain, const Problem& problem, const GroundTask& task,
                       const PlannerOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  PlanResult r;
  r.cost_kind = task.cost_kind;
  std::unique_ptr<ModuleRuntime> runtime;
  std::unique_ptr<MemoizingModuleOracle> oracle;
  if (!domain.modules.empty() || !problem.module_options.empty() ||
      !problem.module_exit_options.empty()) {
    runtime = std::make_unique<ModuleRuntime>(domain, problem, options.module_path);
    runtime->init();
    oracle = std::make_unique<MemoizingModuleOracle>(task, *runtime, options.memoize_modules);
  }
  const SuccessorGenerator generator(task);

  auto remaining = [&](double spent) {
    return options.limits.time_limit_seconds > 0
               ? std::max(options.limits.time_limit_seconds - spent, 1e-3)
               : 0.0;
  };
  // Cost-sensitive greedy search is slow to find any plan when action costs differ widely
  // (durations 1 to 1440 in crew planning: the heuristic prefers cheap actions that lead into
  // dead ends), so on such tasks the portfolio first searches with unit costs — LAMA's first
  // iteration — and then spends a bounded effort on a cost-sensitive search for a cheaper plan.
  const bool distance_first = options.distance_first && !unit_costs(task);
  SearchRun run = run_configuration(task, generator, oracle.get(), options, options.limits, t0,
                                    distance_first ? HeuristicCost::One : HeuristicCost::PlusOne,
                                    distance_first);
  r.search = run.stats;
  r.solving_expanded = run.solving_expanded;
  r.status = run.status;
  r.algorithm = run.name;
  if (r.status == SearchStatus::Solved) timeline(task, oracle.get(), run.plan, r);
  // After a restart the plan came from a search that greedy lazy search could not do, and a
  // cost-sensitive lazy greedy search is what stalled: no restarted TFD/M instance ever got a
  // cheaper plan from it (transport p24-p30, 8 000 expansions on p28), so by default the first
  // plan stands.
  const bool improve_plan = run.stats.restarts == 0 || options.improve_after_restart;
  if (distance_first && r.status == SearchStatus::Solved && improve_plan) {
    SearchLimits improve = options.limits;
    improve.time_limit_seconds = remaining(seconds_since(t0));
    // In proportion to the effort of the search that found the plan: a stalled first search's
    // expansions say nothing about how hard a cheaper plan is to find (transport p24-p30: the
    // improvement spent a third of the run and never found one).
    improve.node_limit = std::max<std::int64_t>(
        options.improve_min_expansions,
        static_cast<std::int64_t>(options.improve_fraction *
                                  static_cast<double>(run.solving_expanded)));
    if (options.limits.node_limit > 0) {
      improve.node_limit =
          std::min(improve.node_limit, options.limits.node_limit - r.search.expanded);
    }
    const bool cancelled = options.limits.cancel != nullptr && options.limits.cancel->cancelled();
    if (improve.node_limit > 0 && !cancelled &&
        (options.limits.time_limit_seconds <= 0 ||
         seconds_since(t0) < options.limits.time_limit_seconds)) {
      r.improvement_node_limit = improve.node_limit;
      const SearchRun better = run_search(
          task, generator, oracle.get(), improve, SearchAlgorithm::LazyGreedy, options.weight, true,
          options.goal_count, HeuristicCost::PlusOne, options.pair_dead_end_check);
      add(r.search, better.stats);
      PlanResult candidate;
      if (better.status == SearchStatus::Solved) {
        timeline(task, oracle.get(), better.plan, candidate);
      }
      if (better.status == SearchStatus::Solved && candidate.cost < r.cost - kCostEpsilon) {
        r.steps = std::move(candidate.steps);
        r.cost = candidate.cost;
        r.makespan = candidate.makespan;
        r.algorithm = run.name + ", improved by " + better.name;
      } else {
        r.algorithm = run.name + " (" + better.name + " found no cheaper plan)";
      }
    }
  }

  if (runtime != nullptr) {
    std::vector<ExitPlanStep> exit_plan;
    for (const PlannedStep& s : r.steps)
      exit_plan.push_back({s.schema, s.args, s.start, s.duration});
    StateLayout layout(task);
    StateBuffer init = make_initial_state(task, &layout);
    TaskFactIndex index(task);
    PackedStateAccessor accessor(task, index);
    accessor.set_state(init.view());
    for (std::string& m : runtime->exit(exit_plan, accessor)) r.warnings.push_back(std::move(m));
    for (std::string& w : oracle->take_warnings()) r.warnings.push_back(std::move(w));
    for (std::size_t m = 0; m < domain.modules.size(); ++m) {
      const ModuleCallCounters& c = oracle->counters(static_cast<int>(m));
      ModuleReport rep;
      rep.name = domain.modules[m].name;
      rep.library = runtime->library_path(static_cast<int>(m));
      rep.lookups = c.lookups;
      rep.calls = c.calls;
      rep.cache_hits = c.cache_hits;
      rep.failures = c.failures;
      rep.seconds = c.seconds;
      r.modules.push_back(std::move(rep));
    }
    r.module_seconds = oracle->module_seconds();
  }
  r.search_seconds = std::max(0.0, r.search.search_seconds - r.module_seconds);
  r.total_seconds = seconds_since(t0);
  r.peak_memory_bytes = peak_memory_bytes();
  return r;
}

PlanResult plan(const Domain& domain, const Problem& problem, const PlannerOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<Warning> warnings;
  GroundingStats gstats;
  GroundTask task;
  const GroundingStatus grounded =
      ground(domain, problem, warnings,
             GroundingLimits::from_now(options.limits.time_limit_seconds, options.limits.cancel),
             task, &gstats);
  const double grounding = seconds_since(t0);
  if (grounded != GroundingStatus::Complete) {
    // No search, no module init/exit: the task was never complete enough to plan on.
    PlanResult r;
    r.status =
        grounded == GroundingStatus::Cancelled ? SearchStatus::Cancelled : SearchStatus::TimedOut;
    r.algorithm = "grounding";
    r.grounding = gstats;
    r.grounding_seconds = grounding;
    r.total_seconds = grounding;
    r.peak_memory_bytes = peak_memory_bytes();
    for (const Warning& w : warnings) r.warnings.push_back(w.str());
    r.warnings.push_back(std::string("grounding ") + to_string(grounded) + " after " +
                         std::to_string(grounding) + " s; no search was run");
    return r;
  }
  PlannerOptions rest = options;
  if (options.limits.time_limit_seconds > 0) {
    rest.limits.time_limit_seconds = std::max(options.limits.time_limit_seconds - grounding, 1e-3);
  }
  PlanResult r = plan_ground(domain, problem, task, rest);
  r.grounding = gstats;
  r.grounding_seconds = grounding;
  r.total_seconds += grounding;
  std::vector<std::string> all;
  for (const Warning& w : warnings) all.push_back(w.str());
  for (std::string& w : r.warnings) all.push_back(std::move(w));
  r.warnings = std::move(all);
  return r;
}

std::string format_ipc_plan(const PlanResult& result) {
  std::string out;
  char buf[64];
  for (const PlannedStep& s : result.steps) {
    std::snprintf(buf, sizeof buf, "%.3f: ", s.start);
    out += buf;
    out += s.name;
    std::snprintf(buf, sizeof buf, " [%.3f]\n", s.duration);
    out += buf;
  }
  return out;
}

}  // namespace attache::symbolic
