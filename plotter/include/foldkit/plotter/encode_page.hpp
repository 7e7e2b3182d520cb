// One page of a layout to the bytes of a plotter job: the cut job with the material's tool
// settings, its planned order, then GPGL or HPGL. Shared by `foldkit cut` and the plotter jobs
// that `foldkit make` and the kits write beside their sheets, so that both make the same bytes.
#pragma once

#include "foldkit/plotter/cut_job.hpp"
#include "foldkit/plotter/encode_gpgl.hpp"
#include "foldkit/plotter/encode_hpgl.hpp"
#include "foldkit/plotter/plan_paths.hpp"

namespace foldkit::plotter {

struct PageEncoding {
  Protocol protocol = Protocol::Gpgl;
  const SilhouetteModel* model = nullptr;  // GPGL: the machine; nullptr: cameo3
  CutJobOptions cut;
  // Planning; its blade_offset_mm is set here: Silhouette firmware compensates the drag knife
  // itself (0), HPGL cutters need it done by the planner (blade_offset_mm below).
  PlanOptions plan;
  double blade_offset_mm = -1;  // HPGL drag-knife offset; < 0: the material's
  GpglOptions gpgl;
  HpglOptions hpgl;
};

struct EncodedPage {
  PlannedJob plan;  // for summaries: strokes, travel
  EncodedJob job;
};

// Throws what cut_job_from_layout, encode_gpgl and encode_hpgl throw (a page that does not fit
// the machine, a tool setting out of its range).
EncodedPage encode_page(const LayoutDocument& layout, int page, const Material& material,
                        const PageEncoding& encoding = {});

}  // namespace foldkit::plotter
