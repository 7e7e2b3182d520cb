#include "foldkit/layout/paper_size.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <utility>
#include <vector>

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

namespace {

// Millimetres per unit of a paper size ("210x297", "21x29.7cm", "8.5x11in"); 0 when unknown.
double paper_unit_mm(std::string unit) {
  std::transform(unit.begin(), unit.end(), unit.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (unit.empty() || unit == "mm") return 1;
  if (unit == "cm") return 10;
  if (unit == "in") return 25.4;
  return 0;
}

// The presets' names as their files spell them (a4.json -> A4), for the message of an unknown name.
std::string preset_names(const std::string& templates_dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(templates_dir, ec)) {
    if (entry.path().extension() != ".json") continue;
    try {
      names.push_back(read_paper_template(entry.path().string()).name);
    } catch (const InputError&) {
      // A broken preset is reported when it is asked for, not in another preset's message.
    }
  }
  std::sort(names.begin(), names.end());
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  return list;
}

// A "WxH[unit]" paper size split into its words: digits with an optional fraction, an x, the
// same again, then letters, with spaces allowed around each. Hand-scanned rather than a
// std::regex: this is the only regex in the tree, and GCC 12's -O1 sanitizer build reports false
// -Wmaybe-uninitialized warnings inside libstdc++'s regex executor.
struct SizeSpecWords {
  std::string width, height, unit;
};

std::optional<SizeSpecWords> scan_size_spec(const std::string& spec) {
  std::size_t i = 0;
  const auto skip_spaces = [&] {
    while (i < spec.size() && std::isspace(static_cast<unsigned char>(spec[i]))) ++i;
  };
  const auto take_while = [&](auto accept) {
    const std::size_t start = i;
    while (i < spec.size() && accept(static_cast<unsigned char>(spec[i]))) ++i;
    return spec.substr(start, i - start);
  };
  const auto is_digit = [](unsigned char c) { return std::isdigit(c) != 0; };
  const auto take_number = [&]() -> std::optional<std::string> {
    std::string number = take_while(is_digit);
    if (number.empty()) return std::nullopt;
    if (i < spec.size() && spec[i] == '.') {
      ++i;
      number.push_back('.');  // not "." + ...: GCC 12 warns falsely (-Wrestrict) on that at -O3
      number += take_while(is_digit);
    }
    return number;
  };
  skip_spaces();
  const auto width = take_number();
  if (!width) return std::nullopt;
  skip_spaces();
  if (i >= spec.size() || (spec[i] != 'x' && spec[i] != 'X')) return std::nullopt;
  ++i;
  skip_spaces();
  const auto height = take_number();
  if (!height) return std::nullopt;
  skip_spaces();
  std::string unit = take_while([](unsigned char c) { return std::isalpha(c) != 0; });
  skip_spaces();
  if (i != spec.size()) return std::nullopt;
  return SizeSpecWords{*width, *height, std::move(unit)};
}

}  // namespace

PaperSize paper_from_spec(const std::string& spec, const std::string& templates_dir) {
  if (const auto size = scan_size_spec(spec)) {
    const double unit = paper_unit_mm(size->unit);
    if (unit == 0) throw UsageError("paper: unknown unit '" + size->unit + "' in " + spec + " (mm, cm or in)");
    PaperSize p{spec, std::stod(size->width) * unit, std::stod(size->height) * unit};
    if (!(p.width_mm > 0 && p.height_mm > 0)) throw UsageError("paper: size must be positive: " + spec);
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
    throw UsageError("paper: unknown paper '" + spec + "' (in any case: " + preset_names(templates_dir) +
                     "; or WxH such as 210x297, 21x29.7cm, 8.5x11in)");
  return read_paper_template(file.string());
}

}  // namespace foldkit
