// The Silhouette (Graphtec GPGL) machines we know, as data: USB identity, name, tool holders,
// speed/force ranges, mats and cut area, command dialect and end-of-job sequence. Adding a
// machine is adding a row (docs/plotters.md). Every value's source is cited beside its row
// in silhouette_model.cpp.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace foldkit::plotter {

// Which command sequence a machine gets. Each follows a capture or a reference driver
// (docs/plotters.md, "What foldkit sends and why").
enum class GpglDialect {
  // Cameo, Cameo 2, Portrait, Portrait 2, Curio: no `TG`, no `J`, no ",n" holder suffixes;
  // `FW`, `FY1`, `FN0 TB50,0`, `FE0,0`, `\0,0 Z L0 FE0,0 FF0,0,0` before the strokes, end `H`
  // (inkscape-silhouette Graphtec.py setup()/plot(), robocut Plotter.cpp Cut()).
  Legacy,
  // Cameo 3: `TG FN0 TB50,0 \ Z`, `J n`, ",n" suffixes, end `L0 \0,0 M0,0 J0 FN0 TB50,0`
  // (Silhouette Studio's USB captures of a Cameo 3, V1.60).
  Cameo3,
  // Cameo 4 and later, Portrait 3/4: the Cameo 3 sequence plus `TJ0`/`TJ3` (acceleration) and
  // force and knife offset sent twice (inkscape-silhouette Graphtec.py setup(), PRODUCT_LINE_CAMEO4).
  Cameo4,
};

struct SilhouetteModel {
  std::string key;   // CLI name, e.g. "cameo3"
  std::string name;  // e.g. "Silhouette Cameo 3"
  std::uint16_t vendor_id = 0x0b4d;
  std::uint16_t product_id = 0;
  std::string fg_prefix;  // what `FG` answers starts with, e.g. "CAMEO 3"
  int tool_holders = 1;
  bool autoblade = false;              // holder 1 can take an AutoBlade (`TF depth,1`)
  int speed_max = 10;                  // speeds are 1..speed_max
  int force_max = 33;                  // forces are 1..force_max
  int mat_small = 1;                   // `TG` code of the machine's standard mat
  int mat_long = 2;                    // `TG` code of the long mat (0 if none)
  double mat_small_length_mm = 304.8;  // feed length the standard mat covers
  double cut_width_mm = 304.8;         // along the carriage
  double cut_length_mm = 3000;         // along the feed (rolls / long mats)
  GpglDialect dialect = GpglDialect::Cameo3;
  // False where neither a capture nor a reference driver confirms the row's width, mats or
  // identity: `foldkit plotters --models` says so and docs/plotters.md lists what is missing.
  bool confirmed = true;
};

const char* to_string(GpglDialect d);

// All known models, in a stable order.
const std::vector<SilhouetteModel>& silhouette_models();

// By CLI key ("cameo3"); nullptr if unknown.
const SilhouetteModel* find_silhouette_model(const std::string& key);

// By USB identity; nullptr if not a known plotter.
const SilhouetteModel* find_silhouette_model(std::uint16_t vendor_id, std::uint16_t product_id);

}  // namespace foldkit::plotter
