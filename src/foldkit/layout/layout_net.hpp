// The layout stage: scale a net for print, rotate each piece for the best fit, split pieces
// that do not fit a page into subtrees, add glue tabs, seam labels, crease lines and the glue
// order. See docs/layout.md for the conventions.
#pragma once

#include <string>

#include "foldkit/layout/layout_result.hpp"
#include "foldkit/net/net.hpp"
#include "foldkit/progress.hpp"
#include "foldkit/stop.hpp"

namespace foldkit {

enum class LabelStyle { Letters, Numbers };

struct LayoutOptions {
  PaperSize paper;            // A4 portrait
  double margin_mm = 10;      // unprinted border on every side
  double title_band_mm = 12;  // top band inside the margin for the title and legend

  // Print size. FitPage: the largest scale at which every piece of the net fits one page.
  enum class Size { FitPage, Height, Width, Scale };
  Size size = Size::FitPage;
  double size_value = 0;         // mm of the folded model (Height/Width) or mm per mm (Scale)
  int up_axis = 1;               // model axis measured by Height (0 x, 1 y, 2 z); Width is x
  double rotation_step_deg = 5;  // rotations tried for the best fit

  double tab_width_mm = 5;           // glue tab height at print size
  double tab_max_angle_deg = 45;     // side angle of a tab (from the edge) at most this
  double tab_corner_fraction = 0.8;  // ... and at most this fraction of the matching face's corner
  double min_tab_mm = 1.0;           // smaller tabs are not worth printing: leave the seam untabbed
  bool fallback_tabs = true;         // when no full-length tab is free: shorter and near-triangular tabs
  bool glue_strips = true;           // a separate glue strip for every seam that takes no tab

  // Packing pieces and glue strips onto pages (docs/layout.md).
  bool one_piece_per_page = false;     // each piece on a page of its own (strips still fill gaps)
  double pack_gap_mm = 2;              // paper between two pieces, for the blade
  double pack_rotation_step_deg = 30;  // rotations tried when packing
  double pack_grid_mm = 1.5;           // step of the positions tried

  double flat_crease_deg = 2;      // creases flatter than this are drawn lightly ...
  bool hide_flat_creases = false;  // ... or left out

  // Print-and-cut: Silhouette-style registration marks on every page (docs/plotters.md). The
  // mark rectangle is the page minus these insets (A4: 180 x 230 mm from 15 mm / 20 mm); the
  // net, title and legend keep `marks_clearance_mm` inside it.
  bool registration_marks = false;
  double marks_left_mm = 15, marks_top_mm = 20, marks_right_mm = 15, marks_bottom_mm = 47;
  double marks_square_mm = 5, marks_bracket_mm = 20, marks_line_mm = 0.3;
  double marks_clearance_mm = 7;

  LabelStyle labels = LabelStyle::Letters;
  double max_label_mm = 4.5;  // font size range of seam labels
  double min_label_mm = 1.2;

  std::string net_name;  // recorded as "net" in the layout file
  ProgressCallback progress;
  Stop stop;  // stop.cancel: throws Cancelled (no partial layout); no time limit or budget
};

// Throws UsageError when the options are impossible (size <= 0, a face larger than the page).
LayoutResult layout_net(const Net& net, const LayoutOptions& options = {});

// Extent (mm) of the folded model along `axis` (0 x, 1 y, 2 z).
double model_extent(const TriangleMesh& mesh, int axis);

}  // namespace foldkit
