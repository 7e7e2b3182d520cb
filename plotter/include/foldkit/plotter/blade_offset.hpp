// Drag-knife compensation. A drag knife's tip trails the holder axis by the blade offset, so
// to put the tip on point P while moving in direction d the axis must be at P + offset * d.
// Each segment is shifted forward along its own direction; at a turn sharper than the
// threshold the axis swings round the corner point on an arc of radius offset, which swivels
// the blade to the new direction while its tip stays on the corner.
#pragma once

#include <vector>

#include "foldkit/geometry/vec.hpp"

namespace foldkit::plotter {

struct BladeOffsetOptions {
  double offset_mm = 0.25;
  double corner_threshold_deg = 5;
  double arc_step_deg = 15;
};

// `stroke` is a polyline (loops explicit). Returns the path for the holder axis. Zero-length
// segments are skipped; fewer than two distinct points come back unchanged.
std::vector<Vec2> compensate_blade_offset(const std::vector<Vec2>& stroke, const BladeOffsetOptions& options);

}  // namespace foldkit::plotter
