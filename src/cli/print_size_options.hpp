// The printed size of a model: --height/--width/--scale, --up and --paper, shared by the
// commands that lay a net out (layout) and the ones that search for a net that fits the page
// it will be printed on (unfold), so that both read the same words the same way.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "foldkit/layout/layout_net.hpp"

namespace foldkit::cli {

struct PrintSizeArgs {
  double height = 0, width = 0, scale = 0;         // mm of the folded model (height, width) or mm per model mm
  std::string up = "y", paper = PaperSize{}.name;  // the library's default paper
  bool given() const { return height > 0 || width > 0 || scale > 0; }
};

// The paper presets: templates_root()/paper (templates_root.hpp).
std::string paper_templates_dir();

void add_print_size_options(CLI::App* cmd, PrintSizeArgs& args, const std::string& size_purpose);

// Sets paper, size, size_value and up_axis of `o` (size stays FitPage when no size is given).
void apply_print_size(const PrintSizeArgs& args, LayoutOptions& o);

// When `args` give no size: the size (and, unless `paper_given`, the paper) that `unfold` searched
// the net for, from the net file's extras (unfold.print). True when they were used.
bool use_searched_print_size(const std::string& net_extras_json, bool paper_given, PrintSizeArgs& args);

}  // namespace foldkit::cli
