// The search's print size (UnfoldOptions::print) for a page as the layout will print it: the
// same scale and the same printable box, so that the pieces the search makes fit the layout.
#pragma once

#include "foldkit/layout/layout_net.hpp"
#include "foldkit/unfold/unfold.hpp"

namespace foldkit {

// `page` must give a size (Height, Width or Scale). Throws as print_scale and print_box do.
PrintFit print_fit_for(const TriangleMesh& mesh, const LayoutOptions& page);

}  // namespace foldkit
