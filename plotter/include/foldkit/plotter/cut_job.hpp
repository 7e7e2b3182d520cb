// A cut job: one sheet's tool-tagged paths in mm with the tool settings the material asks
// for. Built from one page of a layout; still in layout order (plan_paths orders it).
#pragma once

#include <string>
#include <vector>

#include "foldkit/geometry/vec.hpp"
#include "foldkit/plotter/layout_document.hpp"
#include "foldkit/plotter/material.hpp"

namespace foldkit::plotter {

// What a path needs: the cutting knife, a crease or a line.
enum class ToolKind { Blade, ScoringTool, Pen };
const char* to_string(ToolKind k);

// Everything a plotter needs to know to set up a tool; two paths with equal settings need no
// tool change between them.
struct ToolSetting {
  ToolKind kind = ToolKind::Blade;
  int holder = 1;  // 1 left, 2 right
  int force = 14;  // Silhouette force 1..33
  int speed = 5;   // Silhouette speed
  int depth = 0;   // AutoBlade depth, 0 = do not set
  // What sits in `holder` (material `tools`, `foldkit cut --tool1/--tool2`): decides the GPGL
  // tool sequence (knife offset or not) and whether an AutoBlade depth `TF` is sent at all.
  HolderTool tool = HolderTool::AutoBlade;
  double hpgl_force_g = 110;
  double hpgl_velocity_cm_s = 10;
  bool operator==(const ToolSetting&) const = default;
};

struct CutPath {
  PathOp op = PathOp::Cut;
  ScoreKind kind = ScoreKind::None;
  bool closed = false;
  std::vector<Vec2> points;  // mm, origin top-left of the sheet, y down
  ToolSetting tool;
  int passes = 1;
  int source_path = 0;  // index of the path in the layout page (for error messages)
};

struct CutJob {
  int page_number = 0;  // position of the page in the layout (0-based)
  int page_index = 0;   // the page's "index" field
  double width_mm = 0, height_mm = 0;
  bool registration_marks = false;
  std::string material;
  std::vector<CutPath> paths;
};

struct CutJobOptions {
  bool score = true;         // include score (crease) paths
  bool flat_creases = true;  // include creases the layout marks "flat" (barely folded)
  bool draw = false;         // include draw paths (needs a pen in material.pen_holder)
};

// Turns page `page_number` (0-based position) of `layout` into a cut job with the tool
// settings of `material`. Perforated scoring splits each crease into dashes here. Throws
// UsageError if the page does not exist.
CutJob cut_job_from_layout(const LayoutDocument& layout, int page_number, const Material& material,
                           const CutJobOptions& options = {});

}  // namespace foldkit::plotter
