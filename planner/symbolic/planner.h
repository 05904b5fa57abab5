#pragma once
// The symbolic planner's entry point: grounds a parsed PDDL/M task, loads its modules, runs one of
// the search engines and returns the plan (with sequential start times and durations) together
// with every statistic the CLI, the GUI and the benchmarks report.
//
//   std::vector<Warning> w;
//   Domain d = parse_domain_file("domain.pddl", w);
//   Problem p = parse_problem_file("problem.pddl", d, w);
//   PlannerOptions o;                       // "portfolio": lazy GBFS, FF + goal count
//   o.limits.time_limit_seconds = 60;
//   PlanResult r = plan(d, p, o);
//   if (r.status == SearchStatus::Solved) std::cout << format_ipc_plan(r);

#include <cstddef>
#include <string>
#include <vector>

#include "planner/symbolic/module_loader.h"
#include "planner/symbolic/pddl_ast.h"
#include "planner/symbolic/search_common.h"
#include "planner/symbolic/task.h"

namespace attache::symbolic {

enum class SearchAlgorithm {
  LazyGreedy,     ///< "lazy-gbfs": deferred evaluation, FF + preferred operators
  EagerGreedy,    ///< "gbfs": eager greedy best-first, FF + preferred operators
  WeightedAStar,  ///< "wastar:W": eager weighted A* with f = g + W·h_FF, reopening
};

/// Expansions after which the default configuration gives up on its first search and restarts.
constexpr std::int64_t kDefaultRestartAfterExpansions = 20000;
/// ... or once it has not improved its best FF value for this many expansions. Above every
/// stall of a first search that then found a plan in the IPC and TFD/M sets (longest: IPC
/// driverlog p12, 9 732 expansions at one value before its goal); transport p28 stalls from
/// expansion 1 874 on.
constexpr std::int64_t kDefaultRestartStallExpansions = 12000;

/// Defaults are the "portfolio" configuration without distance_first: lazy GBFS alternating FF
/// and the goal count with preferred operators, restarting after kDefaultRestartAfterExpansions
/// expansions (or a stall) without preferred operators — or, on tasks with varied costs or many
/// dead ends, as an eager GBFS (restart_after_expansions below).
struct PlannerOptions {
  SearchAlgorithm algorithm = SearchAlgorithm::LazyGreedy;
  double weight = 5.0;  ///< WeightedAStar only
  bool preferred_operators = true;
  /// Alternate the FF heuristic with the goal count (one regular and one preferred-operator
  /// queue each, as Fast Downward's lazy_greedy([ff, goalcount], preferred=[ff])): the goal
  /// count keeps making progress where FF's relaxed plans lead into long plateaus (visitall).
  bool goal_count = true;
  /// Lazy GBFS only: when the first search has expanded this many states without a solution,
  /// start again with the same heuristics but without preferred operators (the helpful actions
  /// are what keeps greedy search in a deep local minimum, e.g. depot p05), with what is left of
  /// the limits. If the first search dropped the goal count for dead ends
  /// (LazySearchOptions::retire_dead_end_fraction), the restart is eager GBFS with the same
  /// heuristics and the preferred operators instead: evaluating successors before queueing
  /// them keeps the dead ends out of the open lists (peg solitaire p29). 0 disables.
  std::int64_t restart_after_expansions = kDefaultRestartAfterExpansions;
  /// The first search also restarts after this many expansions without a better FF value
  /// (0: only restart_after_expansions counts). Only with restart_after_expansions > 0. A
  /// caller's limits.stall_limit still bounds every search: when it is not above this value, it
  /// is what stops the first search, and the run ends with NodeLimit instead of restarting.
  std::int64_t restart_stall_expansions = kDefaultRestartStallExpansions;
  /// When operator costs differ (durations, :metric costs): search first with unit-cost FF
  /// (LAMA's first iteration: cost-sensitive greedy search finds plans far later, e.g. crew
  /// planning), then run one cost-sensitive lazy GBFS (FF with cost + 1, same heuristics and
  /// preferred operators, no restart) for at most max(improve_min_expansions,
  /// improve_fraction × the expansions of the search that found the plan — the restart's when
  /// the first search stalled, not the stalled search's too) and the remaining time, and keep
  /// its plan if it is cheaper. The first plan is never lost to the second search's limits.
  /// Off by default: the integrated planner, whose module calls are geometric checks, keeps one
  /// search; parse_search_algorithm("portfolio") (the CLI's default) turns it on.
  bool distance_first = false;
  /// Let the FF heuristic of every search also declare dead ends that the delete relaxation
  /// misses but pair reachability finds (planner/symbolic/pair_reachability.h; crew planning
  /// p18: 282 expansions with the portfolio instead of none solved in 220 000). Sound: no solvable
  /// state is pruned, also with conditional effects and durative actions (the argument is in
  /// pair_reachability.h); adaptive, so tasks without such dead ends pay ~1/64 of its cost
  /// (nothing until FF sees a first dead end). Off by default
  /// like distance_first (the integrated planner keeps its search); "portfolio" turns it on.
  bool pair_dead_end_check = false;
  /// Eager greedy searches (gbfs, and the portfolio's eager restart) alternate one more open
  /// list, ranked by width-1 novelty within the FF value (planner/symbolic/novelty_table.h).
  /// Off by default: it lets the restart leave FF's plateaus on transport (p27: best h 71
  /// after 20 000 eager expansions without it; solved in ~40 s of CPU with it, not in 30 s),
  /// but on dead-end-heavy peg solitaire it explores novel dead boards (p29: 2 s without, not
  /// solved in 30 s of CPU with it).
  bool novelty_list = false;
  /// The portfolio's eager restart after a first search that stalled on plateaus (it did not
  /// drop the goal count for dead ends) alternates the novelty list too and evaluates only the
  /// preferred successors before queueing them, the others when popped (as lazy search does):
  /// transport's restart otherwise stays on FF's plateaus (p27: best h 73 after thousands of
  /// eager expansions) and spends its time evaluating ~25 successors per expansion. On
  /// dead-end-heavy tasks novel states are mostly dead boards and evaluating before queueing is
  /// what keeps dead ends out (peg solitaire p29), so that restart stays plain eager with FF and
  /// the goal count. Off by default like distance_first; "portfolio" turns it on.
  bool plateau_restart = false;
  /// The plateau restart defers the preferred successors too (EagerSearchOptions::
  /// defer_preferred): one FF evaluation per expansion instead of one per preferred successor.
  /// Transport p28: 30 000 evaluations for 30 000 expansions instead of 81 000 for 16 000,
  /// ~40 % less CPU in the restart; p24-p27 within ±20 %.
  bool plateau_defer_preferred = true;
  /// The plateau restart also looks ahead along FF's relaxed plans (EagerSearchOptions::
  /// lookahead): on transport FF rises at many loads and drives (the relaxed plan had given the
  /// package or trip to another vehicle), so the restart otherwise searches a plateau behind
  /// them (p29: ~100 000 expansions, over 60 s of CPU; with it 169).
  bool plateau_lookahead = true;
  std::int64_t improve_min_expansions = 1000;
  double improve_fraction = 0.5;
  /// Run the improvement search (see distance_first) also when the plan came from the restart;
  /// off: it never found a cheaper plan there (transport p24-p30) and cost a fifth of the run.
  bool improve_after_restart = false;
  SearchLimits limits;  ///< time_limit_seconds counts from the start of grounding
  ModuleSearchPath module_path;
  bool memoize_modules = true;
};

/// Parses a --search value into the search fields of `options`:
///  * "portfolio": the defaults above with distance_first, pair_dead_end_check and
///    plateau_restart on;
///  * "lazy-gbfs", "gbfs", "wastar:W" (W > 0): one search with FF and preferred operators, no
///    restart, optionally followed by the heuristics, "(ff)" or "(ff,goalcount)", e.g.
///    "lazy-gbfs(ff,goalcount)"; gbfs also takes "(ff,novelty)" and "(ff,goalcount,novelty)"
///    (PlannerOptions::novelty_list);
///  * "portfolio(novelty)": the portfolio with novelty_list on (its eager restart).
/// Throws UsageError otherwise.
void parse_search_algorithm(const std::string& text, PlannerOptions& options);

/// One plan step. Plain actions get start = index and duration 1 (sequential, IPC style).
struct PlannedStep {
  OperatorId op = -1;
  int schema = -1;        ///< Domain::actions index
  std::vector<int> args;  ///< Problem::objects indices
  std::string name;       ///< "(pick-up box1 table1 g0)"
  double start = 0.0;
  double duration = 0.0;
  bool durative = false;
};

/// Module statistics of one run, per declared module.
struct ModuleReport {
  std::string name;     ///< as declared in (:modules ...)
  std::string library;  ///< file that was opened
  long lookups = 0;
  long calls = 0;
  long cache_hits = 0;
  long failures = 0;
  double seconds = 0.0;
};

struct PlanResult {
  SearchStatus status = SearchStatus::Unsolvable;
  std::vector<PlannedStep> steps;  ///< empty unless solved
  double cost = 0.0;               ///< plan cost under the task's metric (see CostKind)
  double makespan = 0.0;           ///< sequential: end of the last step
  CostKind cost_kind = CostKind::Unit;
  std::string algorithm;  ///< configuration that found the answer

  SearchStatistics search;
  /// Expansions of the search that found the first plan (the restart's after a stall) and the
  /// expansion limit the cost-sensitive improvement search got from it (0: it did not run).
  std::int64_t solving_expanded = 0;
  std::int64_t improvement_node_limit = 0;
  GroundingStats grounding;
  std::vector<ModuleReport> modules;
  double grounding_seconds = 0.0;
  double search_seconds = 0.0;  ///< search time without the time spent inside modules
  double module_seconds = 0.0;
  double total_seconds = 0.0;         ///< grounding + module set-up + search
  std::size_t peak_memory_bytes = 0;  ///< process high-water mark (VmHWM)
  /// Grounding warnings, failing modules, exit-function messages.
  std::vector<std::string> warnings;
};

/// Grounds and solves. Throws ParseError for tasks that cannot be grounded and ModuleLoadError
/// when a module library/symbol is missing or an init function throws; every planning outcome
/// (solved, unsolvable, limits, cancellation) is a value in PlanResult::status. Calls the
/// problem's module init functions before and exit functions after the search. Deterministic.
/// Not thread-safe with respect to modules that keep global state.
PlanResult plan(const Domain& domain, const Problem& problem, const PlannerOptions& options);

/// Same, on an already grounded task (tests, benchmarks). `domain`/`problem` are still needed
/// for the modules.
PlanResult plan_ground(const Domain& domain, const Problem& problem, const GroundTask& task,
                       const PlannerOptions& options);

/// The plan in IPC format, one step a line: "0.000: (pick-up box1 table1 g0) [1.000]".
std::string format_ipc_plan(const PlanResult& result);

/// Peak resident memory of this process so far, in bytes (0 if unknown).
std::size_t peak_memory_bytes();

}  // namespace attache::symbolic
