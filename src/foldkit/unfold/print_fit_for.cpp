#include "foldkit/unfold/print_fit_for.hpp"

#include "foldkit/layout/print_box.hpp"

namespace foldkit {

PrintFit print_fit_for(const TriangleMesh& mesh, const LayoutOptions& page) {
  PrintFit fit;
  fit.scale = print_scale(mesh, page);
  const PrintBox box = print_box(page);
  fit.box_width_mm = box.width_mm;
  fit.box_height_mm = box.height_mm;
  fit.rotation_step_deg = page.rotation_step_deg;
  return fit;
}

}  // namespace foldkit
