// foldkit layout NET.json [--height MM | --width MM | --scale S] [--paper A4] -o OUT.pdf|svg|png
// Printable sheets of a net (glue tabs, seam labels, fold lines, glue order) and the layout
// file (docs/layout-format.md) the plotter and kit commands read.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "command_registry.hpp"
#include "file_kind.hpp"
#include "foldkit/error.hpp"
#include "foldkit/io/atomic_file.hpp"
#include "foldkit/layout/layout_net.hpp"
#include "foldkit/layout/layout_to_json.hpp"
#include "foldkit/layout/paper_size.hpp"
#include "print_size_options.hpp"
#include "foldkit/net/net_file.hpp"
#include "foldkit/render/render_layout.hpp"
#include "length_option.hpp"

namespace foldkit::cli {
namespace {

struct LayoutArgs {
  std::string net, out, layout_path, labels = "letters";
  PrintSizeArgs size;
  LayoutOptions lo;                  // --margin, --tab-width, --flat-crease-deg, --rotation-step, --gap
  double dpi = RenderOptions{}.dpi;  // bind to the library's fields and defaults
  bool hide_flat = false, color = false, no_color = false, marks = false, instructions = false,
       no_fallback_tabs = false, one_per_page = false, no_glue_strips = false;
};

// The command's flags, bound to the fields of `a`.
void add_layout_options(CLI::App* cmd, LayoutArgs& a) {
  cmd->add_option("NET", a.net, "Net file (JSON, see docs/net-format.md)")->required();
  cmd->add_option("-o,--output", a.out,
                  "Sheets to write: .pdf (all pages), .svg or .png (one file per page) (default: NET's name beside "
                  "it, heart.net.json -> heart.pdf)");
  cmd->add_option("--layout", a.layout_path, "Layout file to write (default: OUT.layout.json beside OUT)");
  add_print_size_options(cmd, a.size, " (default: the size the net was searched for, else the largest that fits)");
  add_length_option(cmd, "--margin", a.lo.margin_mm, "Margin on every side")->capture_default_str();
  add_length_option(cmd, "--tab-width", a.lo.tab_width_mm, "Glue tab width at print size; 0: no tabs")
      ->capture_default_str();
  cmd->add_option("--flat-crease-deg", a.lo.flat_crease_deg, "Creases flatter than this are drawn lightly")
      ->capture_default_str();
  cmd->add_flag("--hide-flat-creases", a.hide_flat, "Leave flat creases out");
  cmd->add_option("--labels", a.labels, "Seam labels: letters (A, B, .. with the glue order number) or numbers")
      ->check(CLI::IsMember({"letters", "numbers"}))
      ->capture_default_str();
  cmd->add_option("--rotation-step", a.lo.rotation_step_deg, "Rotations (deg) tried for the best fit")
      ->capture_default_str();
  cmd->add_option("--dpi", a.dpi, "PNG resolution")->capture_default_str();
  auto* col = cmd->add_flag("--color", a.color, "Fill faces with the model's colours (the default when it has them)");
  cmd->add_flag("--no-color", a.no_color, "Line art only: no face colours")->excludes(col);
  cmd->add_flag("--registration-marks", a.marks,
                "Print Silhouette-style print-and-cut marks (recorded in the layout file); the net stays inside them");
  cmd->add_flag(
      "--instructions", a.instructions,
      "Add the folding storyboard with the glue order and a legend: a last PDF page, or OUT-instructions.png/.svg");
  cmd->add_flag("--no-fallback-tabs", a.no_fallback_tabs,
                "Only full-length trapezoid tabs (no shorter or triangular tabs where those do not fit)");
  cmd->add_flag("--one-piece-per-page", a.one_per_page,
                "Each piece on a page of its own (default: pieces share pages when they fit)");
  add_length_option(cmd, "--gap", a.lo.pack_gap_mm, "Paper kept between pieces that share a page, for the blade")
      ->capture_default_str();
  cmd->add_flag("--no-glue-strips", a.no_glue_strips,
                "No separate glue strips for seams that take no tab (they are then left to tape)");
}

// The layout's options from the flags; without a size of its own, the size the net was
// searched for (recorded in its extras) is used, and said so.
LayoutOptions layout_options(LayoutArgs& a, const Net& net, bool paper_given, CommandContext& ctx) {
  LayoutOptions lo = a.lo;
  if (use_searched_print_size(net.extras_json, paper_given, a.size))
    std::cerr << "no size given: laying the net out at the size unfold searched it for ("
              << (a.size.height > 0  ? "height "
                  : a.size.width > 0 ? "width "
                                     : "scale ")
              << std::max({a.size.height, a.size.width, a.size.scale}) << (a.size.scale > 0 ? "" : " mm") << ", "
              << a.size.paper << ")\n";
  apply_print_size(a.size, lo);
  lo.hide_flat_creases = a.hide_flat;
  lo.labels = a.labels == "numbers" ? LabelStyle::Numbers : LabelStyle::Letters;
  lo.registration_marks = a.marks;
  lo.fallback_tabs = !a.no_fallback_tabs;
  lo.glue_strips = !a.no_glue_strips;
  lo.one_piece_per_page = a.one_per_page;
  if (!(lo.pack_gap_mm >= 0)) throw UsageError("--gap must be >= 0");
  lo.net_name = std::filesystem::path(a.net).filename().string();
  lo.stop.cancel = ctx.cancel;
  lo.progress = stderr_progress(ctx);
  return lo;
}

// The summary on stdout: the layout's counts and warnings, then every file written.
void print_layout_summary(const LayoutResult& layout, const std::vector<std::string>& files,
                          const std::string& layout_path) {
  std::cout << "layout: " << to_string(layout.status) << ", " << layout.pages.size() << " page(s), "
            << layout.pieces.size() << " piece(s)";
  if (layout.pieces_split > 0) std::cout << " (net split into " << layout.pieces.size() << " pieces to fit the paper)";
  std::cout << ", scale " << layout.scale << " mm/mm, " << layout.seams.size() << " seams, " << layout.tabs.size()
            << " tabs (" << layout.tabs_moved << " moved to the other side, " << layout.tabs_reduced << " reduced), "
            << layout.untabbed_seams << " untabbed (" << layout.glue_strips
            << " with a glue strip), pages >= " << layout.pages_lower_bound << " by area\n";
  for (const auto& wmsg : layout.warnings) std::cout << "warning: " << wmsg << "\n";
  for (const auto& f : files) std::cout << f << "\n";
  std::cout << layout_path << "\n";
}

void run_layout(LayoutArgs& a, bool paper_given, CommandContext& ctx) {
  const Net net = read_net_file(a.net);
  if (a.out.empty()) {
    a.out = output_stem(a.net) + ".pdf";
    std::cerr << "no -o given: writing the sheets to " << a.out << "\n";
  }
  const LayoutOptions lo = layout_options(a, net, paper_given, ctx);
  // Ctrl-C: layout_net throws Cancelled (there is no partial layout worth writing), exit 130.
  const LayoutResult layout = layout_net(net, lo);

  RenderOptions ro;
  ro.dpi = a.dpi;
  ro.color_faces = !a.no_color;
  if (a.instructions) ro.instructions = &net;
  std::string layout_path = a.layout_path;
  if (layout_path.empty()) {
    std::filesystem::path p(a.out);
    layout_path = (p.parent_path() / (p.stem().string() + ".layout.json")).string();
  }
  const std::vector<std::string> files = render_layout(layout, ro, a.out);
  write_file_atomic(layout_path, layout_to_json(layout));
  print_layout_summary(layout, files, layout_path);
}

CommandRegistrar reg(60, [](CLI::App& app, CommandContext& ctx) {
  auto a = std::make_shared<LayoutArgs>();
  auto* cmd = app.add_subcommand("layout", "Lay out a net on pages with glue tabs, labels and fold lines");
  add_layout_options(cmd, *a);
  cmd->callback([a, cmd, &ctx]() { run_layout(*a, cmd->count("--paper") > 0, ctx); });
});

}  // namespace
}  // namespace foldkit::cli
