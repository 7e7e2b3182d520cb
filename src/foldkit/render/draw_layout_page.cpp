#include "foldkit/render/draw_layout_page.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace foldkit {

namespace {

// Line styles (mm). Valley dashed and mountain dash-dot follow the origami convention
// (Yoshizawa-Randlett); the colours only help, the dashes alone tell the kinds apart.
constexpr double kCutWidth = 0.25, kScoreWidth = 0.2, kFlatWidth = 0.1;
const std::vector<double> kValleyDash{2.0, 1.2};
const std::vector<double> kMountainDash{2.4, 0.8, 0.3, 0.8};

constexpr Rgb kCut{0, 0, 0}, kValley{0.1, 0.3, 0.85}, kMountain{0.85, 0.15, 0.1}, kFlat{0.75, 0.75, 0.75},
    kTabFill{0.9, 0.9, 0.9}, kText{0, 0, 0}, kOrderText{0.1, 0.3, 0.85},
    kStepText{0.1, 0.55, 0.2};  // green: crease number of a planned fold

StrokeStyle score_style(const LayoutPath& p) {
  if (p.flat) return {kFlat, kFlatWidth, {}};
  if (p.kind == CreaseKind::Valley) return {kValley, kScoreWidth, kValleyDash};
  return {kMountain, kScoreWidth, kMountainDash};
}

void legend_item(Canvas& c, double x, double y, const std::string& name, const StrokeStyle& style) {
  c.stroke_polyline(CanvasLayer::Print, {{x, y}, {x + 10, y}}, false, style, {{"legend", name}});
  c.text(CanvasLayer::Print, name, {x + 11.5, y + 0.9}, 0, 2.6, kText, false, false);
}

}  // namespace

double linear_to_srgb(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
}

void draw_legend(Canvas& c, double x, double y, double width) {
  legend_item(c, x, y, "cut", {kCut, kCutWidth, {}});
  legend_item(c, x + 22, y, "mountain fold", {kMountain, kScoreWidth, kMountainDash});
  legend_item(c, x + 60, y, "valley fold", {kValley, kScoreWidth, kValleyDash});
  // The note goes on a second line when the room is narrower than the whole legend (marks).
  const bool one_line = width >= kLegendWidth_mm;
  c.text(CanvasLayer::Print, "grey: glue   blue: glue order   underlined: read upright",
         one_line ? Vec2{x + 95, y + 0.9} : Vec2{x, y + 4.2}, 0, 2.6, kText, false, false, {{"role", "legend"}});
}

namespace {

// Faces (colours), with their textures over the flat colours.
void draw_faces(Canvas& c, const LayoutResult& L, const LayoutPage& page, const PageStyle& style) {
  const bool colors = style.color_faces && L.face_colors.size() == L.face_points.size();
  for (std::size_t f = 0; colors && f < L.face_points.size(); ++f) {
    if (L.face_page[f] != page.index) continue;
    const Color& k = L.face_colors[f];
    const auto& t = L.face_points[f];
    c.fill_polygon(CanvasLayer::Print, {t.begin(), t.end()},
                   {linear_to_srgb(k.r), linear_to_srgb(k.g), linear_to_srgb(k.b)}, {{"face", std::to_string(f)}});
  }
  // Textures over the flat colours: the colour beneath hides the hairline seams antialiasing
  // leaves between neighbouring textured triangles, and shows where a reader ignores patterns.
  const bool textured = colors && style.textures && !L.textures.empty() &&
                        L.face_texture.size() == L.face_points.size() && L.face_uvs.size() == L.face_points.size();
  for (std::size_t f = 0; textured && f < L.face_points.size(); ++f) {
    const int t = L.face_texture[f];
    if (L.face_page[f] != page.index || t < 0 || t >= static_cast<int>(L.textures.size())) continue;
    c.fill_textured_triangle(CanvasLayer::Print, L.face_points[f], *L.textures[t], L.face_uvs[f],
                             {{"face", std::to_string(f)}, {"texture", std::to_string(t)}});
  }
}

// Glue tabs and glue strips, shaded so the glue area is obvious.
void draw_glue_areas(Canvas& c, const LayoutResult& L, const LayoutPage& page) {
  for (const GlueTab& t : L.tabs) {
    if (t.page != page.index) continue;
    c.fill_polygon(CanvasLayer::Print, {t.corners.begin(), t.corners.end()}, kTabFill,
                   {{"tab-seam", std::to_string(t.seam)}, {"face", std::to_string(t.face)}});
  }
  // Glue strips are glue area all over: shaded like tabs.
  for (int k : page.strips) {
    const GlueStrip& st = L.strips[k];
    c.fill_polygon(CanvasLayer::Print, st.outline, kTabFill,
                   {{"strip", std::to_string(k)}, {"strip-seam", std::to_string(st.seam)}});
  }
}

// Fold lines first, then cut and printed outlines over them.
void draw_paths(Canvas& c, const LayoutPage& page) {
  for (const LayoutPath& p : page.paths) {
    if (p.op != PathOp::Score) continue;
    CanvasTags tags{{"kind", p.kind == CreaseKind::Mountain ? "mountain" : "valley"},
                    {"edge", std::to_string(p.edge)},
                    {"piece", std::to_string(p.piece)}};
    if (p.flat) tags.push_back({"flat", "true"});
    if (p.strip >= 0) tags.push_back({"strip", std::to_string(p.strip)});
    c.stroke_polyline(CanvasLayer::Score, p.points, p.closed, score_style(p), tags);
  }
  for (const LayoutPath& p : page.paths) {
    if (p.op == PathOp::Score) continue;
    const bool cut = p.op == PathOp::Cut;
    CanvasTags tags{{"piece", std::to_string(p.piece)}};
    if (p.strip >= 0) tags.push_back({"strip", std::to_string(p.strip)});
    c.stroke_polyline(cut ? CanvasLayer::Cut : CanvasLayer::Print, p.points, p.closed,
                      {kCut, cut ? kCutWidth : kScoreWidth, {}}, tags);
  }
}

// Seam labels, glue order numbers (blue), strip and page references, and planned fold steps (green).
void draw_labels(Canvas& c, const LayoutPage& page) {
  for (const LayoutLabel& l : page.labels) {
    if (l.role == LayoutLabel::Role::FoldStep) {
      c.text(CanvasLayer::Print, l.text, l.pos, 0, l.size_mm, kStepText, true, false,
             {{"role", "fold_step"}, {"face", std::to_string(l.face)}});
      continue;
    }
    const bool blue = l.role == LayoutLabel::Role::Order || l.role == LayoutLabel::Role::StripOrder ||
                      l.role == LayoutLabel::Role::PageRef;
    const char* role = l.role == LayoutLabel::Role::Order        ? "order"
                       : l.role == LayoutLabel::Role::PageRef    ? "page_ref"
                       : l.role == LayoutLabel::Role::Strip      ? "strip"
                       : l.role == LayoutLabel::Role::StripOrder ? "strip_order"
                                                                 : "seam";
    CanvasTags tags{{"role", role}, {"seam", std::to_string(l.seam)}, {"face", std::to_string(l.face)}};
    if (l.strip >= 0) tags.push_back({"strip", std::to_string(l.strip)});
    c.text(CanvasLayer::Print, l.text, l.pos, l.angle_deg, l.size_mm, blue ? kOrderText : kText, true, l.underline,
           tags);
  }
}

// Printed, never cut: the plotter's sensor looks for them.
void draw_registration_marks(Canvas& c, const RegistrationMarks& m) {
  c.fill_polygon(CanvasLayer::Print, {m.square.begin(), m.square.end()}, kCut, {{"registration", "square"}});
  for (const auto& br : m.brackets)
    c.stroke_polyline(CanvasLayer::Print, {br.begin(), br.end()}, false, {kCut, m.line_mm, {}},
                      {{"registration", "bracket"}});
}

}  // namespace

void draw_layout_page(Canvas& c, const LayoutResult& L, const LayoutPage& page, const PageStyle& style) {
  draw_faces(c, L, page, style);
  draw_glue_areas(c, L, page);
  draw_paths(c, page);
  draw_labels(c, page);
  if (page.marks) draw_registration_marks(c, *page.marks);

  // Title and legend in the band above the net.
  const double x = L.content.x0, y = L.content.y0;
  c.text(CanvasLayer::Print, page.title, {x, y + 3}, 0, 3.5, kText, false, false, {{"role", "title"}});
  if (style.legend) draw_legend(c, x, y + 7.5, L.content.x1 - L.content.x0);
}

}  // namespace foldkit
