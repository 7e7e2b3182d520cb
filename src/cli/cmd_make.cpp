// foldkit make MODEL [-o OUT.pdf] [--faces N] [--height LENGTH] [--paper A4] [--max-pieces K] [--seed S]
// (and `foldkit MODEL`, main.cpp's shorthand for it). The whole chain for one model, as a
// newcomer expects it from one command: prepare (repair, simplify to a papercraft face count),
// certified unfold (split into the fewest linearly foldable pieces when no single net folds),
// layout with tabs and glue order, and a PDF of the sheets plus a how-it-folds page, with the
// net, the layout, an SVG per sheet and plotter jobs beside it.
//
// The chain is the kit's (make_kit_model): one model of a kit is exactly this, so the two
// commands cannot drift apart, and the same seed gives the same files.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "command_registry.hpp"
#include "file_kind.hpp"
#include "foldkit/error.hpp"
#include "foldkit/kit/make_kit.hpp"
#include "foldkit/kit/make_kit_model.hpp"
#include "foldkit/layout/paper_size.hpp"
#include "foldkit/plotter/material.hpp"
#include "foldkit/plotter/silhouette_model.hpp"
#include "length_option.hpp"
#include "templates_root.hpp"

namespace foldkit::cli {
namespace {

namespace fs = std::filesystem;

// The flags bind to the library's fields (a one-model kit: KitSpec, KitModel, KitModelOptions),
// so their defaults are defined there once: 200 faces (small enough to cut and glue in an hour,
// enough to look like the model), 100 mm, A4, the kit's material, budget and time limit. Only
// --max-pieces has make's own default (8: a newcomer gets a foldable net rather than none).
struct MakeArgs {
  MakeArgs() { o.max_pieces = 8; }
  std::string model, out;
  std::string device = KitOptions{}.device;
  KitSpec kit;
  KitModel m;
  KitModelOptions o;
};

// OUT.pdf: -o as given (a folder gets MODEL's name in it), or MODEL's name beside MODEL.
fs::path pdf_path_for(const MakeArgs& a) {
  if (a.out.empty()) return fs::path(output_stem(a.model) + ".pdf");
  fs::path out(a.out);
  if (fs::is_directory(out) || a.out.back() == '/')
    return out / (fs::path(output_stem(a.model)).filename().string() + ".pdf");
  if (out.extension() != ".pdf")
    throw UsageError("-o " + a.out +
                     ": make writes a PDF (OUT.pdf, or a folder); the net, layout, SVGs and "
                     "plotter jobs go beside it");
  return out;
}

// The kit's progress events drawn as one bar for the whole chain.
KitProgressCallback one_bar(const CommandContext& ctx) {
  ProgressCallback bar = stderr_progress(ctx);
  return [bar](const KitProgress& e) {
    std::string what = e.stage;
    if (!e.message.empty() && e.stage != "failed") what += ": " + e.message;
    bar(ProgressEvent{"make", e.fraction, what});
  };
}

const char* verdict_text(const PathVerdict& v) {
  switch (v.status) {
    case PathVerdict::Status::Free: return "certified collision-free";
    case PathVerdict::Status::Collides: return "collides";
    case PathVerdict::Status::Unknown: return "not decided";
    case PathVerdict::Status::NotChecked: break;
  }
  return "not checked";
}

void run_make(const MakeArgs& a, CommandContext& ctx) {
  if (!fs::is_regular_file(a.model)) throw InputError(a.model, "no such file");
  const fs::path pdf = pdf_path_for(a);
  // No folder in OUT: the current one, and file names without a "./" in front.
  const fs::path dir = pdf.parent_path();
  const std::string name = pdf.stem().string();
  std::error_code ec;
  if (!dir.empty()) fs::create_directories(dir, ec);
  if (!fs::is_directory(dir.empty() ? fs::path(".") : dir))
    throw OutputError(dir.string(), "cannot create the output folder");

  const std::string root = templates_root();
  KitSpec kit = a.kit;
  kit.path = a.model;
  kit.title = name;
  KitModel model = a.m;
  model.name = name;
  model.mesh = model.mesh_path = a.model;
  model.seed = a.o.seed;

  KitModelOptions o = a.o;
  o.output_dir = dir.string();
  o.paper = paper_from_spec(kit.paper, root + "/paper");
  o.material = plotter::load_material(plotter::find_templates_dir(root), kit.material);
  o.device = plotter::find_silhouette_model(a.device);
  if (!o.device)
    throw UsageError("--device " + a.device + " is not a known Silhouette model (foldkit cut --list-devices)");
  o.instructions_page = true;
  o.stop.cancel = ctx.cancel;
  o.progress = one_bar(ctx);

  const KitModelResult r = make_kit_model(kit, model, o);
  if (ctx.cancel && ctx.cancel->requested()) {
    ctx.exit_code = kInterrupted;
    return;
  }
  if (!r.error.empty()) {
    for (const std::string& f : r.files) std::printf("%s\n", f.c_str());
    throw InputError(a.model, r.error);
  }

  for (const std::string& note : r.prepare_notes) std::fprintf(stderr, "%s: %s\n", a.model.c_str(), note.c_str());
  std::fflush(stderr);
  // The summary: what was made, whether it folds, and where every file is.
  std::printf("%s: %d faces", name.c_str(), r.faces);
  if (r.input_faces != r.faces) std::printf(" (simplified from %d)", r.input_faces);
  if (r.wrapped) std::printf(", wrapped into one closed shell");
  std::printf(", %d piece%s on %d page%s of %s, %.0f mm tall\n", r.pieces, r.pieces == 1 ? "" : "s", r.pages,
              r.pages == 1 ? "" : "s", o.paper.name.c_str(), model.height_mm);
  std::printf("folding all creases at once (linear path): %s; uniform path: %s\n", verdict_text(r.linear),
              verdict_text(r.uniform));
  std::printf("files (seed %llu: the same seed gives the same files):\n", static_cast<unsigned long long>(r.seed));
  std::size_t width = 0;
  for (const std::string& f : r.files) width = std::max(width, f.size());
  for (const std::string& f : r.files) {
    const char* what = "";
    if (fs::path(f).filename() == pdf.filename()) what = "  <- print this (sheets, then how it folds)";
    else if (f.ends_with(".net.json")) what = "  the net (foldkit check / export / simulate)";
    else if (f.ends_with(".layout.json")) what = "  the layout (foldkit cut)";
    else if (f.ends_with(".svg")) what = "  a sheet as SVG";
    else if (f.ends_with(".gpgl") || f.ends_with(".hpgl"))
      what = "  plotter job of a sheet (foldkit cut, or any plotter tool)";
    std::printf("  %-*s%s\n", static_cast<int>(width), f.c_str(), what);
  }
  if (r.search_out_of_time)
    std::printf("note: the time limit ended the search before --max-nets: a rerun may give another net\n");
  if (r.linear.status != PathVerdict::Status::Free) {
    std::printf(
        "no linearly foldable net in %d piece%s: try a larger --max-pieces, fewer --faces, or "
        "`foldkit plan %s` for a step-by-step folding\n",
        o.max_pieces, o.max_pieces == 1 ? "" : "s", r.files.front().c_str());
    ctx.exit_code = kCollides;
  }
}

CommandRegistrar reg(5, [](CLI::App& app, CommandContext& ctx) {
  auto a = std::make_shared<MakeArgs>();
  auto* cmd = app.add_subcommand(
      "make", "A model to a printable PDF with instructions, in one step (`foldkit MODEL` for short)");
  cmd->add_option("MODEL", a->model, "Model file (OBJ, OFF, PLY, STL, glTF, GLB)")->required();
  cmd->add_option("-o,--output", a->out,
                  "The PDF to write (or a folder); the net, layout, SVGs and plotter jobs go beside it "
                  "(default: MODEL's name beside MODEL, e.g. heart.obj -> heart.pdf)");
  cmd->add_option("--faces", a->m.faces, "Simplify to this many faces when the model has more")
      ->check(CLI::Range(4, 100000))
      ->capture_default_str();
  add_length_option(cmd, "--height", a->m.height_mm, "Height of the folded model")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--paper", a->kit.paper, "Paper: A4, Letter, A3 (any case) or WxH (210x297, 8.5x11in)")
      ->capture_default_str();
  cmd->add_option("--max-pieces", a->o.max_pieces,
                  "When no single net folds linearly, split it into the fewest pieces that do, at most this many")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  cmd->add_option("--seed", a->o.seed, "Seed of the search: the same seed gives the same files")->capture_default_str();
  cmd->add_option("--max-nets", a->o.stop.budget,
                  "Search budget in nets tried (keeps the result independent of the machine)")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{100000000}))
      ->capture_default_str();
  cmd->add_option("--time-limit", a->o.stop.seconds, "Safety limit of the search in seconds")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--unit", a->m.unit, "What one model unit is: auto (m for glTF/GLB, mm otherwise), mm, cm, m, in")
      ->check(CLI::IsMember({"auto", "mm", "cm", "m", "in"}))
      ->capture_default_str();
  cmd->add_option("--repair", a->m.repair,
                  "auto: wrap a model that is not one closed shell; wrap: always; none: refuse")
      ->check(CLI::IsMember({"auto", "wrap", "none"}))
      ->capture_default_str();
  cmd->add_option("--part", a->m.part,
                  "What to fold: all, largest, or a part's index or name (foldkit info lists them)");
  cmd->add_option("--material", a->kit.material, "Material of the plotter jobs (templates/materials)")
      ->capture_default_str();
  cmd->add_option("--device", a->device, "Silhouette model of the GPGL jobs (foldkit cut --list-devices)")
      ->capture_default_str();
  CommandContext* c = &ctx;
  cmd->callback([a, c] { run_make(*a, *c); });
});

}  // namespace
}  // namespace foldkit::cli
