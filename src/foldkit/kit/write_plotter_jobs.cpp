#include "foldkit/kit/write_plotter_jobs.hpp"

#include "foldkit/io/atomic_file.hpp"
#include "foldkit/plotter/cut_job.hpp"
#include "foldkit/plotter/encode_gpgl.hpp"
#include "foldkit/plotter/encode_hpgl.hpp"
#include "foldkit/plotter/layout_document.hpp"
#include "foldkit/plotter/plan_paths.hpp"

namespace foldkit {

std::vector<std::string> write_plotter_jobs(const std::string& layout_json, const std::string& path_stem,
                                            const PlotterJobOptions& options) {
  using namespace plotter;
  const SilhouetteModel* device = options.device ? options.device : find_silhouette_model("cameo3");
  const LayoutDocument layout = parse_layout(layout_json, path_stem + ".layout.json");
  std::vector<std::string> written;
  for (int page = 0; page < static_cast<int>(layout.pages.size()); ++page) {
    const CutJob job = cut_job_from_layout(layout, page, options.material);
    // Silhouette firmware compensates the drag knife itself; HPGL cutters need it done here
    // (the same choice as `foldkit cut`).
    PlanOptions gpgl_plan;
    const std::string stem = path_stem + "-p" + std::to_string(page + 1);
    write_file_atomic(stem + ".gpgl", encode_gpgl(plan_paths(job, gpgl_plan), *device).bytes);
    written.push_back(stem + ".gpgl");
    if (options.hpgl) {
      PlanOptions hpgl_plan;
      hpgl_plan.blade_offset_mm = options.material.hpgl_blade_offset_mm;
      write_file_atomic(stem + ".hpgl", encode_hpgl(plan_paths(job, hpgl_plan)).bytes);
      written.push_back(stem + ".hpgl");
    }
  }
  return written;
}

}  // namespace foldkit
