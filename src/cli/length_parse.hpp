// Lengths as people type them: "60mm", "6 cm", "2.5in", "0.1m" or a bare number in millimetres.
// Header-only and free of CLI11, so that the tests can check the parser directly.
#pragma once

#include <cctype>
#include <charconv>
#include <optional>
#include <string>

namespace foldkit::cli {

// The units a length may carry, as millimetres per unit.
inline std::optional<double> mm_per_length_unit(std::string unit) {
  for (char& c : unit) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (unit.empty() || unit == "mm") return 1.0;
  if (unit == "cm") return 10.0;
  if (unit == "m") return 1000.0;
  if (unit == "in" || unit == "inch" || unit == "inches" || unit == "\"") return 25.4;
  if (unit == "pt") return 25.4 / 72.0;
  return std::nullopt;
}

// Millimetres for `text`, or nullopt when it is not a number followed by an optional known unit.
inline std::optional<double> parse_length_mm(const std::string& text) {
  std::size_t begin = 0, end = text.size();
  while (begin < end && std::isspace(static_cast<unsigned char>(text[begin]))) ++begin;
  while (end > begin && std::isspace(static_cast<unsigned char>(text[end - 1]))) --end;
  if (begin == end) return std::nullopt;
  // from_chars rejects a leading '+', which people do type.
  if (text[begin] == '+') ++begin;
  double value = 0;
  const char* first = text.data() + begin;
  const char* last = text.data() + end;
  const auto [number_end, ec] = std::from_chars(first, last, value);
  if (ec != std::errc() || number_end == first) return std::nullopt;
  std::size_t unit_begin = static_cast<std::size_t>(number_end - text.data());
  while (unit_begin < end && std::isspace(static_cast<unsigned char>(text[unit_begin]))) ++unit_begin;
  const auto scale = mm_per_length_unit(text.substr(unit_begin, end - unit_begin));
  if (!scale) return std::nullopt;
  return value * *scale;
}

// What the error message says a length looks like.
inline constexpr const char* kLengthExamples = "60mm, 6cm, 2.5in or a bare number in mm";

}  // namespace foldkit::cli
