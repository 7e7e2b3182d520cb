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
        throw UsageError("a face of the net does not fit the printable area at this size; "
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
      throw UsageError("a face of the net does not fit the printable area at this size; "
                       "choose a smaller size or larger paper");
  if (cuts) *cuts = removed;
  return parent;
}

}  // namespace foldkit
