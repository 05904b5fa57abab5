#pragma once
// The geometry of a manipulation plan as the module library replayed it (its exit report): per
// step the timed arm trajectory, the poses of every movable after it, and what the hand holds.
// Plain values; read by the geometric validator, written to plan.json, shown by the GUI.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/mesh.h"

namespace attache::integrated {

struct StepGeometry {
  std::string action;             ///< "pick-up" / "put-down"
  std::vector<std::string> args;  ///< PDDL objects: target, place, grasp
  std::string status;             ///< motion status ("success", ...)
  std::string message;
  bool cached = false;             ///< served from the checker's cache (no re-planning)
  std::vector<double> t;           ///< waypoint times [s]
  std::vector<Eigen::VectorXd> q;  ///< waypoints (piecewise-straight path)
  /// Put-down: the waypoint at which the object is released (the placing configuration);
  /// pick-up: the grasp configuration (the last waypoint). -1 if unknown.
  int release_index = -1;
  std::vector<Isometry3> X_WM_after;  ///< every movable, scene order
  int held_after = -1;                ///< movable index or -1
  std::string held_grasp_after;       ///< scene grasp name
  double motion_seconds = 0;
  int nodes_added = 0;
};

struct PlanGeometry {
  std::vector<std::string> movables;  ///< PDDL names, scene order (index of X_WM entries)
  Eigen::VectorXd q_initial;
  std::vector<Isometry3> X_WM_initial;
  std::vector<StepGeometry> steps;
};

}  // namespace attache::integrated
