#include "foldkit/layout/fold_order.hpp"

#include <queue>
#include <set>
#include <unordered_map>

namespace foldkit {

std::vector<int> tree_depth(const std::vector<int>& parent) {
  const int n = static_cast<int>(parent.size());
  std::vector<int> depth(n, -1);
  for (int f = 0; f < n; ++f) {
    // Walk up to a face of known depth, then fill the path back down.
    std::vector<int> path;
    int g = f;
    while (g >= 0 && depth[g] < 0 && static_cast<int>(path.size()) <= n) {
      path.push_back(g);
      g = parent[g];
    }
    int d = g >= 0 ? depth[g] : -1;
    for (auto it = path.rbegin(); it != path.rend(); ++it) depth[*it] = ++d;
  }
  return depth;
}

std::vector<int> glue_order(const std::vector<SeamForOrder>& seams, const std::vector<int>& depth) {
  const int n = static_cast<int>(seams.size());
  std::unordered_map<int, std::vector<int>> seams_at_vertex;
  for (int s = 0; s < n; ++s)
    for (int v : seams[s].vertices) seams_at_vertex[v].push_back(s);
  auto key = [&](int s) { return std::pair<int, int>(depth[seams[s].faces[0]] + depth[seams[s].faces[1]], s); };
  std::set<std::pair<int, int>> all, frontier;
  for (int s = 0; s < n; ++s) all.insert(key(s));
  std::vector<bool> closed(n, false), in_frontier(n, false);
  std::vector<int> order;
  order.reserve(n);
  while (!all.empty()) {
    const int s = frontier.empty() ? all.begin()->second : frontier.begin()->second;
    all.erase(key(s));
    frontier.erase(key(s));
    closed[s] = true;
    order.push_back(s);
    for (int v : seams[s].vertices)
      for (int t : seams_at_vertex[v])
        if (!closed[t] && !in_frontier[t]) {
          in_frontier[t] = true;
          frontier.insert(key(t));
        }
  }
  return order;
}

}  // namespace foldkit
