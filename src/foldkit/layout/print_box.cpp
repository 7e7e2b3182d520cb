#include "foldkit/layout/print_box.hpp"

#include <algorithm>

#include "foldkit/error.hpp"

namespace foldkit {

PrintBox print_box(const LayoutOptions& o) {
  PrintBox box;
  box.content = {o.margin_mm, o.margin_mm, o.paper.width_mm - o.margin_mm, o.paper.height_mm - o.margin_mm};
  if (o.registration_marks) {
    box.marks = {o.marks_left_mm, o.marks_top_mm, o.paper.width_mm - o.marks_right_mm,
                 o.paper.height_mm - o.marks_bottom_mm};
    const double c = o.marks_clearance_mm;
    box.content.x0 = std::max(box.content.x0, box.marks.x0 + c);
    box.content.y0 = std::max(box.content.y0, box.marks.y0 + c);
    box.content.x1 = std::min(box.content.x1, box.marks.x1 - c);
    box.content.y1 = std::min(box.content.y1, box.marks.y1 - c);
  }
  box.width_mm = box.content.x1 - box.content.x0 - 2 * o.tab_width_mm;
  box.height_mm = box.content.y1 - box.content.y0 - o.title_band_mm - 2 * o.tab_width_mm;
  if (box.width_mm <= 0 || box.height_mm <= 0)
    throw UsageError("the paper minus margins, title band and tab width leaves no room for the net");
  return box;
}

double print_scale(const TriangleMesh& mesh, const LayoutOptions& o) {
  switch (o.size) {
    case LayoutOptions::Size::FitPage: return 0;
    case LayoutOptions::Size::Height:
    case LayoutOptions::Size::Width: {
      if (!(o.size_value > 0)) throw UsageError("the print height or width must be > 0");
      const int axis = o.size == LayoutOptions::Size::Width ? 0 : o.up_axis;
      const double extent = model_extent(mesh, axis);
      if (!(extent > 0)) throw InputError(o.net_name, "the model has no extent along the size axis");
      return o.size_value / extent;
    }
    case LayoutOptions::Size::Scale:
      if (!(o.size_value > 0)) throw UsageError("the print scale must be > 0");
      return o.size_value;
  }
  return 0;
}

}  // namespace foldkit
