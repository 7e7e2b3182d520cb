// Paper sizes: the presets live as data in templates/paper/*.json; "WxH" gives any size in mm.
#pragma once

#include <string>

namespace foldkit {

struct PaperSize {
  std::string name = "A4";
  double width_mm = 210;
  double height_mm = 297;
};

// Reads one preset file ({"name": "A4", "width_mm": 210, "height_mm": 297}). Throws InputError.
PaperSize read_paper_template(const std::string& path);

// `spec` is a preset name (case-insensitive; looked up as <templates_dir>/<lowercase>.json) or
// "WxH" in millimetres, or with a unit after it ("300x200", "21x29.7cm", "8.5x11in"). Throws
// UsageError for an unknown name (listing the presets) or a bad size.
PaperSize paper_from_spec(const std::string& spec, const std::string& templates_dir);

}  // namespace foldkit
