#include "print_size_options.hpp"

#include <cstdlib>
#include <nlohmann/json.hpp>

#include "foldkit/error.hpp"
#include "foldkit/layout/paper_size.hpp"
#include "length_option.hpp"
#include "templates_root.hpp"

namespace foldkit::cli {

std::string paper_templates_dir() { return templates_root() + "/paper"; }

void add_print_size_options(CLI::App* cmd, PrintSizeArgs& a, const std::string& size_purpose) {
  auto* h = add_length_option(cmd, "--height", a.height, "Height of the folded model along the up axis" + size_purpose);
  auto* w = add_length_option(cmd, "--width", a.width, "Width of the folded model along x" + size_purpose);
  auto* s = cmd->add_option("--scale", a.scale, "Printed mm per model mm" + size_purpose);
  h->excludes(w)->excludes(s);
  w->excludes(s);
  cmd->add_option("--up", a.up, "Model axis that --height measures: x, y, z")
      ->check(CLI::IsMember({"x", "y", "z"}))
      ->capture_default_str();
  cmd->add_option("--paper", a.paper, "Paper: A4, Letter, A3 in any case (templates/paper) or WxH (210x297, 8.5x11in)")
      ->capture_default_str();
}

void apply_print_size(const PrintSizeArgs& a, LayoutOptions& o) {
  o.paper = paper_from_spec(a.paper, paper_templates_dir());
  if (a.given()) {
    o.size = a.height > 0  ? LayoutOptions::Size::Height
             : a.width > 0 ? LayoutOptions::Size::Width
                           : LayoutOptions::Size::Scale;
    o.size_value = a.height > 0 ? a.height : a.width > 0 ? a.width : a.scale;
  } else if (a.height < 0 || a.width < 0 || a.scale < 0) {
    throw UsageError("--height, --width and --scale must be > 0");
  }
  o.up_axis = a.up == "x" ? 0 : a.up == "y" ? 1 : 2;
}

bool use_searched_print_size(const std::string& net_extras_json, bool paper_given, PrintSizeArgs& a) {
  if (a.given()) return false;
  const nlohmann::json extras = nlohmann::json::parse(net_extras_json, nullptr, false);
  if (!extras.is_object() || !extras.contains("unfold") || !extras["unfold"].is_object()) return false;
  const nlohmann::json& p = extras["unfold"].value("print", nlohmann::json::object());
  if (!p.is_object() || !p.contains("value") || !p["value"].is_number() || !(p["value"].get<double>() > 0))
    return false;
  const std::string size = p.value("size", "");
  const double value = p["value"].get<double>();
  if (size == "height") a.height = value;
  else if (size == "width") a.width = value;
  else if (size == "scale") a.scale = value;
  else return false;
  const std::string up = p.value("up", "y");
  if (up == "x" || up == "y" || up == "z") a.up = up;
  if (!paper_given && p.contains("paper_mm") && p["paper_mm"].is_array() && p["paper_mm"].size() == 2 &&
      p["paper_mm"][0].is_number() && p["paper_mm"][1].is_number()) {
    const std::string name = p.value("paper", "");
    // A preset by name (its margins and orientation as the user chose it), else its size.
    a.paper = !name.empty() ? name
                            : std::to_string(p["paper_mm"][0].get<double>()) + "x" +
                                  std::to_string(p["paper_mm"][1].get<double>());
  }
  return true;
}

}  // namespace foldkit::cli
