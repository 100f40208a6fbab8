#pragma once
// Textbook baseline for tests and benchmarks: the full visibility graph (every pair of CB
// vertices, start and goal, tested for free space with the planner's own test), then
// Dijkstra. O(n^3); exact over that graph.
#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <vector>

#include "common/planning/free_space.hpp"
#include "common/planning/problem.hpp"
#include "common/planning/search.hpp"

namespace taut::test {

inline planning::Search naive_dijkstra(const planning::Problem& pr) {
  planning::Search out;
  const planning::FreeSpace space(pr.cb);
  std::vector<geometry::Point> pts{pr.start, pr.goal};
  for (const auto& v : space.vertices()) pts.push_back(v);
  const std::size_t n = pts.size();
  out.nodes = n;
  std::vector<std::vector<std::pair<std::size_t, double>>> adj(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (space.enters(pts[i], pts[j])) continue;
      ++out.edges;
      adj[i].push_back({j, planning::edge_time(pr, pts[i], pts[j])});
      adj[j].push_back({i, planning::edge_time(pr, pts[j], pts[i])});
    }
  }
  std::vector<double> g(n, std::numeric_limits<double>::infinity());
  std::vector<int> parent(n, -1);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  g[0] = 0;
  open.push({0.0, 0});
  while (!open.empty()) {
    const auto [d, u] = open.top();
    open.pop();
    if (d > g[u]) continue;
    ++out.expansions;
    for (const auto& [v, c] : adj[u]) {
      if (g[u] + c < g[v]) {
        g[v] = g[u] + c;
        parent[v] = static_cast<int>(u);
        open.push({g[v], v});
      }
    }
  }
  if (!std::isfinite(g[1])) return out;
  out.cost_s = g[1];
  for (int v = 1; v >= 0; v = parent[static_cast<std::size_t>(v)])
    out.points.push_back(pts[static_cast<std::size_t>(v)]);
  std::reverse(out.points.begin(), out.points.end());
  return out;
}

}  // namespace taut::test
