// GPGL decoder: bytes back to tool-tagged strokes in mm. The fake device uses it to
// understand what it was sent, and tests compare its strokes with the layout.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "foldkit/geometry/vec.hpp"

namespace foldkit::plotter {

struct DecodedStroke {
  int holder = 1;            // last `J` (1 if none)
  int force = 0;             // last `FX` for that holder
  int speed = 0;             // last `!` for that holder
  bool blade = false;        // `FC18` (knife offset) in force for that holder
  std::vector<Vec2> points;  // mm, layout axes (x along carriage, y along feed)
};

struct DecodedGpgl {
  std::vector<std::string> commands;  // every ETX-terminated command, escapes as "ESC<n>"
  std::vector<DecodedStroke> strokes;
  int mat = -1;                                  // `TG`
  double area_bottom_mm = 0, area_right_mm = 0;  // `Z`
  bool registration_search = false;              // TB123 or TB23 seen
  bool ended = false;                            // an end of job seen (`J0` of `L0 ... J0 FN0 TB50,0`, `H` or `SO0`)
};

// Throws InputError for a malformed command (bad numbers, odd coordinate count, trailing bytes
// without ETX).
DecodedGpgl decode_gpgl(std::string_view bytes);

}  // namespace foldkit::plotter
