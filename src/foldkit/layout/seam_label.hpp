// Seam labels: the short names both sides of a seam carry, the rule that flags labels reading
// as another label when turned upside down, and fitting a label into a face along an edge.
#pragma once

#include <string>

#include "foldkit/geometry/vec.hpp"

namespace foldkit {

// 0 -> "A", 25 -> "Z", 26 -> "AA", 27 -> "AB", ... (bijective base 26); or the 1-based number.
std::string seam_label_text(int index, bool letters);

// True when the text turned by 180 degrees reads as a *different* valid label: every
// character has an upside-down counterpart (0 1 8 6<->9 for digits; H I N O S X Z and M<->W for
// capitals) and the turned string differs (6, 9, 66, 18, 86, MW are flagged; 8, 69, 11, SOS not).
bool reads_differently_rotated(const std::string& text);

// Estimated advance width of `text` in ems of DejaVu Sans (capitals and digits).
double text_width_em(const std::string& text);

// Where a text box goes inside triangle (a, b, c), along edge a-b, upright with its foot
// towards the edge (page coordinates: y down).
struct LabelPlacement {
  Vec2 center;           // centre of the box
  Vec2 along;            // unit reading direction
  double angle_deg = 0;  // reading direction from +x towards +y
  double size_mm = 0;    // font size
  bool fits = false;     // false: even min_size does not fit (placed at min_size anyway)
};
LabelPlacement place_label_along_edge(Vec2 a, Vec2 b, Vec2 c, double width_em, double min_size, double max_size);

// Height of capitals and digits in ems (DejaVu Sans: 0.729).
constexpr double kCapHeightEm = 0.73;

}  // namespace foldkit
