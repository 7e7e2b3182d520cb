// The kit stage: every model of a kit through make_kit_model, several at once, then
// report.json in the output folder (format in docs/kits.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "foldkit/kit/kit_spec.hpp"
#include "foldkit/kit/make_kit_model.hpp"

namespace foldkit {

struct KitOptions : KitUnfolding {  // per model, as KitModelOptions: the unfolder, the search's Stop
                                    // (budget: nets; seconds: a safety net only; cancel: the whole kit)
  std::string output_dir;           // created if missing
  std::string paper_templates_dir;  // templates/paper, for the kit's paper name
  std::string templates_dir;        // templates root, for the kit's material (materials/<name>.json)
  std::string device = "cameo3";    // Silhouette model key for the GPGL jobs (plotter/silhouette_model)
  std::uint64_t seed = 1;           // models without their own seed get mix_seed(seed, index)
  int jobs = 1;                     // models made in parallel; each unfolds serially when > 1
  KitProgressCallback progress;     // called from worker threads, serialised by make_kit
};

struct KitResult {
  std::vector<KitModelResult> models;  // in kit order, whatever the job count
  std::string report_path;
  std::string kit_pdf_path;  // DIR/kit.pdf: cover, sheets, storyboards, teacher's page
  int kit_pdf_pages = 0;
  int sheets_to_print = 0;  // sum over models of pages x copies
  bool all_made = false;    // every model laid out (no errors)
  double seconds = 0;
};

// Throws UsageError for an unknown paper or device or jobs < 1, InputError for an unknown
// material, OutputError when the folder or a file
// cannot be written. A model that fails is reported in its result, not thrown.
KitResult make_kit(const KitSpec& kit, const KitOptions& options);

}  // namespace foldkit
