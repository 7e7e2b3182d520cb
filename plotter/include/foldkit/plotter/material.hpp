// Material presets (templates/materials/*.json): how hard and how fast to cut, and how to
// make creases, for one kind of paper. Read at run time so users can add their own.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace foldkit::plotter {

// How creases are made.
enum class ScoreMethod {
  Tool,       // a scoring tool (or a dry pen) in a second holder, low force, no blade offset
  LowForce,   // the cutting blade at a force too low to cut through
  Perforate,  // the blade at full force in dashes (dash_mm cut, gap_mm left whole)
};

const char* to_string(ScoreMethod m);

// What is mounted in a tool holder. Silhouette Studio sends the AutoBlade depth `TF` only when
// the AutoBlade is the chosen tool (its ratchet-blade capture has none); pens and scoring tools
// get no knife offset (its pen capture: `FC0`, `FF0,0`).
enum class HolderTool { AutoBlade, RatchetBlade, ScoringTool, Pen };
const char* to_string(HolderTool t);
// "autoblade", "ratchet", "scoring-tool", "pen" (also "ratchet-blade", "scoring_tool");
// nullopt for anything else.
std::optional<HolderTool> holder_tool_from_string(const std::string& name);
inline bool is_blade(HolderTool t) { return t == HolderTool::AutoBlade || t == HolderTool::RatchetBlade; }

// HPGL `FS`: grams on most vinyl cutters, a force level (1..N) on others.
enum class HpglForceUnit { Grams, Levels };

struct Material {
  std::string name;
  std::string description;
  int blade_depth = 3;  // AutoBlade depth 1..10 (0: leave the blade as it is)
  // Silhouette units: force 1..33 (about 7 g a step), speed 1..10 (1..30 from Cameo 4).
  int cut_force = 14, cut_speed = 5, cut_passes = 1;
  ScoreMethod score_method = ScoreMethod::Tool;
  int score_holder = 2, score_force = 10, score_speed = 5;  // Tool / LowForce
  double dash_mm = 2.0, gap_mm = 1.0;                       // Perforate
  int pen_holder = 2, pen_force = 10, pen_speed = 5;        // draw paths
  // What holders 1 and 2 hold (JSON "tools": {"1": "autoblade", "2": "scoring-tool"}).
  std::array<HolderTool, 2> holder_tools{HolderTool::AutoBlade, HolderTool::ScoringTool};
  // HPGL cutters: force (FS) in hpgl_force_unit (JSON "force_unit": "grams" with
  // cut/score/draw_force_g, or "levels" with cut/score/draw_force), velocity in cm/s (VS),
  // drag-knife offset.
  HpglForceUnit hpgl_force_unit = HpglForceUnit::Grams;
  double hpgl_cut_force_g = 110, hpgl_score_force_g = 50, hpgl_draw_force_g = 40;
  double hpgl_velocity_cm_s = 10, hpgl_blade_offset_mm = 0.25;
};

// Parses one material file's JSON. Throws InputError (prefixed with `where`).
Material parse_material(const std::string& json_text, const std::string& where);

// The templates folder: `explicit_dir` if not empty (must exist, else UsageError), otherwise
// the first existing of $FOLDKIT_TEMPLATES, each of `extra_candidates` (e.g. the installed
// share/foldkit/templates next to the executable), FOLDKIT_SOURCE_DIR/templates and the
// install prefix's share/foldkit/templates. Throws InputError when none exists.
std::string find_templates_dir(const std::string& explicit_dir, const std::vector<std::string>& extra_candidates = {});

// Loads `<templates>/materials/<name>.json`. Throws InputError naming the known materials
// when there is no such file.
Material load_material(const std::string& templates_dir, const std::string& name);

// The names (file stems) of every material in `<templates>/materials`, sorted.
std::vector<std::string> list_materials(const std::string& templates_dir);

}  // namespace foldkit::plotter
