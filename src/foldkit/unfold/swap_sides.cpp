#include "foldkit/unfold/swap_sides.hpp"

namespace foldkit {

std::vector<int> swap_sides(const std::vector<int>& before, const std::vector<int>& after) {
  const int n = static_cast<int>(after.size());
  if (static_cast<int>(before.size()) != n) return {};
  auto shared = [&](int f) {  // is the crease from f to its parent in `after` one of `before`'s?
    const int p = after[f];
    return before[f] == p || before[p] == f;
  };
  // The one new crease, found by its child face; a second one means more than one swap.
  int moved_top = -1;
  for (int f = 0; f < n; ++f) {
    if ((after[f] < 0) != (before[f] < 0)) return {};  // a root changed
    if (after[f] >= 0 && !shared(f)) {
      if (moved_top >= 0) return {};
      moved_top = f;
    }
  }
  if (moved_top < 0) return {};
  // Each face's root and whether its walk up passes the new crease, memoised along the walk.
  std::vector<int> root(n, -1);
  std::vector<char> below(n, 0);
  std::vector<int> path;
  for (int f = 0; f < n; ++f) {
    int g = f;
    path.clear();
    while (root[g] < 0 && after[g] >= 0) {
      path.push_back(g);
      g = after[g];
      if (static_cast<int>(path.size()) > n) return {};  // not a forest
    }
    if (root[g] < 0) root[g] = g;  // a root
    int r = root[g];
    char b = below[g];
    for (auto it = path.rbegin(); it != path.rend(); ++it) {
      if (*it == moved_top) b = 1;
      root[*it] = r;
      below[*it] = b;
    }
  }
  std::vector<int> side(n, -1);
  for (int f = 0; f < n; ++f)
    if (root[f] == root[moved_top]) side[f] = below[f];
  return side;
}

}  // namespace foldkit
