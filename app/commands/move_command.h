#pragma once
// `attache-cli move SCENE --pick OBJECT GRASP | --place OBJECT GRASP PLACE | --to q1..qn
//  [--seed N] [--time-limit S] [--json]`: one motion query (paper §III) from the scene's initial
// state. --place first picks OBJECT with GRASP, then carries it to PLACE; both trajectories are
// printed. Exit codes: 0 success, 1 no solution (no path, no IK, goal or start not clear),
// 2 time limit, 4 cancelled, 64/65/66 bad flags or input.

#include <nlohmann/json_fwd.hpp>

#include "planner/motion/motion_types.h"

namespace attache::cli {

/// Exit code of a motion query's outcome (README "Exit codes").
int exit_code_for(motion::PlanStatus status);

/// One query's result as JSON. Keys: `status` (to_string), `message`, `duration` [s],
/// `path_length` [rad], `trajectory` [{`t`, `q`}], `path` [[..]], `stats` {...}. Further keys
/// may be added, never renamed.
nlohmann::ordered_json motion_result_json(const motion::MotionResult& result);

}  // namespace attache::cli
