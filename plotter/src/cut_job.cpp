#include "foldkit/plotter/cut_job.hpp"

#include <algorithm>

#include "foldkit/error.hpp"

namespace foldkit::plotter {

const char* to_string(ToolKind k) {
  switch (k) {
    case ToolKind::Blade: return "blade";
    case ToolKind::ScoringTool: return "scoring tool";
    case ToolKind::Pen: return "pen";
  }
  return "?";
}

namespace {

ToolSetting blade_setting(const Material& m, int force, double hpgl_force) {
  ToolSetting t;
  t.kind = ToolKind::Blade;
  t.holder = 1;
  t.force = force;
  t.speed = m.cut_speed;
  t.depth = m.blade_depth;
  t.tool = m.holder_tools[0];
  t.hpgl_force_g = hpgl_force;
  t.hpgl_velocity_cm_s = m.hpgl_velocity_cm_s;
  return t;
}

// Splits a polyline into dashes of `dash` mm separated by `gap` mm, measured along the line,
// starting with a dash so that a crease's ends are perforated.
std::vector<std::vector<Vec2>> dashes(std::vector<Vec2> line, bool closed, double dash, double gap) {
  if (closed) line.push_back(line.front());
  std::vector<std::vector<Vec2>> out;
  std::vector<Vec2> current{line.front()};
  bool on = true;
  double left = dash;  // length left in the current dash or gap
  for (std::size_t i = 1; i < line.size(); ++i) {
    Vec2 a = line[i - 1];
    const Vec2 b = line[i];
    double seg = norm(b - a);
    while (seg > left) {
      const Vec2 p = a + (left / seg) * (b - a);
      if (on) {
        current.push_back(p);
        out.push_back(std::move(current));
        current.clear();
      } else {
        current = {p};
      }
      seg -= left;
      a = p;
      on = !on;
      left = on ? dash : gap;
    }
    left -= seg;
    if (on) current.push_back(b);
  }
  if (on && current.size() >= 2) out.push_back(std::move(current));
  return out;
}

}  // namespace

CutJob cut_job_from_layout(const LayoutDocument& layout, int page_number, const Material& material,
                           const CutJobOptions& options) {
  if (page_number < 0 || page_number >= static_cast<int>(layout.pages.size()))
    throw UsageError("page " + std::to_string(page_number + 1) + " does not exist (the layout has " +
                     std::to_string(layout.pages.size()) + " pages)");
  const LayoutPage& page = layout.pages[static_cast<std::size_t>(page_number)];
  CutJob job;
  job.page_number = page_number;
  job.page_index = page.index;
  job.width_mm = page.width_mm;
  job.height_mm = page.height_mm;
  job.registration_marks = page.registration_marks;
  job.material = material.name;

  const ToolSetting cut = blade_setting(material, material.cut_force, material.hpgl_cut_force_g);
  ToolSetting score;
  switch (material.score_method) {
    case ScoreMethod::Tool:
      score.kind = ToolKind::ScoringTool;
      score.holder = material.score_holder;
      score.tool = material.holder_tools[static_cast<std::size_t>(material.score_holder - 1)];
      score.force = material.score_force;
      score.speed = material.score_speed;
      score.hpgl_force_g = material.hpgl_score_force_g;
      score.hpgl_velocity_cm_s = material.hpgl_velocity_cm_s;
      break;
    case ScoreMethod::LowForce:
      score = blade_setting(material, material.score_force, material.hpgl_score_force_g);
      score.speed = material.score_speed;
      break;
    case ScoreMethod::Perforate:
      score = cut;  // dashes cut through: the same tool as the outline, one pass
      break;
  }
  ToolSetting pen;
  pen.kind = ToolKind::Pen;
  pen.holder = material.pen_holder;
  pen.tool = material.holder_tools[static_cast<std::size_t>(material.pen_holder - 1)];
  pen.force = material.pen_force;
  pen.speed = material.pen_speed;
  pen.hpgl_force_g = material.hpgl_draw_force_g;
  pen.hpgl_velocity_cm_s = material.hpgl_velocity_cm_s;

  for (std::size_t i = 0; i < page.paths.size(); ++i) {
    const LayoutPath& lp = page.paths[i];
    CutPath p;
    p.op = lp.op;
    p.kind = lp.kind;
    p.closed = lp.closed;
    p.points = lp.points;
    p.source_path = static_cast<int>(i);
    switch (lp.op) {
      case PathOp::Cut:
        p.tool = cut;
        p.passes = material.cut_passes;
        job.paths.push_back(std::move(p));
        break;
      case PathOp::Score:
        if (!options.score || (lp.flat && !options.flat_creases)) break;
        p.tool = score;
        if (material.score_method == ScoreMethod::Perforate) {
          for (auto& d : dashes(lp.points, lp.closed, material.dash_mm, material.gap_mm)) {
            CutPath dash = p;
            dash.closed = false;
            dash.points = std::move(d);
            job.paths.push_back(std::move(dash));
          }
        } else {
          job.paths.push_back(std::move(p));
        }
        break;
      case PathOp::Draw:
        if (!options.draw) break;
        p.tool = pen;
        job.paths.push_back(std::move(p));
        break;
    }
  }
  return job;
}

}  // namespace foldkit::plotter
