// One model of a kit through the whole chain: load (scaled to mm) -> repair to a closed mesh ->
// simplify to the model's face target -> unfold -> certify the linear and uniform folding
// paths -> lay out at the model's height on the kit's paper -> render the PDF. Writes
// <dir>/<name>.net.json, <name>.layout.json, <name>.pdf, one SVG per page (<name>.svg,
// <name>-2.svg, ...) and per page the plotter jobs <name>-p<N>.gpgl and .hpgl.
//
// Unfolding (unfold/unfolder.hpp's unfold(), one call for both methods): foldkit's search for a
// certified linearly foldable net by default; or the founding paper's plain genetic unfolder,
// which only looks for an overlap-free net, as a baseline. Either way the verdicts are the
// certified checker's.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "foldkit/fold/certify_path.hpp"
#include "foldkit/kit/kit_spec.hpp"
#include "foldkit/layout/layout_result.hpp"
#include "foldkit/layout/paper_size.hpp"
#include "foldkit/net/net.hpp"
#include "foldkit/plotter/material.hpp"
#include "foldkit/plotter/silhouette_model.hpp"
#include "foldkit/progress.hpp"
#include "foldkit/stop.hpp"
#include "foldkit/unfold/unfolder.hpp"

namespace foldkit {

// Where one model of a kit has got to (the CLI draws a bar per model from these).
struct KitProgress {
  int model = 0;  // index in the kit
  std::string name;
  std::string stage;    // load, simplify, unfold, certify, layout, render, plotter jobs, done, failed
  double fraction = 0;  // of this model's whole chain, 0..1
  std::string message;  // detail, e.g. the search's "nets 120, best colliding pairs 3"; the error when failed
};
using KitProgressCallback = std::function<void(const KitProgress&)>;

// How a kit unfolds its models, shared by KitModelOptions and KitOptions (make_kit.hpp), so the
// defaults of `foldkit kit`, `foldkit make`, serve's jobs and the Python module are defined here once.
struct KitUnfolding {
  UnfoldMethod unfolder = UnfoldMethod::Search;
  // The search: one worker, no time-boxed polishing and a budget counted in nets evaluated
  // (stop.budget, `--max-nets`), so that the net depends only on the seed (several workers race,
  // and polishing and time limits stop on the clock). The time limit (stop.seconds) is a safety
  // net: it only ends a search on a machine too slow to evaluate the budget in time, and the
  // report then says so. stop.cancel: Ctrl-C, for every stage of the model (throws Cancelled).
  // The genetic unfolder takes only stop.cancel (its generations bound it).
  Stop stop = Stop::limits(120, 20000);
  int max_pieces = 1;                // > 1: split a net with no linear fold into at most this many
  FoldPath path = FoldPath::Linear;  // search: the folding path the net's certificate is for
  // The genetic unfolder's settings (population, generations: the paper's values by default).
  GeneticOptions genetic;
};

struct KitModelOptions : KitUnfolding {
  std::string output_dir;                            // must exist
  PaperSize paper;                                   // resolved from the kit's paper spec
  std::uint64_t seed = 1;                            // unfolding seed (the kit's model seed, or one derived for it)
  int unfold_threads = 0;                            // genetic: 0 all cores, 1 serial (when models run in parallel)
  plotter::Material material;                        // the kit's material, for the plotter jobs
  const plotter::SilhouetteModel* device = nullptr;  // GPGL jobs for this machine; nullptr: cameo3
  std::string font = "DejaVu Sans";
  bool instructions_page = false;  // <name>.pdf ends with the storyboard page (foldkit make; the kit has its own)
  int index = 0;                   // the model's place in the kit, passed back in progress events
  KitProgressCallback progress;
};

struct KitModelResult {
  std::string name;
  std::string error;                       // empty on success; else why the model could not be made
  int input_faces = 0;                     // after repair
  int faces = 0;                           // after simplification
  double min_angle_deg = 0;                // of the simplified mesh
  bool wrapped = false;                    // prepare_model wrapped the model (--repair)
  double hausdorff = 0;                    // symmetric Hausdorff distance of the folded mesh to the model (x diagonal)
  std::vector<std::string> prepare_notes;  // what prepare_model chose and did, one line each
  std::string unfolder;                    // which unfolder made the net
  bool valid_net = false;                  // the flat net has no overlapping faces
  PathVerdict linear, uniform;             // certified verdicts (NotChecked when no valid net)
  int seams = 0;                           // glued edges of the net (mesh edges that are not creases)
  int pieces = 0;                          // printed pieces (after splitting to fit the paper)
  int pages = 0;
  double scale = 0;  // printed mm per model mm
  int copies = 1;    // to print and cut: kit copies x model copies
  std::uint64_t seed = 0;
  std::int64_t nets_evaluated = 0;             // search: nets tried (the deterministic budget)
  bool search_out_of_time = false;             // search: the time limit, not max_nets, ended it (not reproducible)
  double seconds = 0;                          // wall time of the whole chain for this model
  std::vector<std::string> files;              // files written
  std::vector<std::string> plotter_jobs;       // the GPGL and HPGL files among them, one per page each
  std::shared_ptr<const Net> net;              // the net written (with its verdicts), when one was made
  std::shared_ptr<const LayoutResult> layout;  // when laid out (kit.pdf draws its sheets from it)
};

// Never throws for a bad model (the error is in the result, so one broken mesh does not stop a
// kit); throws OutputError when an output cannot be written.
KitModelResult make_kit_model(const KitSpec& kit, const KitModel& model, const KitModelOptions& options);

}  // namespace foldkit
