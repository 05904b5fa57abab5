#pragma once
// Grounding: lifted Domain + Problem (planner/symbolic/pddl_ast.h) -> GroundTask
// (planner/symbolic/task.h).
//
//  1. Relaxed reachability (planner/symbolic/reachability.h) finds the reachable fluent atoms and
//     candidate ground actions; static predicates and functions are evaluated from the initial
//     state, so e.g. (road ?a ?b) never becomes a state variable.
//  2. Each candidate is instantiated: quantifiers expand over the finite object sets, static and
//     unreachable facts fold away, the precondition goes to DNF (one operator per disjunct),
//     conditional effects become effect groups, numeric expressions are compiled, module calls
//     become (module, objects) pairs.
//  3. Atoms that are true initially and never deleted (or false and never added) become static
//     and instantiation is repeated until nothing changes; without modules, atoms no condition
//     or goal mentions are dropped from the state (modules may read any atom, so they stay then).
//  4. The :metric decides operator costs: increase/decrease effects on functions the metric sums
//     become costs (and leave the state when nothing reads them), total-time adds the duration.

#include <vector>

#include "planner/symbolic/grounding_interrupt.h"
#include "planner/symbolic/pddl_ast.h"
#include "planner/symbolic/task.h"

namespace attache::symbolic {

/// Grounds `problem` over `domain` (both as produced by the parser). Appends non-fatal findings
/// (unsupported metric, DNF splits, ...) to `warnings`. Throws ParseError for inputs that cannot be
/// grounded (a formula too large after grounding, an invalid duration). Thread-safe: no shared
/// state. `stats` may be null.
GroundTask ground(const Domain& domain, const Problem& problem, std::vector<Warning>& warnings,
                  GroundingStats* stats = nullptr);

/// Same, stopping early when `limits.deadline` passes or `limits.cancel` is set: the grounding
/// loops poll both about every GroundingInterrupt::kPollStride units of work (well under a
/// millisecond apart), so the overrun is the time to unwind and free what was built. Returns
/// Complete and fills `task`, or TimedOut/Cancelled and leaves `task` empty (`warnings` may
/// hold findings of the part that ran; `stats->seconds` is still set).
GroundingStatus ground(const Domain& domain, const Problem& problem, std::vector<Warning>& warnings,
                       const GroundingLimits& limits, GroundTask& task,
                       GroundingStats* stats = nullptr);

}  // namespace attache::symbolic
