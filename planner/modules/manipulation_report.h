#pragma once
// Attaché extension of the manipulation module library, beyond the TFD/M module API: how the
// integrated planner (planner/integrated) gets the geometry of a plan out of the library it
// loaded. Plain C symbols, looked up with dlsym in the very library instance the symbolic
// planner opened, so the checkers' trajectory cache is the one the plan is replayed from.
//
//   attacheManipulationSetBaseDir(dir)  before init: folder relative scene paths are tried
//                                       against first (the problem file's folder).
//   attacheManipulationReport()         after exitManipulation: a JSON document (below), valid
//                                       until the next call into the library.
//
// Report (see docs/integration.md, "plan.json"):
//   { "error": "..."?                      — only if the replay failed
//     "initial": {"q": [...], "poses": {"<object>": [12 values]}},
//     "steps": [ {"action", "args", "cached", "status", "message", "trajectory": {"duration",
//                 "t": [...], "q": [[...], ...]}, "release_index", "q_after", "held_after",
//                 "held_grasp_after", "poses_after": {...}, "motion": {...}} ],
//     "stats": {"transit_calls", "transfer_calls", "transit_failures", "transfer_failures",
//               "apply_calls", "cache_hits", "cache_misses", "relaxed_calls", "quick_rejects",
//               "motion_seconds", "prepare_seconds", "roadmap_nodes", "roadmap_edges",
//               "cached_results"},
//     "scene": "<resolved scene path>", "safety_distance": s,
//     "motion_options": {"tree_work_fraction", "max_goal_candidates"} — in effect (trees=, goals=)
//   }

extern "C" {
typedef void (*attacheManipulationSetBaseDirType)(const char* dir);
typedef const char* (*attacheManipulationReportType)();
/// Checker + applicator calls so far (for progress reports during the search).
typedef long (*attacheManipulationCallsType)();
/// `flag` points to a std::atomic<bool> polled by every motion query (null: none); it must
/// outlive the planning run. Set before init or at any time between calls.
typedef void (*attacheManipulationSetCancelFlagType)(const void* flag);
}

namespace attache::manipulation {
inline constexpr const char* kSetBaseDirSymbol = "attacheManipulationSetBaseDir";
inline constexpr const char* kReportSymbol = "attacheManipulationReport";
inline constexpr const char* kCallsSymbol = "attacheManipulationCalls";
inline constexpr const char* kSetCancelFlagSymbol = "attacheManipulationSetCancelFlag";
}  // namespace attache::manipulation
