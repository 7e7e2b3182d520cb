// A picture of what a (mock) plotter cut: the sheet and every tool-down stroke, one colour per
// tool (holder and knife/no knife), so `foldkit cut --device mock --preview out.svg` shows what
// a job would do before a sheet is spent.
#pragma once

#include <string>
#include <vector>

#include "foldkit/geometry/vec.hpp"
#include "foldkit/plotter/decode_gpgl.hpp"

namespace foldkit::plotter {

struct CutPreviewOptions {
  double width_mm = 210, height_mm = 297;  // the sheet
  Vec2 origin_mm{0, 0};  // added to stroke points (jobs with registration marks are relative to the mark)
  double px_per_mm = 4;  // PNG resolution
  std::string title;     // drawn at the top left if not empty
};

// Writes `path` atomically as SVG (.svg, sized in mm) or PNG (.png). Throws UsageError for any
// other extension, OutputError if it cannot be written.
void write_cut_preview(const std::string& path, const std::vector<DecodedStroke>& strokes,
                       const CutPreviewOptions& options = {});

}  // namespace foldkit::plotter
