#include "foldkit/plotter/layout_document.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "foldkit/error.hpp"
#include "foldkit/io/atomic_file.hpp"
#include "foldkit/io/json_nesting.hpp"

namespace foldkit::plotter {

using nlohmann::json;

const char* to_string(PathOp op) {
  switch (op) {
    case PathOp::Cut: return "cut";
    case PathOp::Score: return "score";
    case PathOp::Draw: return "draw";
  }
  return "?";
}

const char* to_string(ScoreKind kind) {
  switch (kind) {
    case ScoreKind::None: return "none";
    case ScoreKind::Mountain: return "mountain";
    case ScoreKind::Valley: return "valley";
  }
  return "?";
}

namespace {

// Points may sit on the page edge; allow for rounding in the writer.
constexpr double kEdgeTolerance = 1e-6;

double finite_number(const json& parent, const char* key, const std::string& where, const std::string& ctx) {
  auto it = parent.find(key);
  if (it == parent.end()) throw InputError(where, ctx + ": missing \"" + key + "\"");
  if (!it->is_number()) throw InputError(where, ctx + ": \"" + key + "\" must be a number");
  const double v = it->get<double>();
  if (!std::isfinite(v)) throw InputError(where, ctx + ": \"" + key + "\" is not finite");
  return v;
}

LayoutPath parse_path(const json& jp, const LayoutPage& page, const std::string& where, const std::string& ctx) {
  if (!jp.is_object()) throw InputError(where, ctx + ": must be an object");
  LayoutPath path;
  auto op = jp.find("op");
  if (op == jp.end() || !op->is_string()) throw InputError(where, ctx + ": missing \"op\"");
  const std::string ops = op->get<std::string>();
  if (ops == "cut") path.op = PathOp::Cut;
  else if (ops == "score") path.op = PathOp::Score;
  else if (ops == "draw") path.op = PathOp::Draw;
  else throw InputError(where, ctx + ": unknown op \"" + ops + "\" (cut, score or draw)");

  if (path.op == PathOp::Score) {
    auto kind = jp.find("kind");
    if (kind == jp.end() || !kind->is_string())
      throw InputError(where, ctx + ": a score path needs \"kind\" (mountain or valley)");
    const std::string k = kind->get<std::string>();
    if (k == "mountain") path.kind = ScoreKind::Mountain;
    else if (k == "valley") path.kind = ScoreKind::Valley;
    else throw InputError(where, ctx + ": unknown kind \"" + k + "\" (mountain or valley)");
  }

  auto closed = jp.find("closed");
  if (closed != jp.end()) {
    if (!closed->is_boolean()) throw InputError(where, ctx + ": \"closed\" must be true or false");
    path.closed = closed->get<bool>();
  }

  if (auto flat = jp.find("flat"); flat != jp.end()) {
    if (!flat->is_boolean()) throw InputError(where, ctx + ": \"flat\" must be true or false");
    path.flat = flat->get<bool>();
  }

  auto pts = jp.find("points");
  if (pts == jp.end() || !pts->is_array()) throw InputError(where, ctx + ": missing \"points\" array");
  path.points.reserve(pts->size());
  for (std::size_t i = 0; i < pts->size(); ++i) {
    const json& p = (*pts)[i];
    const std::string pctx = ctx + " point " + std::to_string(i);
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
      throw InputError(where, pctx + ": must be [x, y] numbers");
    const Vec2 v{p[0].get<double>(), p[1].get<double>()};
    if (!std::isfinite(v.x) || !std::isfinite(v.y)) throw InputError(where, pctx + ": not finite");
    if (v.x < -kEdgeTolerance || v.y < -kEdgeTolerance || v.x > page.width_mm + kEdgeTolerance ||
        v.y > page.height_mm + kEdgeTolerance)
      throw InputError(where,
                       pctx + ": (" + std::to_string(v.x) + ", " + std::to_string(v.y) + ") mm lies off the page");
    path.points.push_back(v);
  }
  const std::size_t min_points = path.closed ? 3 : 2;
  if (path.points.size() < min_points)
    throw InputError(where, ctx + ": needs at least " + std::to_string(min_points) + " points");
  return path;
}

}  // namespace

LayoutDocument parse_layout(std::string_view json_text, const std::string& where) {
  check_json_nesting(json_text, where);
  json doc;
  try {
    doc = json::parse(json_text);
  } catch (const json::parse_error& e) {
    throw InputError(where, std::string("not valid JSON: ") + e.what());
  }
  if (!doc.is_object()) throw InputError(where, "a layout file must be a JSON object");
  auto format = doc.find("format");
  if (format == doc.end() || !format->is_string() || format->get<std::string>() != "foldkit-layout")
    throw InputError(where, "not a foldkit layout file (\"format\" is not \"foldkit-layout\")");
  auto version = doc.find("version");
  if (version == doc.end() || !version->is_number_integer()) throw InputError(where, "missing integer \"version\"");
  if (version->get<int>() != 1)
    throw InputError(where, "layout version " + std::to_string(version->get<int>()) +
                                " is not supported (this foldkit reads version 1)");

  LayoutDocument out;
  if (auto m = doc.find("model"); m != doc.end() && m->is_string()) out.model = m->get<std::string>();
  auto pages = doc.find("pages");
  if (pages == doc.end() || !pages->is_array()) throw InputError(where, "missing \"pages\" array");
  if (pages->empty()) throw InputError(where, "\"pages\" is empty");
  for (std::size_t pi = 0; pi < pages->size(); ++pi) {
    const json& jpage = (*pages)[pi];
    const std::string pctx = "page " + std::to_string(pi);
    if (!jpage.is_object()) throw InputError(where, pctx + ": must be an object");
    LayoutPage page;
    page.index = static_cast<int>(pi);
    if (auto ix = jpage.find("index"); ix != jpage.end()) {
      if (!ix->is_number_integer()) throw InputError(where, pctx + ": \"index\" must be an integer");
      page.index = ix->get<int>();
    }
    page.width_mm = finite_number(jpage, "width_mm", where, pctx);
    page.height_mm = finite_number(jpage, "height_mm", where, pctx);
    if (page.width_mm <= 0 || page.height_mm <= 0)
      throw InputError(where, pctx + ": width_mm and height_mm must be positive");
    if (auto rm = jpage.find("registration_marks"); rm != jpage.end()) {
      if (!rm->is_boolean()) throw InputError(where, pctx + ": \"registration_marks\" must be true or false");
      page.registration_marks = rm->get<bool>();
    }
    auto paths = jpage.find("paths");
    if (paths == jpage.end() || !paths->is_array()) throw InputError(where, pctx + ": missing \"paths\" array");
    for (std::size_t i = 0; i < paths->size(); ++i)
      page.paths.push_back(parse_path((*paths)[i], page, where, pctx + " path " + std::to_string(i)));
    out.pages.push_back(std::move(page));
  }
  return out;
}

LayoutDocument read_layout_file(const std::string& path) {
  return parse_layout(read_file(path, std::size_t(256) << 20), path);
}

}  // namespace foldkit::plotter
