// The printable kit: one PDF with a cover page (title, audience, description, the model list
// with its certified verdicts), then per model its sheets (vector, 1:1 at the kit's paper size,
// each saying how many copies to print) and a storyboard page (the model at six moments of its
// certified folding path, flat-shaded), and a teacher's page (what to print and cut how many
// times for the kit's copies, materials, time estimates). The file carries no creation date,
// so the same kit gives the same bytes.
#pragma once

#include <string>
#include <vector>

#include "foldkit/kit/kit_spec.hpp"
#include "foldkit/kit/make_kit_model.hpp"
#include "foldkit/net/net.hpp"

namespace foldkit {

struct KitPdfOptions {
  double minutes_base = 2;  // time estimate per model copy: base + per_seam x seams
  double minutes_per_seam = 0.4;
  std::string font = "DejaVu Sans";
};

// Number of seams (glued edges) of a net: mesh edges that are not creases of the tree.
int count_seams(const Net& net);

// Writes `path` atomically; returns the number of pages. Throws OutputError.
// Models that could not be made are listed on the cover and teacher's page only.
int write_kit_pdf(const KitSpec& kit, const std::vector<KitModelResult>& models, const std::string& path,
                  const KitPdfOptions& options = {});

}  // namespace foldkit
