// The parts of a layout file (docs/layout-format.md) that a cutting plotter needs: pages and
// their tool-tagged paths, in mm, origin top-left, y down. Parsing validates everything so
// that later stages can trust the numbers.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "foldkit/geometry/vec.hpp"

namespace foldkit::plotter {

enum class PathOp { Cut, Score, Draw };
enum class ScoreKind { None, Mountain, Valley };

const char* to_string(PathOp op);
const char* to_string(ScoreKind kind);

struct LayoutPath {
  PathOp op = PathOp::Cut;
  ScoreKind kind = ScoreKind::None;  // Mountain or Valley for score paths, None otherwise
  bool closed = false;               // the last point joins the first (first not repeated)
  bool flat = false;                 // score only: a crease flatter than the layout's threshold
  std::vector<Vec2> points;          // mm on the page
};

struct LayoutPage {
  int index = 0;  // "index" from the file
  double width_mm = 0, height_mm = 0;
  std::vector<LayoutPath> paths;
  bool registration_marks = false;  // print-and-cut marks were printed on this page
};

struct LayoutDocument {
  std::string model;  // for titles; may be empty
  std::vector<LayoutPage> pages;
};

// Parses and validates layout JSON text. Throws InputError (prefixed with `where`, usually the
// file name) naming the page and path of anything malformed: wrong format tag or version,
// missing fields, unknown op or kind, non-finite numbers, too few points, points off the page.
LayoutDocument parse_layout(std::string_view json_text, const std::string& where = "layout");

// read_file + parse_layout.
LayoutDocument read_layout_file(const std::string& path);

}  // namespace foldkit::plotter
