#include "foldkit/layout/paper_size.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>

#include "foldkit/error.hpp"
#include "foldkit/io/atomic_file.hpp"

namespace foldkit {

PaperSize read_paper_template(const std::string& path) {
  const std::string text = read_file(path, 1 << 20);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path, std::string("not JSON: ") + e.what());
  }
  PaperSize p;
  try {
    p.name = j.at("name").get<std::string>();
    p.width_mm = j.at("width_mm").get<double>();
    p.height_mm = j.at("height_mm").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path, std::string("bad paper template: ") + e.what());
  }
  if (!(p.width_mm > 0 && p.height_mm > 0)) throw InputError(path, "paper size must be positive");
  return p;
}

PaperSize paper_from_spec(const std::string& spec, const std::string& templates_dir) {
  static const std::regex size_re(R"(^\s*([0-9]+(?:\.[0-9]*)?)\s*[xX]\s*([0-9]+(?:\.[0-9]*)?)\s*(mm)?\s*$)");
  std::smatch m;
  if (std::regex_match(spec, m, size_re)) {
    PaperSize p{spec, std::stod(m[1].str()), std::stod(m[2].str())};
    if (!(p.width_mm > 0 && p.height_mm > 0)) throw UsageError("--paper: size must be positive: " + spec);
    return p;
  }
  std::string lower = spec;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const bool plain = !lower.empty() && std::all_of(lower.begin(), lower.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '-' || c == '_';
  });
  const std::filesystem::path file = std::filesystem::path(templates_dir) / (lower + ".json");
  if (!plain || !std::filesystem::is_regular_file(file))
    throw UsageError("--paper: unknown paper '" + spec + "' (presets in " + templates_dir +
                     ", or WxH in mm)");
  return read_paper_template(file.string());
}

}  // namespace foldkit
