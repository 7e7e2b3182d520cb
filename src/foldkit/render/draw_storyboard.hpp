// The folding storyboard: the model at several moments of its folding path, flat-shaded in a
// fixed oblique view at one scale, drawn with Cairo on an A4 portrait page in PDF points. The
// kit's storyboard pages and the instructions page of `foldkit layout --instructions` both
// come from here.
#pragma once

#include <cairo.h>

#include <string>

#include "foldkit/fold/articulated_net.hpp"
#include "foldkit/net/net.hpp"

namespace foldkit {

struct StoryboardOptions {
  int steps = 6;  // moments t = 0, 1/(steps-1), ..., 1; two per row
  FoldPath path = FoldPath::Linear;
  std::string font = "DejaVu Sans";
  double reserved_bottom_pt = 0;  // kept free under the footer for the caller
};

// Title, the grid of poses with their captions, then `footer` as a wrapped paragraph under the
// grid. Returns the y (pt from the top) below the footer.
double draw_storyboard(cairo_t* cr, const Net& net, const std::string& title, const std::string& footer,
                       const StoryboardOptions& options = {});

// Text wrapped at spaces to `width_pt`, lines of size * 1.35 from y (pt); returns the y below.
double draw_paragraph(cairo_t* cr, const std::string& font, double x, double y, double size, const std::string& text,
                      double width_pt, bool bold = false);

constexpr double kA4WidthPt = 210 * 72.0 / 25.4, kA4HeightPt = 297 * 72.0 / 25.4;

}  // namespace foldkit
