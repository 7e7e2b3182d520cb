#include "foldkit/kit/make_kit_model.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "foldkit/error.hpp"
#include "foldkit/fold/certify_path.hpp"
#include "foldkit/io/atomic_file.hpp"
#include "foldkit/kit/kit_pdf_pages.hpp"
#include "foldkit/kit/write_kit_pdf.hpp"
#include "foldkit/kit/write_plotter_jobs.hpp"
#include "foldkit/layout/layout_net.hpp"
#include "foldkit/layout/layout_to_json.hpp"
#include "foldkit/learn/genetic_unfolder.hpp"
#include "foldkit/mesh/load_mesh.hpp"
#include "foldkit/mesh/mesh_topology.hpp"
#include "foldkit/mesh/prepare_mesh.hpp"
#include "foldkit/mesh/prepare_model.hpp"
#include "foldkit/net/flat_overlap.hpp"
#include "foldkit/net/net_file.hpp"
#include "foldkit/render/render_layout.hpp"
#include "foldkit/unfold/print_fit_for.hpp"
#include "foldkit/unfold/unfold.hpp"

namespace foldkit {

namespace {

void step(const KitModelOptions& o, const KitModel& m, double fraction, const std::string& stage,
          const std::string& message = {}) {
  if (o.progress) o.progress(KitProgress{o.index, m.name, stage, fraction, message});
}

// The net file without the checker's wall times: the kit's files must be byte-identical
// across runs with the same seed, and the times are in report.json.
void write_net_file_without_times(const std::string& path, const Net& net) {
  nlohmann::json j = nlohmann::json::parse(net_to_json(net));
  if (j.contains("verdicts") && j["verdicts"].is_object())
    for (auto& [key, v] : j["verdicts"].items())
      if (v.is_object()) v.erase("seconds");
  write_file_atomic(path, j.dump(1) + "\n");
}

// The kit's sheets for one model: its paper, the model's height along y.
LayoutOptions kit_layout_options(const KitModelOptions& options, const KitModel& model) {
  LayoutOptions lo;
  lo.paper = options.paper;
  lo.size = LayoutOptions::Size::Height;
  lo.size_value = model.height_mm;
  lo.up_axis = 1;
  lo.net_name = model.name + ".net.json";
  return lo;
}

// Loads, repairs and simplifies the model; records what that did in r.
PreparedModel load_and_prepare(const KitModel& model, const KitModelOptions& options, KitModelResult& r) {
  step(options, model, 0.0, "load");
  LoadOptions load;
  load.unit_mm = unit_to_mm(model.unit);
  TriangleMesh raw = load_mesh(model.mesh_path, load);
  raw.name = model.name;

  step(options, model, 0.1, "prepare");
  PrepareOptions prep;
  prep.repair = repair_mode_from_string(model.repair);
  prep.part = model.part;
  prep.target_faces = model.faces;
  PreparedModel simplified = prepare_model(raw, model.mesh_path, prep);
  simplified.mesh.name = model.name;
  r.input_faces = simplified.input.faces;
  r.faces = simplified.mesh.num_faces();
  r.min_angle_deg = simplified.min_angle_deg;
  r.wrapped = simplified.wrapped;
  r.hausdorff = simplified.shape_error.symmetric;
  r.prepare_notes = simplified.notes;
  return simplified;
}

// The net, by the kit's unfolder (unfold/unfolder.hpp, one call for both). The search looks for
// a net whose folding along options.path is certified collision-free and whose pieces fit the
// kit's paper; the genetic unfolder for any overlap-free net (it does not target foldability).
// Sets *failure when the net overlaps itself.
Net unfold_model(const TriangleMesh& mesh, const KitModel& model, const KitModelOptions& options, KitModelResult& r,
                 std::string* failure) {
  const bool search = options.unfolder == UnfoldMethod::Search;
  UnfolderOptions uf;
  uf.method = options.unfolder;
  uf.genetic = options.genetic;
  UnfoldOptions& uo = uf.common;
  uo.seed = options.seed;
  uo.stop = options.stop;
  if (!search) uo.stop = Stop{}, uo.stop.cancel = options.stop.cancel;  // the generations bound it
  uo.jobs = search ? 1 : options.unfold_threads;
  uo.path = options.path;
  uo.polish_seconds = 0;
  // Widening slits ends by its own move counts long before this cap, so the kit's nets
  // stay the same from run to run however loaded the machine is.
  uo.slit_seconds = std::max(options.stop.seconds, 30.0);
  uo.max_pieces = options.max_pieces;
  // Nets whose pieces fit the kit's paper at the model's height (the layout below uses the
  // same box); fitting too ends by its move counts, not the clock.
  if (search) uo.print = print_fit_for(mesh, kit_layout_options(options, model));
  uo.print.fit_seconds = uo.slit_seconds;
  const ProgressCallback unfold_progress = [&](const ProgressEvent& e) {
    step(options, model, 0.2 + 0.4 * std::max(0.0, e.fraction), "unfold", e.message);
  };
  const UnfoldResult u = unfold(mesh, uf, search ? unfold_progress : ProgressCallback{});
  if (u.status == Outcome::Cancelled) throw Cancelled(model.name);
  if (search) {
    r.nets_evaluated = u.evaluations;
    r.search_out_of_time = u.out_of_time;
    r.unfolder = std::string("search (unfold/unfold_mesh, ") + to_string(options.path) + " path)";
    (options.path == FoldPath::Uniform ? r.uniform : r.linear) = u.verdict;
    const auto overlaps = flat_overlaps(u.net);
    r.valid_net = overlaps.empty();
    if (!r.valid_net)
      *failure = "no overlap-free net found in " + std::to_string(u.evaluations) + " nets (" +
                 std::to_string(overlaps.size()) + " overlapping face pairs)";
  } else {
    r.unfolder = "genetic (learn/genetic_unfolder, stop at first valid net)";
    r.valid_net = u.status == Outcome::Found;
    if (!r.valid_net)
      *failure = "no overlap-free net found (" + std::to_string(u.best_colliding_pairs) +
                 " overlapping face pairs in the best net after " + std::to_string(u.generations) + " generations)";
  }
  return u.net;
}

// The search certified its own path; the other one (both for the genetic unfolder) is
// certified here.
void certify_paths(Net& net, const KitModel& model, const KitModelOptions& options, KitModelResult& r) {
  step(options, model, 0.6, "certify");
  CertifyOptions co;
  co.stop.cancel = options.stop.cancel;
  const bool searched = options.unfolder == UnfoldMethod::Search;
  if (!searched || options.path != FoldPath::Linear) r.linear = certify_path(net, FoldPath::Linear, co).verdict;
  if (!searched || options.path != FoldPath::Uniform) r.uniform = certify_path(net, FoldPath::Uniform, co).verdict;
  net.verdicts["linear"] = r.linear;
  net.verdicts["uniform"] = r.uniform;
}

// Lays the net out on the kit's paper and writes the layout, the sheets (PDF, SVG) and the
// plotter jobs.
void lay_out_and_write(const Net& net, const KitModel& model, const KitModelOptions& options, KitModelResult& r) {
  const std::filesystem::path dir(options.output_dir);
  step(options, model, 0.8, "layout");
  LayoutOptions lo = kit_layout_options(options, model);
  lo.stop.cancel = options.stop.cancel;
  const LayoutResult layout = layout_net(net, lo);
  r.pieces = static_cast<int>(layout.pieces.size());
  r.pages = static_cast<int>(layout.pages.size());
  r.scale = layout.scale;
  const std::string layout_path = (dir / (model.name + ".layout.json")).string();
  const std::string layout_json = layout_to_json(layout);
  write_file_atomic(layout_path, layout_json);
  r.files.push_back(layout_path);
  step(options, model, 0.85, "render");
  // The PDF is drawn here rather than by render_layout so that it carries no creation date.
  const std::string pdf_path = (dir / (model.name + ".pdf")).string();
  write_sheets_pdf(layout, pdf_path, options.font, options.instructions_page ? &net : nullptr, model.name);
  r.files.push_back(pdf_path);
  RenderOptions ro;
  ro.font = options.font;
  for (const std::string& f : render_layout(layout, ro, (dir / (model.name + ".svg")).string())) r.files.push_back(f);
  step(options, model, 0.95, "plotter jobs");
  PlotterJobOptions po;
  po.material = options.material;
  po.device = options.device;
  for (const std::string& f : write_plotter_jobs(layout_json, (dir / model.name).string(), po)) {
    r.files.push_back(f);
    r.plotter_jobs.push_back(f);
  }
  r.layout = std::make_shared<const LayoutResult>(layout);
}

}  // namespace

KitModelResult make_kit_model(const KitSpec& kit, const KitModel& model, const KitModelOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  KitModelResult r;
  r.name = model.name;
  r.seed = options.seed;
  r.copies = kit.copies * model.copies;
  try {
    const PreparedModel simplified = load_and_prepare(model, options, r);
    build_topology(simplified.mesh, model.mesh_path);  // a mesh it cannot take fails here, naming the file

    step(options, model, 0.2, "unfold");
    std::string unfold_failure;
    Net net = unfold_model(simplified.mesh, model, options, r, &unfold_failure);
    net.source = model.mesh_path;
    net.generator = "kit: " + r.unfolder;
    net.seed = options.seed;
    if (r.valid_net) certify_paths(net, model, options, r);

    const std::string net_path = (std::filesystem::path(options.output_dir) / (model.name + ".net.json")).string();
    r.seams = count_seams(net);
    write_net_file_without_times(net_path, net);
    r.files.push_back(net_path);
    r.net = std::make_shared<const Net>(net);
    if (!r.valid_net) throw InputError("", unfold_failure + "; not laid out");
    lay_out_and_write(net, model, options, r);
  } catch (const InputError& e) {
    r.error = e.what();
  } catch (const UsageError& e) {  // e.g. a face larger than the page at this height
    r.error = e.what();
  } catch (const Cancelled& e) {  // the model is left out; the kit's own run decides what follows
    r.error = e.what();
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (r.error.empty()) step(options, model, 1.0, "done");
  else step(options, model, 1.0, "failed", r.error);
  return r;
}

}  // namespace foldkit
