#pragma once
// The manipulation module library's init options, as a problem's (:moduleoptions) writes them:
//   (initManipulation@libattache_manipulation.so scene=scenes/tables.yaml seed=7 safety=0.01
//                                                budget=30 work=8000 nodes=600 knowledge=1)
//   budget=S: per-call safety limit in CPU seconds of the process (kDefaultCallBudget).
//   nodes=0 grow=100: no roadmap before the first query; the first query that the direct segment
//   does not connect grows it by 100 nodes (problems whose moves are all direct never build one).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace attache::manipulation {

/// Attempts of a geometric call when the problem sets none: the budget as 1/2 + 1/2. Dexterity
/// rear-cube problems (docs/benchmarks.md, Table II, 2026-12-17, same build, load 6-10, CPU):
/// one attempt: board outliers 5.0-5.8 s (a first pick that used the whole budget; another seed
/// needed 720 evaluations); 3 attempts (1/4 1/4 1/2): those 1.1-1.5 s but the moderate seeds
/// slower (dexterity-03/05 board seeds 1, 5: 1.6-2.1 s against 0.8-0.9 s); 2 attempts: 0.8-1.1 s
/// there, outliers 1.5-1.9 s. 4 attempts (1/8 1/8 1/4 1/2) left dexterity-11 (no board, seed 2)
/// unsolved in 60 s.
inline constexpr int kDefaultAttempts = 2;
/// Upper limit of goals=N (each candidate costs a clearance and approach check).
inline constexpr int kMaxGoalCandidates = 64;
/// More attempts than this would give the first ones almost no budget.
inline constexpr int kMaxAttempts = 8;

struct ModuleOptions {
  std::string scene;                      ///< scene file as written (required)
  std::uint64_t seed = 1;                 ///< roadmap and per-call seeds derive from it
  std::optional<double> safety_distance;  ///< [m]; unset: the scene's own
  double call_budget_seconds = 0;         ///< per call, process CPU [s]; <= 0: kDefaultCallBudget
  /// Deterministic per-call limit (work=N): configuration evaluations (motion::QueryOptions::
  /// work_budget); 0: kDefaultCallWork.
  std::uint64_t call_work = 0;
  unsigned threads = 0;  ///< roadmap construction threads; 0 = all cores
  /// Roadmap size before the first query (nodes=N); < 0: kDefaultInitialNodes; 0: none.
  int initial_nodes = -1;
  /// Nodes added per growth step when a query's roadmap search connects no goal (grow=N);
  /// 0: the motion planner's default (motion::ConnectorOptions::growth_batch).
  int growth_batch = 0;
  /// Attempts of a geometric call (attempts=N): one that ends NoPath for want of work is retried
  /// with a new seed, the work budget split as attempt_shares(N); 1: one attempt with all of it.
  int attempts = kDefaultAttempts;
  std::string base_dir;  ///< folder relative scene paths are tried against first
  /// Geometric knowledge in the heuristic (knowledge=1): relaxed checks answer "no" for poses
  /// learnt statically unreachable. Off: they always answer "yes", as in the paper.
  bool knowledge = false;
  /// The problem runs against the informed domain (informed=1; manipulation_informed.pddl, whose
  /// (free ?p) facts planner/integrated/occupancy.h computes from this scene's geometry): a
  /// put-down needs a free place, so a place under another object's footprint that is nobody's
  /// initial place never becomes usable, and the relaxed check's reachability graph leaves it out
  /// (FailureMemo::set_freeable_places). The integrated planner sets it with --informed. Set it
  /// only where the problem's (free ...) facts are the scene's (place_occupancy.h): a place a
  /// hand-written problem calls free while the scene's geometry does not would be left out too.
  bool informed = false;
  /// With knowledge=1: a pick-up grasp that has worked at a place is preferred there over the
  /// grasps not yet tried at it (prefer=1, default; ManipulationSession::relaxed_check). prefer=0:
  /// only failed grasps are avoided.
  bool prefer_known = true;
  /// Usable goal configurations a query collects before its roadmap search (goals=N;
  /// motion::QueryOptions::max_goal_candidates); 0: the motion planner's default.
  int goal_candidates = 0;
  /// Share of a query's work budget the certified trees may use (trees=F, 0 < F <= 1;
  /// motion::ConnectorOptions::tree_work_fraction); 0: the motion planner's default.
  double tree_work_fraction = 0;
  /// A checker's trajectory from an earlier state is re-used when the new state differs only in
  /// other movables' poses and the path is re-certified against them (reuse=1, default;
  /// path_recertifier.h). reuse=0: every new state plans again.
  bool reuse = true;
  /// Every put-down ends back at the scene's initial arm configuration (home=1, default), so
  /// hand-empty states differ only in object poses and the search recognises repeated states.
  bool home = true;
};

/// Roadmap nodes built before the first query when the problem sets none. Queries grow the
/// roadmap where it does not connect, so a small start is enough for the tables and dexterity
/// scenes' open space: 60 nodes solved every tables problem with the same checks as 250 at
/// 0.1 s of CPU instead of 0.6 s; 20 cut class II/III runs by another ~0.2 s of CPU (mean of
/// 14 runs 0.79 s against 1.03 s with 60 and 0.85 s with none; docs/benchmarks.md,
/// "Integrated planning").
inline constexpr int kDefaultInitialNodes = 20;

/// Work budget of one geometric call when the problem sets none (configuration evaluations):
/// what ends a hopeless call, identically on every run whatever the machine's load. Successful
/// picks and places measured 300–5100 (docs/motion.md); a cut shortcut keeps its certified path.
inline constexpr std::uint64_t kDefaultCallWork = 8000;

/// Safety limit of one geometric call when the problem sets none (budget=), in CPU seconds of
/// the process (CLOCK_PROCESS_CPUTIME_ID, all threads; motion::PlanControl::with_cpu_budget).
/// Only an outer limit, well above what kDefaultCallWork takes (a full budget is 2–3 s of CPU).
/// It was wall clock until 2026-12-17: a niced batch at load 7 on 2 cores got ~6 % of a core,
/// so a 30 s (later 120 s) wall limit cut dexterity-03 board calls (timed out calls were then
/// cached as failures of that state, and seeds 8 and 10 took 8-step plans instead of 4). CPU
/// time does not advance while the process waits for a core, so load no longer reaches it; a
/// call it cuts is counted in SessionStats::timed_out_calls and is not that state's answer (the
/// same call is planned again, up to kMaxTimedOutTries cuts; ManipulationSession::check). The
/// run's own time limit (--time-limit,
/// wall clock) and cancellation still stop a call at any time.
inline constexpr double kDefaultCallBudget = 120.0;

/// Times the CPU-time safety limit may cut one call in one state before the cut is kept as that
/// state's answer (ManipulationSession::check): a retry may succeed (another seed, a grown
/// roadmap), and the cap bounds what one state's call costs at kMaxTimedOutTries limits.
inline constexpr int kMaxTimedOutTries = 2;

/// Shares of a call's work budget per attempt, summing to 1: attempts = 1 -> {1}; n > 1 ->
/// {2^-(n-1), 2^-(n-1), 2^-(n-2), ..., 1/2} (3 -> 1/4 1/4 1/2): each failure doubles the next
/// attempt's budget, so a call that needs the whole budget in one go still gets half of it.
std::vector<double> attempt_shares(int attempts);

/// Parses `key=value` arguments (argv[0] is the function@library and is skipped). Unknown keys,
/// malformed numbers and a missing scene throw std::invalid_argument naming the argument; the
/// planner reports that as a module error of the problem's (:moduleoptions).
ModuleOptions parse_module_options(const std::vector<std::string>& args);

}  // namespace attache::manipulation
