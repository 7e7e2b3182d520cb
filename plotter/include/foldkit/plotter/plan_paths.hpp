// Path planning: the order in which the plotter visits the paths, where closed loops start,
// overcut, and drag-knife compensation for cutters whose firmware does not do it.
//
//   1. score paths first (the sheet is still whole), then draw paths, then cuts;
//   2. a cut that lies inside a closed cut (a hole in a piece) comes before it;
//   3. among the paths allowed next, the nearest one from the current tool position; an open
//      path may be run backwards, a closed loop starts at its vertex nearest the tool;
//   4. closed cuts run on past their start by overcut_mm so the loop is surely severed;
//   5. if blade_offset_mm > 0, blade paths are offset for a drag knife (see blade_offset.hpp).
#pragma once

#include <vector>

#include "foldkit/plotter/cut_job.hpp"

namespace foldkit::plotter {

struct PlanOptions {
  bool optimise_order = true;       // false: keep layout order (still applies overcut/offset)
  double overcut_mm = 0.5;          // on closed cuts; 0 = none
  double blade_offset_mm = 0;       // drag-knife compensation; 0 = none (Silhouette firmware does it)
  double corner_threshold_deg = 5;  // turns sharper than this get a swivel arc
  double arc_step_deg = 15;         // chord angle of swivel arcs
  Vec2 start_mm{0, 0};              // where the tool is before the job
};

// One stroke: move to points.front(), tool down, through every point. Loops are explicit
// (the start repeated, plus overcut).
struct PlannedPath {
  PathOp op = PathOp::Cut;
  ScoreKind kind = ScoreKind::None;
  bool closed = false;  // came from a closed path
  std::vector<Vec2> points;
  ToolSetting tool;
  int passes = 1;
  int source_path = 0;
};

struct PlannedJob {
  int page_number = 0, page_index = 0;
  double width_mm = 0, height_mm = 0;
  bool registration_marks = false;
  std::string material;
  std::vector<PlannedPath> paths;
  double travel_before_mm = 0;  // tool-up travel in layout order, closed loops from point 0
  double travel_after_mm = 0;   // tool-up travel in the planned order
  double tool_down_mm = 0;      // length of all strokes (with passes)
};

PlannedJob plan_paths(const CutJob& job, const PlanOptions& options = {});

// Tool-up travel of a sequence of strokes starting from `start` (no return at the end).
double travel_distance_mm(const std::vector<PlannedPath>& paths, Vec2 start);

}  // namespace foldkit::plotter
