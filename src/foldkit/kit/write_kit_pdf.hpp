// The printable kit: one PDF with a cover page (title, audience, description, the model list
// with its certified verdicts), then per model its sheets and a storyboard page (the model at
// six moments of its certified folding path, flat-shaded), and a teacher's page (materials,
// time estimates for the kit's copies).
#pragma once

#include <string>
#include <vector>

#include "foldkit/kit/kit_spec.hpp"
#include "foldkit/kit/make_kit_model.hpp"
#include "foldkit/net/net.hpp"

namespace foldkit {

struct KitPdfModel {
  const KitModelResult* result = nullptr;
  const Net* net = nullptr;                 // nullptr when the model has no net
  std::vector<std::string> sheet_pngs;      // one PNG per layout page (painted full-page)
};

struct KitPdfOptions {
  double minutes_base = 2;      // time estimate per model copy: base + per_seam x seams
  double minutes_per_seam = 0.4;
  std::string font = "DejaVu Sans";
};

// Number of seams (glued edges) of a net: mesh edges that are not creases of the tree.
int count_seams(const Net& net);

// Writes `path` atomically; returns the number of pages. Throws OutputError.
int write_kit_pdf(const KitSpec& kit, const std::vector<KitPdfModel>& models, const std::string& path,
                  const KitPdfOptions& options = {});

}  // namespace foldkit
