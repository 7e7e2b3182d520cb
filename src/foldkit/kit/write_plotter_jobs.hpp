// Cutting-plotter jobs for one laid-out model of a kit: per page a Silhouette GPGL file and an
// HPGL file (<stem>-p<N>.gpgl / .hpgl), made from the layout JSON exactly as `foldkit cut`
// would make them, so a teacher can send a page with any plotter tool without foldkit.
#pragma once

#include <string>
#include <vector>

#include "foldkit/plotter/material.hpp"
#include "foldkit/plotter/silhouette_model.hpp"

namespace foldkit {

struct PlotterJobOptions {
  plotter::Material material;                        // cut/score settings
  const plotter::SilhouetteModel* device = nullptr;  // GPGL dialect; nullptr: cameo3
  bool hpgl = true;                                  // also write the HPGL files
};

// Writes the files atomically next to `path_stem` (e.g. DIR/cube -> DIR/cube-p1.gpgl) and
// returns their paths, GPGL then HPGL per page. Throws InputError if a page does not fit
// the device, OutputError when a file cannot be written.
std::vector<std::string> write_plotter_jobs(const std::string& layout_json, const std::string& path_stem,
                                            const PlotterJobOptions& options);

}  // namespace foldkit
