#include "foldkit/plotter/decode_gpgl.hpp"

#include <cctype>
#include <charconv>
#include <map>

#include "foldkit/error.hpp"
#include "foldkit/plotter/silhouette_protocol.hpp"

namespace foldkit::plotter {

namespace {

std::vector<long> numbers(std::string_view args, const std::string& command) {
  std::vector<long> out;
  if (args.empty()) return out;
  std::size_t pos = 0;
  while (true) {
    const std::size_t comma = args.find(',', pos);
    const std::string_view field = args.substr(pos, comma == std::string_view::npos ? args.npos : comma - pos);
    long v = 0;
    const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
    if (field.empty() || ec != std::errc() || end != field.data() + field.size())
      throw InputError("gpgl", "command \"" + command + "\": \"" + std::string(field) + "\" is not a number");
    out.push_back(v);
    if (comma == std::string_view::npos) break;
    pos = comma + 1;
  }
  return out;
}

// The first number of a command that needs at least one ("J" alone is malformed).
long first(const std::vector<long>& v, const std::string& command) {
  if (v.empty()) throw InputError("gpgl", "command \"" + command + "\" needs a number");
  return v.front();
}

struct HolderState {
  int force = 0, speed = 0;
  bool blade = false;
};

}  // namespace

DecodedGpgl decode_gpgl(std::string_view bytes) {
  DecodedGpgl out;
  std::string current;
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    const char c = bytes[i];
    if (c == gpgl::kEsc && current.empty()) {
      if (i + 1 >= bytes.size()) throw InputError("gpgl", "escape at the end of the data");
      out.commands.push_back("ESC" + std::to_string(static_cast<unsigned char>(bytes[++i])));
    } else if (c == gpgl::kEtx) {
      out.commands.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  if (!current.empty())
    throw InputError("gpgl", "data ends inside a command (\"" + current.substr(0, 20) + "\" without ETX)");

  std::map<int, HolderState> holders;
  int holder = 1;
  Vec2 pos{0, 0};
  bool in_stroke = false;
  auto point = [](long feed, long carriage) { return Vec2{carriage / 20.0, feed / 20.0}; };
  for (const std::string& cmd : out.commands) {
    auto has = [&](std::string_view prefix) { return cmd.rfind(prefix, 0) == 0; };
    const bool is_draw =
        has("D") && cmd.size() > 1 && (std::isdigit(static_cast<unsigned char>(cmd[1])) || cmd[1] == '-');
    if (!is_draw) in_stroke = false;
    if (has("ESC")) continue;
    if (has("M") && cmd.size() > 1) {
      const auto v = numbers(std::string_view(cmd).substr(1), cmd);
      if (v.size() != 2) throw InputError("gpgl", "command \"" + cmd + "\": M takes y,x");
      pos = point(v[0], v[1]);
    } else if (is_draw) {
      const auto v = numbers(std::string_view(cmd).substr(1), cmd);
      if (v.empty() || v.size() % 2) throw InputError("gpgl", "command \"" + cmd + "\": D takes y,x pairs");
      if (!in_stroke) {
        const HolderState& h = holders[holder];
        out.strokes.push_back(DecodedStroke{holder, h.force, h.speed, h.blade, {pos}});
        in_stroke = true;
      }
      for (std::size_t k = 0; k < v.size(); k += 2) {
        pos = point(v[k], v[k + 1]);
        out.strokes.back().points.push_back(pos);
      }
    } else if (has("TG")) {
      out.mat = static_cast<int>(first(numbers(std::string_view(cmd).substr(2), cmd), cmd));
    } else if (has("Z")) {
      const auto v = numbers(std::string_view(cmd).substr(1), cmd);
      if (v.size() != 2) throw InputError("gpgl", "command \"" + cmd + "\": Z takes bottom,right");
      out.area_bottom_mm = v[0] / 20.0;
      out.area_right_mm = v[1] / 20.0;
    } else if (gpgl::is_marks_search(cmd)) {
      out.registration_search = true;
    } else if (has("J")) {
      holder = static_cast<int>(first(numbers(std::string_view(cmd).substr(1), cmd), cmd));
      // `J0` ends the Cameo 3+ end of job; `L0` alone does not (the legacy set-up sends it).
      if (holder == 0) out.ended = true;
    } else if (has("!")) {
      const auto v = numbers(std::string_view(cmd).substr(1), cmd);
      holders[v.size() > 1 ? static_cast<int>(v[1]) : holder].speed = static_cast<int>(first(v, cmd));
    } else if (has("FX")) {
      const auto v = numbers(std::string_view(cmd).substr(2), cmd);
      holders[v.size() > 1 ? static_cast<int>(v[1]) : holder].force = static_cast<int>(first(v, cmd));
    } else if (has("FC")) {
      const auto v = numbers(std::string_view(cmd).substr(2), cmd);
      holders[v.size() > 2 ? static_cast<int>(v[2]) : holder].blade = first(v, cmd) > 0;
    } else if (cmd == gpgl::kHome || cmd == gpgl::kFeedOut) {
      out.ended = true;
    }
  }
  return out;
}

}  // namespace foldkit::plotter
