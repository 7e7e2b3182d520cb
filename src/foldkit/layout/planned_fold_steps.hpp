// The crease numbers of a net with a planned (step-by-step) folding, for layout_net to print.
#pragma once

#include <vector>

#include "foldkit/net/net.hpp"

namespace foldkit {

// For a net with a planned folding (extras.plan from `foldkit plan`, status "planned"): each
// hinge face's 1-based step, creases numbered by the keyframe segment in which they turn the
// most (ties: plan order); 0 for faces that are no hinge of the plan. Empty when there is no
// usable plan.
std::vector<int> planned_fold_steps(const Net& net);

}  // namespace foldkit
