#pragma once
// `attache-cli distance SCENE [--config q1 .. qn] [--engine ours|fcl] [--pairs all|robot]
// [--max-distance D] [--json]`: every pair's distance and closest points at one configuration
// (the paper's Fig. 3 lines), from either proximity engine.

#include <Eigen/Core>
#include <string>

#include "app/commands/command.h"
#include "core/robot_model.h"

namespace attache::cli {

/// Checks a --config vector against the robot: one value per actuated joint, finite, within the
/// joint limits. Throws UsageError naming the joint, the value and its limits.
void check_configuration(const RobotModel& robot, const Eigen::VectorXd& q);

}  // namespace attache::cli
