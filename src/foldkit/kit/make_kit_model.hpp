// One model of a kit through the whole chain: load (scaled to mm) -> repair to a closed mesh ->
// simplify to the model's face target -> unfold -> certify the linear and uniform folding
// paths -> lay out at the model's height on the kit's paper -> render the PDF. Writes
// <dir>/<name>.net.json, <name>.layout.json, <name>.pdf, one SVG per page (<name>.svg,
// <name>-2.svg, ...) and per page the plotter jobs <name>-p<N>.gpgl and .hpgl.
//
// Unfolding: foldkit's search for a certified linearly foldable net (unfold_mesh,
// src/foldkit/unfold/) by default; or the founding paper's plain genetic unfolder
// (learn/genetic_unfolder), which only looks for an overlap-free net, as a baseline. Either
// way the verdicts are the certified checker's.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "foldkit/kit/kit_spec.hpp"
#include "foldkit/layout/paper_size.hpp"
#include "foldkit/net/net.hpp"
#include "foldkit/plotter/material.hpp"
#include "foldkit/plotter/silhouette_model.hpp"
#include "foldkit/progress.hpp"

namespace foldkit {

enum class KitUnfolder { Search, Genetic };

struct KitModelOptions {
  std::string output_dir;           // must exist
  PaperSize paper;                  // resolved from the kit's paper spec
  std::uint64_t seed = 1;           // unfolding seed (the kit's model seed, or one derived for it)
  KitUnfolder unfolder = KitUnfolder::Search;
  // Search (unfold_mesh): one worker and no time-boxed polishing, so that the net depends only
  // on the seed (several workers race, and polishing stops on the clock). The time limit only
  // matters for models where no linearly foldable net is found.
  double time_limit_seconds = 60;
  int max_pieces = 1;               // > 1: split a net with no linear fold into at most this many
  int population = 400;             // genetic unfolder (the paper's values)
  int generations = -1;             // -1: 200 under 50 faces, 300 otherwise
  int unfold_threads = 0;           // genetic: 0 all cores, 1 serial (when models run in parallel)
  plotter::Material material;       // the kit's material, for the plotter jobs
  const plotter::SilhouetteModel* device = nullptr;  // GPGL jobs for this machine; nullptr: cameo3
  std::string sheet_png_dir;        // not empty: also a 150 dpi PNG per page there (for kit.pdf)
  const CancelToken* cancel = nullptr;
  ProgressCallback progress;
};

struct KitModelResult {
  std::string name;
  std::string error;                // empty on success; else why the model could not be made
  int input_faces = 0;              // after repair
  int faces = 0;                    // after simplification
  double min_angle_deg = 0;         // of the simplified mesh
  std::string unfolder;             // which unfolder made the net
  bool valid_net = false;           // the flat net has no overlapping faces
  PathVerdict linear, uniform;      // certified verdicts (NotChecked when no valid net)
  int seams = 0;                    // glued edges of the net (mesh edges that are not creases)
  int pieces = 0;                   // printed pieces (after splitting to fit the paper)
  int pages = 0;
  double scale = 0;                 // printed mm per model mm
  int copies = 1;                   // to print: kit copies x model copies
  std::uint64_t seed = 0;
  double seconds = 0;               // wall time of the whole chain for this model
  std::vector<std::string> files;   // files written
  std::vector<std::string> sheet_pngs;  // the PNG pages in sheet_png_dir (temporary, not in files)
};

// Never throws for a bad model (the error is in the result, so one broken mesh does not stop a
// kit); throws OutputError when an output cannot be written.
KitModelResult make_kit_model(const KitSpec& kit, const KitModel& model,
                              const KitModelOptions& options);

}  // namespace foldkit
