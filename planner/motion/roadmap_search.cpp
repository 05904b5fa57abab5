#include "planner/motion/roadmap_search.h"

#include <algorithm>
#include <limits>
#include <queue>

namespace attache::motion {

std::vector<int> shortest_path(const Roadmap& roadmap, int start, const std::vector<int>& goals,
                               const SearchFilter& filter) {
  const int n = roadmap.num_nodes();
  if (goals.empty() || start < 0 || start >= n) return {};
  std::vector<char> is_goal(n, 0);
  for (int g : goals) is_goal[g] = 1;
  const auto heuristic = [&](int v) {
    double h = std::numeric_limits<double>::infinity();
    for (int g : goals) h = std::min(h, (roadmap.node(v).q - roadmap.node(g).q).norm());
    return h;
  };
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> g_cost(n, kInf);
  std::vector<int> parent(n, -1);
  std::vector<char> closed(n, 0);
  using Item = std::pair<double, int>;  // (f, node); greater<> gives min-f, then min-index
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  g_cost[start] = 0;
  open.push({heuristic(start), start});
  while (!open.empty()) {
    const int v = open.top().second;
    open.pop();
    if (closed[v]) continue;
    closed[v] = 1;
    if (is_goal[v]) {
      std::vector<int> path;
      for (int x = v; x >= 0; x = parent[x]) path.push_back(x);
      std::reverse(path.begin(), path.end());
      return path;
    }
    for (const auto& [w, e] : roadmap.node(v).adjacent) {
      if (closed[w]) continue;
      if (roadmap.edge(e).state == EdgeState::Blocked) continue;
      if (filter.edge_ok && !filter.edge_ok(e)) continue;
      if (filter.node_ok && !filter.node_ok(w)) continue;
      const double g = g_cost[v] + roadmap.edge(e).length;
      if (g < g_cost[w]) {
        g_cost[w] = g;
        parent[w] = v;
        open.push({g + heuristic(w), w});
      }
    }
  }
  return {};
}

}  // namespace attache::motion
