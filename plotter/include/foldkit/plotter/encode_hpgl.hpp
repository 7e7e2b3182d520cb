// HPGL encoder for vinyl-cutter style plotters: `IN;SP n;VS v;FS f;PU x,y;PD x,y,...;IN;`.
// Absolute non-negative integer coordinates; HPGL's y axis points up, so by default layout y
// (down) is flipped against the sheet height. Drag-knife compensation is not done here: plan
// the job with PlanOptions::blade_offset_mm.
#pragma once

#include "foldkit/plotter/encoded_job.hpp"
#include "foldkit/plotter/plan_paths.hpp"

namespace foldkit::plotter {

struct HpglOptions {
  double units_per_mm = 40;  // 1016 per inch; 1021/in (HP7475A) is 40.1968
  bool flip_y = true;        // device y = (sheet height - layout y)
  bool swap_xy = false;      // device x along the feed (some cutters)
  double max_width_mm = 0;   // cut area along device x; 0 = the sheet
  double max_length_mm = 0;  // cut area along device y; 0 = the sheet
};

// Throws InputError naming the page and path for any coordinate outside the sheet/cut area.
EncodedJob encode_hpgl(const PlannedJob& job, const HpglOptions& options = {});

}  // namespace foldkit::plotter
