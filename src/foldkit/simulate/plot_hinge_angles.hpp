// The hinge-angle plot of a simulation (as Figure 10 of the founding paper): x = step,
// y = angle in degrees, one line per hinge with its target dotted, axes and a legend.
#pragma once

#include <string>

#include "foldkit/simulate/simulate_net.hpp"

namespace foldkit {

struct HingePlotOptions {
  int width_px = 1000, height_px = 600;  // PNG pixels; the SVG uses the same size in pt
  std::string title;                     // drawn above the plot when not empty
  std::string font = "DejaVu Sans";
  int max_legend_entries = 24;  // further hinges are summarised as "+ N more"
};

// Writes the plot as SVG and/or PNG (empty path: skipped), each atomically.
// Throws OutputError when a file cannot be written.
void plot_hinge_angles(const SimulationResult& result, const std::string& svg_path, const std::string& png_path,
                       const HingePlotOptions& options = {});

}  // namespace foldkit
