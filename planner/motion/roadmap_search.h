#pragma once
// Shortest paths over a roadmap: A* on joint-space edge lengths with the straight-line distance
// to the nearest goal as (admissible, consistent) heuristic.

#include <functional>
#include <vector>

#include "planner/motion/roadmap.h"

namespace attache::motion {

struct SearchFilter {
  /// Nodes and edges the search may use (e.g. not known to be blocked by any geometry).
  std::function<bool(int node)> node_ok;
  std::function<bool(int edge)> edge_ok;
};

/// Node sequence start..goal of a shortest usable path to any of `goals`, or empty if none.
/// Ties are broken by node index, so the result is deterministic. Thread-safe for a const
/// roadmap (all scratch is local).
std::vector<int> shortest_path(const Roadmap& roadmap, int start, const std::vector<int>& goals,
                               const SearchFilter& filter);

}  // namespace attache::motion
