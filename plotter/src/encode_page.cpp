#include "foldkit/plotter/encode_page.hpp"

namespace foldkit::plotter {

EncodedPage encode_page(const LayoutDocument& layout, int page, const Material& material,
                        const PageEncoding& encoding) {
  const bool hpgl = encoding.protocol == Protocol::Hpgl;
  const CutJob job = cut_job_from_layout(layout, page, material, encoding.cut);
  PlanOptions plan = encoding.plan;
  plan.blade_offset_mm =
      hpgl ? (encoding.blade_offset_mm >= 0 ? encoding.blade_offset_mm : material.hpgl_blade_offset_mm) : 0;
  EncodedPage out;
  out.plan = plan_paths(job, plan);
  if (hpgl) {
    out.job = encode_hpgl(out.plan, encoding.hpgl);
  } else {
    const SilhouetteModel* model = encoding.model ? encoding.model : find_silhouette_model("cameo3");
    out.job = encode_gpgl(out.plan, *model, encoding.gpgl);
  }
  return out;
}

}  // namespace foldkit::plotter
