#include "foldkit/plotter/encode_gpgl.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "foldkit/error.hpp"

namespace foldkit::plotter {

namespace {

constexpr double kUnitsPerMm = 20;
constexpr char kEtx = '\x03';

std::string path_name(const PlannedJob& job, const PlannedPath& p) {
  return "page " + std::to_string(job.page_number + 1) + " path " + std::to_string(p.source_path) +
         " (" + to_string(p.op) + ")";
}

std::string mm(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

class Writer {
 public:
  explicit Writer(std::string& out) : out_(out) {}
  // Parts are appended one by one (GCC 12 warns falsely on `"J" + std::string`).
  template <class... Parts>
  void cmd(const Parts&... parts) {
    ((out_ += parts), ...);
    out_ += kEtx;
  }

 private:
  std::string& out_;
};

void check_range(const char* what, int v, int lo, int hi, const SilhouetteModel& model,
                 const std::string& material) {
  if (v < lo || v > hi)
    throw UsageError(std::string(what) + " " + std::to_string(v) + " of material " + material +
                     " is outside " + std::to_string(lo) + ".." + std::to_string(hi) + " for the " +
                     model.name);
}

// The commands that set up one tool, per dialect. Sources (docs/plotters.md quotes them):
//  Cameo 3, blade: silhouette_cameo3_default_settings.txt (AutoBlade, `TF1,1` last) and
//    silhouette_cameo3_ratchet_blade.txt / _tool_2.txt (the same without `TF`);
//  Cameo 3, pen and scoring tool: silhouette_cameo3_pen.txt (`FC0,1,1 FE0,1 FF0,0,1`, no
//    `FC18`); a scoring tool has no swivelling tip either, so it gets the pen's sequence
//    (not captured: Studio's scoring-tool bytes are unknown);
//  Cameo 4 family, two holders: Graphtec.py setup() for PRODUCT_LINE_CAMEO4 (force, `TJ0`,
//    speed, `FC0,1,n`, lift, corners, force again, `TJ3`, knife offset, then `TF`);
//  Portrait 3 (one holder): Studio's Portrait 3 log (`FX15 !10 FC0 FE0,0 FF1,0,0 FF1,1,0
//    FX15 FC18 TF2,1`: no `J`, no `TJ`, no holder suffixes);
//  Legacy: Graphtec.py setup() / robocut Cut(): `!s`, `FXf`, `FC18` or `FC0`.
void tool_commands(Writer& w, const ToolSetting& t, const SilhouetteModel& model) {
  const bool knife = is_blade(t.tool);
  const bool depth = t.tool == HolderTool::AutoBlade && model.autoblade && t.holder == 1 && t.depth > 0;
  const std::string speed = std::to_string(t.speed), force = std::to_string(t.force);
  const std::string h = std::to_string(t.holder);
  if (model.dialect == GpglDialect::Legacy) {
    w.cmd("!", speed);
    w.cmd("FX", force);
    w.cmd(knife ? "FC18" : "FC0");
    return;
  }
  if (model.dialect == GpglDialect::Cameo4 && model.tool_holders == 1) {
    w.cmd("FX", force);
    w.cmd("!", speed);
    w.cmd("FC0");
    w.cmd("FE0,0");
    if (knife) {
      w.cmd("FF1,0,0");
      w.cmd("FF1,1,0");
    } else {
      w.cmd("FF0,0,0");
    }
    w.cmd("FX", force);
    w.cmd(knife ? "FC18" : "FC0");
    if (depth) w.cmd("TF", std::to_string(t.depth), ",1");
    return;
  }
  w.cmd("J", h);
  if (model.dialect == GpglDialect::Cameo4) {
    w.cmd("FX", force, ",", h);
    w.cmd("TJ0");
    w.cmd("!", speed, ",", h);
    w.cmd("FC0,1,", h);
    w.cmd("FE0,", h);
    if (knife) {
      w.cmd("FF1,0,", h);
      w.cmd("FF1,1,", h);
    } else {
      w.cmd("FF0,0,", h);
    }
    w.cmd("FX", force, ",", h);
    w.cmd("TJ3");
    w.cmd(knife ? "FC18,1," : "FC0,1,", h);
  } else if (knife) {
    w.cmd("!", speed, ",", h);
    w.cmd("FX", force, ",", h);
    w.cmd("FE0,", h);
    w.cmd("FF1,0,", h);
    w.cmd("FF1,1,", h);
    w.cmd("FC0,1,", h);
    w.cmd("FC18,1,", h);
  } else {
    w.cmd("!", speed, ",", h);
    w.cmd("FX", force, ",", h);
    w.cmd("FC0,1,", h);
    w.cmd("FE0,", h);
    w.cmd("FF0,0,", h);
  }
  if (depth) w.cmd("TF", std::to_string(t.depth), ",", h);
}

}  // namespace

EncodedJob encode_gpgl(const PlannedJob& job, const SilhouetteModel& model, const GpglOptions& o) {
  const bool marks = job.registration_marks;
  const Vec2 origin = marks && o.marks.relative_to_marks ? Vec2{o.marks.left_mm, o.marks.top_mm}
                                                         : Vec2{0, 0};
  // Sheet and machine limits, in mm along the carriage (x) and the feed (y).
  const double max_x = std::min(job.width_mm, model.cut_width_mm);
  const double max_y = std::min(job.height_mm, model.cut_length_mm);

  // Validate everything before producing a byte: a job that cannot be sent whole is not sent.
  if (o.max_points_per_draw < 1) throw UsageError("max_points_per_draw must be at least 1");
  for (const PlannedPath& p : job.paths) {
    const ToolSetting& t = p.tool;
    if (t.holder < 1 || t.holder > model.tool_holders)
      throw UsageError(path_name(job, p) + " needs tool holder " + std::to_string(t.holder) +
                       " (" + to_string(t.kind) + ") but the " + model.name + " has " +
                       std::to_string(model.tool_holders) +
                       (model.tool_holders == 1 ? " holder; choose a material that scores with the blade"
                                                : " holders"));
    if (p.tool.kind == ToolKind::Blade && !is_blade(t.tool))
      throw UsageError(path_name(job, p) + " needs a blade but holder " + std::to_string(t.holder) + " holds a " +
                       to_string(t.tool) + " (set the holder's tool: --tool" + std::to_string(t.holder) +
                       " autoblade|ratchet, or the material's \"tools\")");
    check_range("speed", t.speed, 1, model.speed_max, model, job.material);
    check_range("force", t.force, 1, model.force_max, model, job.material);
    for (const Vec2& q : p.points) {
      const double eps = 1e-9;
      if (q.x < -eps || q.y < -eps || q.x > max_x + eps || q.y > max_y + eps ||
          q.x - origin.x < -eps || q.y - origin.y < -eps)
        throw InputError(path_name(job, p),
                         "point (" + mm(q.x) + ", " + mm(q.y) + ") mm lies outside the cut area " +
                             (origin.x > 0 || origin.y > 0
                                  ? "inside the registration marks (from " + mm(origin.x) + ", " + mm(origin.y) + ") "
                                  : std::string()) +
                             "0.." + mm(max_x) + " x 0.." + mm(max_y) + " mm of the " + model.name +
                             " and the sheet");
    }
  }
  int mat = o.mat;
  if (mat < 0) mat = job.height_mm <= model.mat_small_length_mm + 1e-9 || model.mat_long == 0
                         ? model.mat_small
                         : model.mat_long;

  EncodedJob out;
  out.protocol = Protocol::Gpgl;
  out.page_number = job.page_number;
  out.page_index = job.page_index;
  Writer w(out.bytes);
  auto units = [](double v) { return std::to_string(std::lround(v * kUnitsPerMm)); };
  const std::string bottom = units(job.height_mm), right = units(job.width_mm);
  const bool legacy = model.dialect == GpglDialect::Legacy;
  const PlannedPath* first_drawn = nullptr;
  for (const PlannedPath& p : job.paths)
    if (p.points.size() >= 2) {
      first_drawn = &p;
      break;
    }
  auto mark_commands = [&] {
    if (!marks) return;
    for (const char* c : {"TB50,0", "TB99", "TB52,2", "TB51,400", "TB53,10", "TB55,1"}) w.cmd(c);
    const std::string size = units(o.marks.height_mm) + "," + units(o.marks.width_mm);
    if (o.marks.automatic_search)
      w.cmd("TB123,", size, ",", units(std::max(o.marks.top_mm - o.marks.search_margin_mm, 0.0)), ",",
            units(std::max(o.marks.left_mm - o.marks.search_margin_mm, 0.0)));
    else
      w.cmd("TB23,", size);
  };

  const ToolSetting* current = nullptr;
  std::size_t tool_begin = 0, tool_end = 0;
  if (legacy) {
    // Graphtec.py setup()/plot() for models before the Cameo 3 (robocut's Cut() likewise): the
    // media preset (300 = "Custom" in both drivers' tables; the `!`/`FX` that follow set the
    // values), the first tool, track enhancing off, portrait, no lift; marks; then the cut
    // area, `L0`, `FE0,0`, `FF0,0,0`.
    w.cmd("FW300");
    if (first_drawn) {
      tool_begin = out.bytes.size();
      tool_commands(w, first_drawn->tool, model);
      tool_end = out.bytes.size();
      current = &first_drawn->tool;
    }
    for (const char* c : {"FY1", "FN0", "TB50,0", "FE0,0"}) w.cmd(c);
    mark_commands();
    w.cmd("\\0,0");
    w.cmd("Z", bottom, ",", right);
    for (const char* c : {"L0", "FE0,0", "FF0,0,0"}) w.cmd(c);
  } else {
    // Studio's captures: `TG1|FN0|TB50,0|\0,0|Z6096,6096|`, then the tool (the Portrait 3 log
    // puts the mark search before the tool, as here).
    w.cmd("TG", std::to_string(mat));
    w.cmd("FN0");
    w.cmd("TB50,0");
    w.cmd("\\0,0");
    w.cmd("Z", bottom, ",", right);
    mark_commands();
  }
  // The legacy set-up carries the first tool: a resume sends it again with the set-up.
  out.setup_end = out.bytes.size();

  for (std::size_t i = 0; i < job.paths.size(); ++i) {
    const PlannedPath& p = job.paths[i];
    if (p.points.size() < 2) continue;
    const ToolSetting& t = p.tool;
    if (!current || !(*current == t)) {
      tool_begin = out.bytes.size();
      tool_commands(w, t, model);
      current = &t;
      tool_end = out.bytes.size();
    }
    PathSpan span;
    span.tool_commands = out.bytes.substr(tool_begin, tool_end - tool_begin);
    span.begin = out.bytes.size();
    span.planned_index = static_cast<int>(i);
    span.source_path = p.source_path;
    span.op = p.op;
    // Device units, without repeats that rounding creates.
    std::vector<std::pair<long, long>> pts;  // (feed, carriage)
    for (const Vec2& q : p.points) {
      const std::pair<long, long> u{std::lround((q.y - origin.y) * kUnitsPerMm),
                                    std::lround((q.x - origin.x) * kUnitsPerMm)};
      if (pts.empty() || pts.back() != u) pts.push_back(u);
    }
    if (pts.size() < 2) continue;
    for (int pass = 0; pass < p.passes; ++pass) {
      w.cmd("M", std::to_string(pts[0].first), ",", std::to_string(pts[0].second));
      for (std::size_t k = 1; k < pts.size();) {
        std::string d = "D";
        for (int c = 0; c < o.max_points_per_draw && k < pts.size(); ++c, ++k) {
          if (c) d += ',';
          d += std::to_string(pts[k].first) + "," + std::to_string(pts[k].second);
        }
        w.cmd(d);
      }
    }
    span.end = out.bytes.size();
    out.spans.push_back(span);
  }

  out.end_begin = out.bytes.size();
  if (o.end == JobEnd::FeedPast) {
    w.cmd("M", bottom, ",0");
    w.cmd("SO0");
  } else if (!legacy) {
    for (const char* c : {"L0", "\\0,0", "M0,0", "J0", "FN0", "TB50,0"}) w.cmd(c);
  } else {
    w.cmd("H");
  }
  return out;
}

}  // namespace foldkit::plotter
