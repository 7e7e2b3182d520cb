#include "foldkit/layout/split_to_fit.hpp"

#include <algorithm>

#include "foldkit/error.hpp"

namespace foldkit {

namespace {
void collect(int v, const std::vector<std::vector<int>>& children, std::vector<int>& out) {
  std::vector<int> stack{v};
  while (!stack.empty()) {
    const int f = stack.back();
    stack.pop_back();
    out.push_back(f);
    for (int c : children[f]) stack.push_back(c);
  }
}
// A face v of the tree rooted at r (not r) whose subtree fits and whose removal leaves a fitting
// rest; of those, the most even split. -1 when there is none.
int one_cut_that_fits(int r, const std::vector<int>& tree, const std::vector<std::vector<int>>& children,
                      const std::function<bool(const std::vector<int>&)>& fits) {
  int best = -1;
  std::size_t best_smaller = 0;
  std::vector<int> sub, rest;
  std::vector<char> in_sub(children.size(), 0);
  for (int v : tree) {
    if (v == r) continue;
    sub.clear();
    collect(v, children, sub);
    const std::size_t smaller = std::min(sub.size(), tree.size() - sub.size());
    if (smaller <= best_smaller || !fits(sub)) continue;
    for (int f : sub) in_sub[f] = 1;
    rest.clear();
    for (int f : tree)
      if (!in_sub[f]) rest.push_back(f);
    for (int f : sub) in_sub[f] = 0;
    if (fits(rest)) best = v, best_smaller = smaller;
  }
  return best;
}

}  // namespace

std::vector<int> split_to_fit(const std::vector<int>& parent_in,
                              const std::function<bool(const std::vector<int>&)>& fits, int* cuts) {
  std::vector<int> parent = parent_in;
  const int n = static_cast<int>(parent.size());
  std::vector<std::vector<int>> children(n);
  for (int f = 0; f < n; ++f)
    if (parent[f] >= 0) children[parent[f]].push_back(f);
  int removed = 0;
  for (int r = 0; r < n; ++r) {
    if (parent_in[r] >= 0) continue;
    for (;;) {
      std::vector<int> faces;
      collect(r, children, faces);
      if (fits(faces)) break;
      // One cut that leaves both parts fitting ends the split here. Cutting the largest fitting
      // subtree (below) may leave a remainder that is small but spread out and needs more cuts.
      if (const int one = one_cut_that_fits(r, faces, children, fits); one >= 0) {
        auto& sib = children[parent[one]];
        sib.erase(std::find(sib.begin(), sib.end(), one));
        parent[one] = -1;
        ++removed;
        break;
      }
      // Maximal fitting subtrees: descend only below subtrees that do not fit.
      int best = -1;
      std::size_t best_size = 0;
      std::vector<int> stack(children[r].begin(), children[r].end());
      while (!stack.empty()) {
        const int v = stack.back();
        stack.pop_back();
        std::vector<int> sub;
        collect(v, children, sub);
        if (fits(sub)) {
          if (sub.size() > best_size || (sub.size() == best_size && v < best)) best = v, best_size = sub.size();
        } else {
          for (int c : children[v]) stack.push_back(c);
        }
      }
      if (best < 0) {
        // Nothing below fits: some face on its own is too large (the leaves are single faces).
        throw UsageError(
            "a face of the net does not fit the printable area at this size; "
            "choose a smaller size or larger paper");
      }
      auto& sib = children[parent[best]];
      sib.erase(std::find(sib.begin(), sib.end(), best));
      parent[best] = -1;
      ++removed;
    }
  }
  // A single face root that does not fit is caught here too.
  for (int f = 0; f < n; ++f)
    if (parent[f] < 0 && children[f].empty() && !fits({f}))
      throw UsageError(
          "a face of the net does not fit the printable area at this size; "
          "choose a smaller size or larger paper");
  if (cuts) *cuts = removed;
  return parent;
}

}  // namespace foldkit
