#include "foldkit/plotter/material.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "foldkit/error.hpp"
#include "foldkit/io/atomic_file.hpp"

#ifndef FOLDKIT_INSTALL_TEMPLATES
#define FOLDKIT_INSTALL_TEMPLATES "/usr/local/share/foldkit/templates"
#endif

namespace foldkit::plotter {

namespace fs = std::filesystem;
using nlohmann::json;

const char* to_string(ScoreMethod m) {
  switch (m) {
    case ScoreMethod::Tool: return "tool";
    case ScoreMethod::LowForce: return "low_force";
    case ScoreMethod::Perforate: return "perforate";
  }
  return "?";
}

const char* to_string(HolderTool t) {
  switch (t) {
    case HolderTool::AutoBlade: return "autoblade";
    case HolderTool::RatchetBlade: return "ratchet";
    case HolderTool::ScoringTool: return "scoring-tool";
    case HolderTool::Pen: return "pen";
  }
  return "?";
}

std::optional<HolderTool> holder_tool_from_string(const std::string& name) {
  if (name == "autoblade") return HolderTool::AutoBlade;
  if (name == "ratchet" || name == "ratchet-blade" || name == "ratchet_blade") return HolderTool::RatchetBlade;
  if (name == "scoring-tool" || name == "scoring_tool") return HolderTool::ScoringTool;
  if (name == "pen") return HolderTool::Pen;
  return std::nullopt;
}

namespace {

const json& section(const json& doc, const char* key, const std::string& where) {
  auto it = doc.find(key);
  if (it == doc.end() || !it->is_object()) throw InputError(where, std::string("missing \"") + key + "\" object");
  return *it;
}

int get_int(const json& obj, const char* key, int lo, int hi, const std::string& where, const std::string& ctx) {
  auto it = obj.find(key);
  if (it == obj.end() || !it->is_number_integer())
    throw InputError(where, ctx + "." + key + ": missing or not an integer");
  const int v = it->get<int>();
  if (v < lo || v > hi)
    throw InputError(where, ctx + "." + key + " = " + std::to_string(v) + " is outside " + std::to_string(lo) + ".." +
                                std::to_string(hi));
  return v;
}

double get_double(const json& obj, const char* key, double lo, double hi, const std::string& where,
                  const std::string& ctx) {
  auto it = obj.find(key);
  if (it == obj.end() || !it->is_number()) throw InputError(where, ctx + "." + key + ": missing or not a number");
  const double v = it->get<double>();
  if (!(v >= lo && v <= hi))
    throw InputError(where, ctx + "." + key + " = " + std::to_string(v) + " is outside " + std::to_string(lo) + ".." +
                                std::to_string(hi));
  return v;
}

}  // namespace

Material parse_material(const std::string& json_text, const std::string& where) {
  json doc;
  try {
    doc = json::parse(json_text);
  } catch (const json::parse_error& e) {
    throw InputError(where, std::string("not valid JSON: ") + e.what());
  }
  if (!doc.is_object() || doc.value("format", "") != "foldkit-material")
    throw InputError(where, "not a foldkit material file (\"format\" is not \"foldkit-material\")");
  Material m;
  m.name = doc.value("name", fs::path(where).stem().string());
  m.description = doc.value("description", "");
  m.blade_depth = get_int(doc, "blade_depth", 0, 10, where, "material");
  // Ranges here are the widest any model accepts; the encoder checks the chosen model's.
  const json& cut = section(doc, "cut", where);
  m.cut_force = get_int(cut, "force", 1, 33, where, "cut");
  m.cut_speed = get_int(cut, "speed", 1, 30, where, "cut");
  m.cut_passes = get_int(cut, "passes", 1, 10, where, "cut");
  const json& score = section(doc, "score", where);
  const std::string method = score.value("method", "");
  if (method == "tool") {
    m.score_method = ScoreMethod::Tool;
    m.score_holder = get_int(score, "holder", 1, 2, where, "score");
  } else if (method == "low_force") {
    m.score_method = ScoreMethod::LowForce;
  } else if (method == "perforate") {
    m.score_method = ScoreMethod::Perforate;
    m.dash_mm = get_double(score, "dash_mm", 0.1, 100, where, "score");
    m.gap_mm = get_double(score, "gap_mm", 0.1, 100, where, "score");
  } else {
    throw InputError(where, "score.method must be \"tool\", \"low_force\" or \"perforate\"");
  }
  if (m.score_method != ScoreMethod::Perforate) {
    m.score_force = get_int(score, "force", 1, 33, where, "score");
    m.score_speed = get_int(score, "speed", 1, 30, where, "score");
  }
  const json& draw = section(doc, "draw", where);
  m.pen_holder = get_int(draw, "holder", 1, 2, where, "draw");
  m.pen_force = get_int(draw, "force", 1, 33, where, "draw");
  m.pen_speed = get_int(draw, "speed", 1, 30, where, "draw");
  // Optional: what the holders hold (default AutoBlade in 1, a scoring tool in 2).
  if (auto tools = doc.find("tools"); tools != doc.end()) {
    if (!tools->is_object()) throw InputError(where, "\"tools\" must be an object such as {\"1\": \"autoblade\"}");
    for (const auto& [key, value] : tools->items()) {
      if (key != "1" && key != "2") throw InputError(where, "tools: holder \"" + key + "\" is not 1 or 2");
      const auto tool = value.is_string() ? holder_tool_from_string(value.get<std::string>()) : std::nullopt;
      if (!tool)
        throw InputError(where, "tools." + key + " must be \"autoblade\", \"ratchet\", \"scoring-tool\" or \"pen\"");
      m.holder_tools[key == "1" ? 0 : 1] = *tool;
    }
  }
  const json& hpgl = section(doc, "hpgl", where);
  const std::string unit = hpgl.value("force_unit", "grams");
  if (unit == "grams") {
    m.hpgl_force_unit = HpglForceUnit::Grams;
    m.hpgl_cut_force_g = get_double(hpgl, "cut_force_g", 1, 2000, where, "hpgl");
    m.hpgl_score_force_g = get_double(hpgl, "score_force_g", 1, 2000, where, "hpgl");
    m.hpgl_draw_force_g = get_double(hpgl, "draw_force_g", 1, 2000, where, "hpgl");
  } else if (unit == "levels") {
    // Cutters whose FS takes a force level, not grams: whole levels, as the cutter's manual lists them.
    m.hpgl_force_unit = HpglForceUnit::Levels;
    m.hpgl_cut_force_g = get_int(hpgl, "cut_force", 1, 999, where, "hpgl");
    m.hpgl_score_force_g = get_int(hpgl, "score_force", 1, 999, where, "hpgl");
    m.hpgl_draw_force_g = get_int(hpgl, "draw_force", 1, 999, where, "hpgl");
  } else {
    throw InputError(where, "hpgl.force_unit must be \"grams\" or \"levels\"");
  }
  m.hpgl_velocity_cm_s = get_double(hpgl, "velocity_cm_s", 0.1, 200, where, "hpgl");
  m.hpgl_blade_offset_mm = get_double(hpgl, "blade_offset_mm", 0, 2, where, "hpgl");
  return m;
}

std::string find_templates_dir(const std::string& explicit_dir, const std::vector<std::string>& extra_candidates) {
  std::error_code ec;
  if (!explicit_dir.empty()) {
    if (!fs::is_directory(explicit_dir, ec)) throw UsageError("templates folder " + explicit_dir + " does not exist");
    return explicit_dir;
  }
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("FOLDKIT_TEMPLATES"); env && *env) candidates.emplace_back(env);
  candidates.insert(candidates.end(), extra_candidates.begin(), extra_candidates.end());
  candidates.emplace_back(std::string(FOLDKIT_SOURCE_DIR) + "/templates");
  candidates.emplace_back(FOLDKIT_INSTALL_TEMPLATES);
  std::string tried;
  for (const auto& c : candidates) {
    if (fs::is_directory(fs::path(c) / "materials", ec)) return c;
    tried += (tried.empty() ? "" : ", ") + c;
  }
  throw InputError("templates",
                   "no templates folder with materials/ found (tried " + tried + "); name the templates folder");
}

std::vector<std::string> list_materials(const std::string& templates_dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(fs::path(templates_dir) / "materials", ec))
    if (e.is_regular_file() && e.path().extension() == ".json") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

Material load_material(const std::string& templates_dir, const std::string& name) {
  if (name.empty() || name.find('/') != std::string::npos || name.find("..") != std::string::npos)
    throw UsageError("material name \"" + name + "\" is not a plain name");
  const fs::path file = fs::path(templates_dir) / "materials" / (name + ".json");
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) {
    std::string known;
    for (const auto& n : list_materials(templates_dir)) known += (known.empty() ? "" : ", ") + n;
    throw InputError(file.string(), "no such material (known: " + (known.empty() ? "none" : known) + ")");
  }
  Material m = parse_material(read_file(file.string(), 1 << 20), file.string());
  return m;
}

}  // namespace foldkit::plotter
