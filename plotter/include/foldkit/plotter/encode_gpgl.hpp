// Silhouette GPGL encoder: a pure function from a planned job to bytes.
// 20 units per mm; `M y,x` / `D y,x` with y along the feed (layout y, down) and x along the
// carriage (layout x); every command ends with ETX (0x03), no commas between commands.
// Escape sequences (init, status) are the sender's business and never appear in the job.
// The set-up, tool and end-of-job commands follow, per dialect (silhouette_model.hpp),
// Silhouette Studio's Cameo 3 captures or the reference drivers; docs/plotters.md quotes the
// line each one follows.
#pragma once

#include "foldkit/plotter/encoded_job.hpp"
#include "foldkit/plotter/plan_paths.hpp"
#include "foldkit/plotter/silhouette_model.hpp"

namespace foldkit::plotter {

enum class JobEnd {
  Home,      // back to the origin (Cameo 3+: `L0 \0,0 M0,0 J0 FN0 TB50,0`; older: `H`)
  FeedPast,  // `M<bottom>,0` then `SO0`: leave the sheet past the job (Graphtec.py "below")
};

struct RegistrationMarks {
  // Defaults are the A4 print-and-cut marks: origin 15 mm / 20 mm, 180 x 230 mm apart.
  double left_mm = 15, top_mm = 20;
  double width_mm = 180, height_mm = 230;
  bool automatic_search = true;  // TB123 (optical search) rather than TB23 (manual)
  // TB123's search starts this far above and left of the top-left mark, clamped at 0:
  // inkscape-silhouette Graphtec.py starts 10 mm before it; starting on the mark can miss it
  // when the sheet sits a little off on the mat. The tolerance is this margin: a mark up to
  // search_margin_mm above/left of where the layout put it is still found.
  double search_margin_mm = 10;
  // After the search the machine's origin is the top-left mark, so coordinates are sent
  // relative to it (an assumption from public drivers, to be checked on hardware).
  bool relative_to_marks = true;
};

struct GpglOptions {
  int mat = -1;  // `TG` code; -1: the model's standard or long mat by sheet length
  JobEnd end = JobEnd::Home;
  RegistrationMarks marks;  // used when the job's page has registration_marks
  // Coordinate pairs per `D`. 1: no capture and no reference driver sends more (Silhouette
  // Studio uses its binary `BE` form instead), and a firmware that honoured only the first pair
  // would cut chords. More is an experiment for a machine where it is confirmed (none is).
  int max_points_per_draw = 1;
};

// Throws InputError naming the page and path if any coordinate lies outside the sheet or the
// model's cut area, and UsageError if a tool setting is outside the model's ranges (speed,
// force, holder) or a cut path's holder holds no blade. Nothing is returned, so nothing can be
// sent, unless every point fits.
EncodedJob encode_gpgl(const PlannedJob& job, const SilhouetteModel& model, const GpglOptions& options = {});

}  // namespace foldkit::plotter
