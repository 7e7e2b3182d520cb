// One layout page drawn on a canvas: face colours, glue tabs, labels, title, legend and
// registration marks on the print layer; creases on the score layer; outlines on the cut layer.
#pragma once

#include "foldkit/layout/layout_result.hpp"
#include "foldkit/render/canvas.hpp"

namespace foldkit {

struct PageStyle {
  bool color_faces = false;  // fill faces with the mesh's face colours when it has them
  bool textures = true;      // with color_faces: map base-colour textures onto the faces that have them
  bool legend = true;        // line-style legend under the title
};

void draw_layout_page(Canvas& canvas, const LayoutResult& layout, const LayoutPage& page, const PageStyle& style);

// The line-style legend (cut, mountain, valley, tab, glue order) from (x, y) in page mm: one
// line kLegendWidth_mm long, or two lines when `width_mm` is less.
constexpr double kLegendWidth_mm = 178;
void draw_legend(Canvas& canvas, double x, double y, double width_mm = kLegendWidth_mm);

// Linear RGB (glTF) to sRGB (printing), 0..1.
double linear_to_srgb(double c);

}  // namespace foldkit
