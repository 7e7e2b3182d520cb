// foldkit unfold MODEL [--faces N] [--path linear|uniform] [--seed S] [--time-limit SEC] [--jobs J]
//                      [--max-pieces K] [--height H | --width W | --scale S] [--paper P] -o NET.json
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "command_registry.hpp"
#include "file_kind.hpp"
#include "foldkit/unfold/print_fit_for.hpp"
#include "foldkit/net/net_file.hpp"
#include "foldkit/unfold/unfold.hpp"
#include "foldkit/unfold/unfolder.hpp"
#include "model_input.hpp"
#include "print_size_options.hpp"

namespace foldkit::cli {
namespace {

// What prepare_model did, for the net file's extras (docs/net-format.md).
nlohmann::json prepare_json(const PreparedModel& p, const ModelPrepArgs& args) {
  return {{"repair", args.repair},
          {"part", args.part.empty() ? "default" : args.part},
          {"parts_in_file", p.part_count},
          {"parts_folded", p.parts},
          {"wrapped", p.wrapped},
          {"wrap_alpha_mm", p.wrap.alpha_mm},
          {"wrap_offset_mm", p.wrap.offset_mm},
          {"simplified", p.simplified},
          {"reached_target", p.reached_target},
          {"min_angle_deg", p.min_angle_deg},
          {"hausdorff",
           {{"to_input", p.shape_error.to_reference},
            {"from_input", p.shape_error.from_reference},
            {"symmetric", p.shape_error.symmetric}}},
          {"notes", p.notes}};
}

// The search's flags bind to the library's UnfoldOptions fields (its defaults, defined once).
struct UnfoldArgs {
  std::string model, out, path = to_string(UnfoldOptions{}.path), unit = "auto";
  int faces = 0, slit_pieces = PrintFit{}.slit_extra_pieces;
  UnfoldOptions o;
  ModelPrepArgs prep;
  PrintSizeArgs size;
};

// The print size the net was searched for, for the net file's extras: `layout` uses it when it
// is given no size of its own.
nlohmann::json print_json(const PrintSizeArgs& a, const LayoutOptions& lo, const PrintFit& fit, const UnfoldResult& r) {
  return {{"size", a.height > 0  ? "height"
                   : a.width > 0 ? "width"
                                 : "scale"},
          {"value", lo.size_value},
          {"up", a.up},
          {"paper", lo.paper.name},
          {"paper_mm", {lo.paper.width_mm, lo.paper.height_mm}},
          {"scale", fit.scale},
          {"slit_extra_pieces", fit.slit_extra_pieces},
          {"one_piece_scale", r.one_piece_scale},
          {"fit_pieces", r.fit_pieces}};
}

// The command's flags, bound to the fields of `a`.
void add_unfold_options(CLI::App* cmd, UnfoldArgs& a) {
  cmd->add_option("MODEL", a.model, "Model file (OBJ, OFF, PLY, STL, glTF, GLB)")->required();
  cmd->add_option("-o,--output", a.out,
                  "Net file to write (default: MODEL's name beside it, heart.obj -> heart.net.json)");
  cmd->add_option("--faces", a.faces, "Simplify to this many faces first when the model has more (0: never)");
  cmd->add_option("--path", a.path, "Folding path to certify: linear or uniform")
      ->check(CLI::IsMember({"linear", "uniform"}))
      ->capture_default_str();
  cmd->add_option("--seed", a.o.seed, "Seed of the search (worker j uses seed+j)")->capture_default_str();
  cmd->add_option("--time-limit", a.o.stop.seconds, "Seconds; the best net so far is written when it runs out")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--jobs", a.o.jobs, "Worker threads")->check(CLI::Range(1, 64))->capture_default_str();
  cmd->add_option("--max-pieces", a.o.max_pieces, "When no single net folds, split into at most this many pieces")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--polish", a.o.polish_seconds, "Seconds spent making a found net more compact")
      ->capture_default_str();
  cmd->add_option("--widen-slits", a.o.slit_seconds,
                  "Seconds spent re-cutting a found net so that every seam has room for a glue tab (0: off)")
      ->capture_default_str();
  cmd->add_option("--unit", a.unit,
                  "What one model unit is: auto (m for glTF/GLB, mm for the other formats), mm, cm, m, in")
      ->capture_default_str();
  add_print_size_options(cmd, a.size, ": search for a net whose pieces fit the paper at this size");
  cmd->add_option("--slit-pieces", a.slit_pieces,
                  "With a print size: pieces the search may add so that every seam has room for a glue tab (0: none)")
      ->check(CLI::Range(0, 8))
      ->capture_default_str();
  add_model_prep_options(cmd, a.prep);
}

// The net file's extras: how the search went, the print size it searched for, and what
// prepare_model did.
nlohmann::json unfold_extras(const UnfoldArgs& a, const UnfoldOptions& o, const LayoutOptions& lo,
                             const UnfoldResult& r, const PreparedModel& prepared, int input_faces) {
  nlohmann::json extras = {{"unfold",
                            {{"status", to_string(r.status)},
                             {"path", a.path},
                             {"seconds", r.seconds},
                             {"time_limit", o.stop.seconds},
                             {"jobs", o.jobs},
                             {"evaluations", r.evaluations},
                             {"restarts", r.restarts},
                             {"winning_seed", r.winning_seed},
                             {"input_faces", input_faces},
                             {"pieces", r.pieces},
                             {"narrow_slits", r.narrow_slits},
                             {"narrow_slits_found", r.narrow_slits_found},
                             {"split_into_pieces", r.split_into_pieces}}},
                           {"prepare", prepare_json(prepared, a.prep)}};
  if (a.size.given()) extras["unfold"]["print"] = print_json(a.size, lo, o.print, r);
  return extras;
}

// The summary line of the search's outcome; without a foldable net, the exit code says why.
void print_outcome(const UnfoldArgs& a, const UnfoldOptions& o, const UnfoldResult& r, const TriangleMesh& mesh,
                   CommandContext& ctx) {
  const auto& q = r.net.quality;
  if (r.status == Outcome::Found && r.split_into_pieces) {
    std::printf(
        "%s: no single %s-foldable net found in %.1f s; the best net is split into %d pieces that each "
        "fold %sly (%lld nets, seed %llu)\n",
        a.out.c_str(), a.path.c_str(), r.seconds, r.pieces, a.path.c_str(), static_cast<long long>(r.evaluations),
        static_cast<unsigned long long>(r.winning_seed));
  } else if (r.status == Outcome::Found) {
    std::printf(
        "%s: %s-foldable net of %d faces in %d piece(s), found in %.2f s (%lld nets, seed %llu); "
        "hull-area ratio %.3f, cut length %.0f mm, %d narrow slit(s)\n",
        a.out.c_str(), a.path.c_str(), mesh.num_faces(), r.pieces, r.seconds, static_cast<long long>(r.evaluations),
        static_cast<unsigned long long>(r.winning_seed), q.at("hull_area_ratio"), q.at("cut_length_mm"),
        r.narrow_slits);
  } else {
    std::printf(
        "%s: no single %s-foldable net found in %.1f s (%lld nets). Best net written: %d colliding "
        "pair(s), first faces %d and %d at t = %.3f.%s\n",
        a.out.c_str(), a.path.c_str(), r.seconds, static_cast<long long>(r.evaluations), r.best_colliding_pairs,
        r.verdict.face_a, r.verdict.face_b, r.verdict.time,
        o.max_pieces > 1 ? "" : " Try --max-pieces K to split it into pieces that each fold,");
    if (o.max_pieces <= 1)
      std::printf("or `foldkit plan %s` for a planned (step-by-step) folding sequence of this net.\n", a.out.c_str());
    ctx.exit_code = r.status == Outcome::Cancelled ? kInterrupted : kCollides;
  }
}

// With a print size: what the size means for the sheets, and the largest size that prints in
// one piece, in the user's own terms (mm along the measured axis, or the scale).
void print_fit(const PrintSizeArgs& size, const LayoutOptions& lo, const PrintFit& fit, const UnfoldResult& r) {
  const bool by_scale = size.scale > 0;
  const double limit = by_scale ? r.one_piece_scale : lo.size_value * r.one_piece_scale / fit.scale;
  char one_piece[96];
  std::snprintf(one_piece, sizeof one_piece, by_scale ? "scale %.3g" : "%.0f mm %s", limit,
                size.height > 0 ? "high" : "wide");
  if (r.fit_pieces == 0)
    std::printf("fits %s at this size: %d piece(s); one piece up to %s\n", lo.paper.name.c_str(), r.pieces, one_piece);
  else
    std::printf("split into %d pieces to fit %s at this size (%d more than the net has); one piece fits up to %s\n",
                r.pieces, lo.paper.name.c_str(), r.fit_pieces, one_piece);
}

// Prepares the model, runs the search, writes the net and reports.
void run_unfold(UnfoldArgs& a, CommandContext& ctx) {
  if (a.out.empty()) {
    a.out = output_stem(a.model) + ".net.json";
    std::fprintf(stderr, "no -o given: writing the net to %s\n", a.out.c_str());
  }
  PreparedModel prepared = load_model_for_folding(a.model, a.unit, a.prep, a.faces, ctx);
  const int input_faces = prepared.input.faces;
  TriangleMesh mesh = std::move(prepared.mesh);
  UnfolderOptions uf;  // the certified search (unfolder.hpp's Search method)
  UnfoldOptions& o = uf.common;
  o = a.o;
  o.path = fold_path_from_string(a.path);
  o.stop.cancel = ctx.cancel;
  LayoutOptions lo;  // the layout's own margins, title band and tabs: its print box is ours
  if (a.size.given()) {
    apply_print_size(a.size, lo);
    o.print = print_fit_for(mesh, lo);
    o.print.slit_extra_pieces = a.slit_pieces;
  }
  UnfoldResult r = unfold(mesh, uf, stderr_progress(ctx));
  if (ctx.stderr_is_terminal) std::fprintf(stderr, "\n");
  r.net.source = a.model;
  r.net.generator = "unfold";
  r.net.extras_json = unfold_extras(a, o, lo, r, prepared, input_faces).dump();
  write_net_file(a.out, r.net);
  print_outcome(a, o, r, mesh, ctx);
  if (a.size.given()) print_fit(a.size, lo, o.print, r);
}

CommandRegistrar reg(50, [](CLI::App& app, CommandContext& ctx) {
  auto a = std::make_shared<UnfoldArgs>();
  auto* cmd = app.add_subcommand("unfold", "Search for a net whose folding path is certified collision-free");
  add_unfold_options(cmd, *a);
  cmd->callback([a, &ctx]() { run_unfold(*a, ctx); });
});

}  // namespace
}  // namespace foldkit::cli
