// Drawing a layout with Cairo: PDF (all pages in one file), SVG (one file per page, width and
// height in mm for cutting-machine software) and PNG previews (one file per page at a dpi).
// Pages are drawn in page millimetres, exactly as the layout file gives them.
#pragma once

#include <string>
#include <vector>

#include "foldkit/layout/layout_result.hpp"
#include "foldkit/net/net.hpp"

namespace foldkit {

struct RenderOptions {
  enum class Format { Auto, Pdf, Svg, Png };
  Format format = Format::Auto;  // Auto: from the file extension (.pdf, .svg, .png)
  double dpi = 150;              // PNG only
  // PNG only: a page image larger than this (pixels, 4 bytes each) is refused with a UsageError
  // rather than exhausting memory; A4 at 1200 dpi is 139 Mpx. Cairo's own limit is 32767 a side.
  double max_png_pixels = 150e6;
  bool color_faces = false;  // fill faces with the mesh's face colours when it has them
  bool textures = true;      // with color_faces: map base-colour textures onto the faces
  bool legend = true;        // line-style legend under the title
  std::string font = "DejaVu Sans";
  // When set: the folding storyboard of this net (the net the layout came from) with the glue
  // order and the legend, as a last PDF page or as OUT-instructions.png / .svg.
  const Net* instructions = nullptr;
  int storyboard_steps = 6;  // 5-8 moments of the folding path
};

// The file of page `index` (0-based): `path` itself for the first page, then "OUT-2.svg", ...
std::string page_file_path(const std::string& path, int index);

// Writes every page (atomically, each file through produce_file_atomic) and returns the paths
// written. Throws UsageError for an unknown format, OutputError when writing fails.
std::vector<std::string> render_layout(const LayoutResult& layout, const RenderOptions& options,
                                       const std::string& path);

}  // namespace foldkit
