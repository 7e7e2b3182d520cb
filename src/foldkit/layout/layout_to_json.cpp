#include "foldkit/layout/layout_to_json.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

namespace foldkit {

namespace {
using nlohmann::json;

// Micrometre precision is plenty for paper and keeps the file readable.
double r6(double v) { return std::round(v * 1e6) / 1e6; }
json point(Vec2 p) { return json::array({r6(p.x), r6(p.y)}); }
// A polyline or polygon (any container of Vec2) as an array of points.
template <class Points>
json points_json(const Points& points) {
  json a = json::array();
  for (const Vec2& q : points) a.push_back(point(q));
  return a;
}
// One JSON array of `items`, each made by `make`.
template <class T, class F>
json array_of(const std::vector<T>& items, F make) {
  json a = json::array();
  for (const T& item : items) a.push_back(make(item));
  return a;
}

const char* role_name(LayoutLabel::Role r) {
  switch (r) {
    case LayoutLabel::Role::Seam: return "seam";
    case LayoutLabel::Role::Order: return "order";
    case LayoutLabel::Role::FoldStep: return "fold_step";
    case LayoutLabel::Role::PageRef: return "page_ref";
    case LayoutLabel::Role::Strip: return "strip";
    case LayoutLabel::Role::StripOrder: return "strip_order";
  }
  return "?";
}

json path_json(const LayoutPath& p) {
  json j;
  j["op"] = p.op == PathOp::Cut ? "cut" : p.op == PathOp::Score ? "score" : "draw";
  if (p.op == PathOp::Score) {
    j["kind"] = p.kind == CreaseKind::Mountain ? "mountain" : "valley";
    if (p.flat) j["flat"] = true;
    j["edge"] = p.edge;
    if (p.fold_step > 0) j["fold_step"] = p.fold_step;
  }
  j["closed"] = p.closed;
  j["piece"] = p.piece;
  if (p.strip >= 0) j["strip"] = p.strip;
  j["points"] = points_json(p.points);
  return j;
}

json label_json(const LayoutLabel& l) {
  json jl = {{"text", l.text},
             {"x", r6(l.pos.x)},
             {"y", r6(l.pos.y)},
             {"angle_deg", r6(l.angle_deg)},
             {"size_mm", r6(l.size_mm)},
             {"role", role_name(l.role)},
             {"underline", l.underline},
             {"seam", l.seam},
             {"face", l.face}};
  if (l.strip >= 0) jl["strip"] = l.strip;
  return jl;
}

json registration_json(const RegistrationMarks& m) {
  json brackets = json::array();
  for (const auto& br : m.brackets) brackets.push_back(points_json(br));
  return {{"left_mm", r6(m.left_mm)},     {"top_mm", r6(m.top_mm)},          {"width_mm", r6(m.width_mm)},
          {"height_mm", r6(m.height_mm)}, {"square_mm", r6(m.square_mm)},    {"bracket_mm", r6(m.bracket_mm)},
          {"line_mm", r6(m.line_mm)},     {"square", points_json(m.square)}, {"brackets", std::move(brackets)}};
}

json page_json(const LayoutPage& pg) {
  json page;
  page["index"] = pg.index;
  page["width_mm"] = pg.width_mm;
  page["height_mm"] = pg.height_mm;
  page["pieces"] = pg.pieces;
  page["strips"] = pg.strips;
  page["title"] = pg.title;
  page["paths"] = array_of(pg.paths, path_json);
  page["labels"] = array_of(pg.labels, label_json);
  page["registration_marks"] = pg.marks.has_value();
  if (pg.marks) page["registration"] = registration_json(*pg.marks);
  return page;
}

json seam_json(const Seam& s) {
  json js = {{"label", s.label}, {"edge", s.edge},   {"faces", s.faces},
             {"order", s.order}, {"pages", s.pages}, {"between_pieces", s.between_pieces}};
  js["tab_on_face"] = s.tab_on_face >= 0 ? json(s.tab_on_face) : json(nullptr);
  js["strip"] = s.strip >= 0 ? json(s.strip) : json(nullptr);
  return js;
}

json tab_json(const GlueTab& t) {
  return {{"seam", t.seam},
          {"face", t.face},
          {"edge", t.edge},
          {"page", t.page},
          {"height_mm", r6(t.height_mm)},
          {"corners", points_json(t.corners)}};
}

json strip_json(const GlueStrip& st) {
  return {{"seam", st.seam},
          {"edge", st.edge},
          {"page", st.page},
          {"faces", st.faces},
          {"height_mm", {r6(st.height_mm[0]), r6(st.height_mm[1])}},
          {"outline", points_json(st.outline)},
          {"fold", {point(st.fold[0]), point(st.fold[1])}},
          {"kind", st.kind == CreaseKind::Mountain ? "mountain" : "valley"}};
}
}  // namespace

std::string layout_to_json(const LayoutResult& L) {
  json j;
  j["format"] = "foldkit-layout";
  j["version"] = 1;
  j["net"] = L.net;
  j["model"] = L.model;
  j["scale"] = L.scale;
  j["paper"] = {{"name", L.paper.name},
                {"width_mm", L.paper.width_mm},
                {"height_mm", L.paper.height_mm},
                {"margin_mm", L.margin_mm}};
  j["status"] = to_string(L.status);
  j["pieces_in_net"] = L.pieces_in_net;
  j["pieces_split"] = L.pieces_split;
  j["untabbed_seams"] = L.untabbed_seams;
  j["glue_strips"] = L.glue_strips;
  j["pages_lower_bound"] = L.pages_lower_bound;
  if (L.planned) j["fold_order"] = "planned";
  j["tabs_moved"] = L.tabs_moved;
  j["tabs_reduced"] = L.tabs_reduced;
  j["pieces"] = array_of(L.pieces, [](const PlacedPiece& p) -> json {
    return {
        {"index", p.index}, {"root", p.root}, {"page", p.page}, {"rotation_deg", p.rotation_deg}, {"faces", p.faces}};
  });
  j["pages"] = array_of(L.pages, page_json);
  j["seams"] = array_of(L.seams, seam_json);
  j["tabs"] = array_of(L.tabs, tab_json);
  j["strips"] = array_of(L.strips, strip_json);
  j["warnings"] = L.warnings;
  j["seed"] = L.seed ? json(*L.seed) : json(nullptr);
  return j.dump(1) + "\n";
}

}  // namespace foldkit
