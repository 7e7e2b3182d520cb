// The Silhouette (Graphtec GPGL) machines we know, as data: USB identity, name, tool holders,
// speed/force ranges, mats and cut area, command dialect and end-of-job sequence. Adding a
// machine is adding a row (docs/plotters.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace foldkit::plotter {

enum class GpglDialect {
  Modern,  // Cameo 3 and later, Portrait 3 and later: `J n`, per-holder ",n" suffixes, end `L0 ...`
  Legacy,  // Cameo, Cameo 2, Portrait, Portrait 2, Curio: no `J`, no suffixes, end `H`
};

struct SilhouetteModel {
  std::string key;            // CLI name, e.g. "cameo3"
  std::string name;           // e.g. "Silhouette Cameo 3"
  std::uint16_t vendor_id = 0x0b4d;
  std::uint16_t product_id = 0;
  std::string fg_prefix;      // what `FG` answers starts with, e.g. "CAMEO 3"
  int tool_holders = 1;
  bool autoblade = false;     // holder 1 takes an AutoBlade (`TF depth,1`)
  int speed_max = 10;         // speeds are 1..speed_max
  int force_max = 33;         // forces are 1..force_max
  int mat_small = 1;          // `TG` code of the machine's standard mat
  int mat_long = 2;           // `TG` code of the long mat (0 if none)
  double mat_small_length_mm = 304.8;  // feed length the standard mat covers
  double cut_width_mm = 304.8;  // along the carriage
  double cut_length_mm = 3000;  // along the feed (rolls / long mats)
  GpglDialect dialect = GpglDialect::Modern;
};

// All known models, in a stable order.
const std::vector<SilhouetteModel>& silhouette_models();

// By CLI key ("cameo3"); nullptr if unknown.
const SilhouetteModel* find_silhouette_model(const std::string& key);

// By USB identity; nullptr if not a known plotter.
const SilhouetteModel* find_silhouette_model(std::uint16_t vendor_id, std::uint16_t product_id);

}  // namespace foldkit::plotter
