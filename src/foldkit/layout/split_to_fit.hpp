// Splitting the trees of a net into subtrees that each fit a page.
#pragma once

#include <functional>
#include <vector>

namespace foldkit {

// `fits(faces)` says whether a set of faces (a connected subtree) fits one page. Every tree of
// the forest `parent` that does not fit is split greedily: when one cut leaves two fitting parts
// it is made (the most even such cut), else the largest subtree that fits is cut off (its link
// to its parent removed), until the rest fits. Fitting must be monotone (a subset
// of a fitting set fits), as it is for bounding boxes. Returns the new forest; `cuts` counts the
// links removed. Throws UsageError when a single face does not fit.
std::vector<int> split_to_fit(const std::vector<int>& parent,
                              const std::function<bool(const std::vector<int>& faces)>& fits, int* cuts = nullptr);

}  // namespace foldkit
