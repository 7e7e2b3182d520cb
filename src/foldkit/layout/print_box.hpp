// Where a net's faces may go on a printed page, and at what scale. Shared by layout_net and by
// the searches that look for nets whose pieces fit the page they will be printed on (unfold's
// UnfoldOptions::print), so that both measure the same box.
#pragma once

#include "foldkit/layout/layout_net.hpp"

namespace foldkit {

struct PrintBox {
  PageRect content;                    // title band and net: inside the margins, clear of the marks
  PageRect marks;                      // the registration marks' rectangle (with registration_marks)
  double width_mm = 0, height_mm = 0;  // the box a piece's faces must fit: tabs may stick out by their width
};

// Throws UsageError when the paper minus margins, marks, title band and tabs leaves no room.
PrintBox print_box(const LayoutOptions& options);

// Printed mm per model unit for Size::Height, Width and Scale; 0 for FitPage (the scale then
// depends on the net). Throws UsageError for a size <= 0, InputError for a flat model.
double print_scale(const TriangleMesh& mesh, const LayoutOptions& options);

}  // namespace foldkit
