#include "foldkit/plotter/encode_gpgl.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "foldkit/error.hpp"
#include "foldkit/plotter/silhouette_protocol.hpp"

namespace foldkit::plotter {

namespace {

constexpr double kUnitsPerMm = 20;
using gpgl::kEtx;

std::string path_name(const PlannedJob& job, const PlannedPath& p) {
  return "page " + std::to_string(job.page_number + 1) + " path " + std::to_string(p.source_path) + " (" +
         to_string(p.op) + ")";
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

void check_range(const char* what, int v, int lo, int hi, const SilhouetteModel& model, const std::string& material) {
  if (v < lo || v > hi)
    throw UsageError(std::string(what) + " " + std::to_string(v) + " of material " + material + " is outside " +
                     std::to_string(lo) + ".." + std::to_string(hi) + " for the " + model.name);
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

// Validates everything before producing a byte: a job that cannot be sent whole is not sent.
void check_job(const PlannedJob& job, const SilhouetteModel& model, const GpglOptions& o, Vec2 origin, double max_x,
               double max_y) {
  if (o.max_points_per_draw < 1) throw UsageError("max_points_per_draw must be at least 1");
  for (const PlannedPath& p : job.paths) {
    const ToolSetting& t = p.tool;
    if (t.holder < 1 || t.holder > model.tool_holders)
      throw UsageError(
          path_name(job, p) + " needs tool holder " + std::to_string(t.holder) + " (" + to_string(t.kind) +
          ") but the " + model.name + " has " + std::to_string(model.tool_holders) +
          (model.tool_holders == 1 ? " holder; choose a material that scores with the blade" : " holders"));
    if (p.tool.kind == ToolKind::Blade && !is_blade(t.tool))
      throw UsageError(path_name(job, p) + " needs a blade but holder " + std::to_string(t.holder) + " holds a " +
                       to_string(t.tool) +
                       " (set the holder's tool to autoblade or ratchet, or the material's \"tools\")");
    check_range("speed", t.speed, 1, model.speed_max, model, job.material);
    check_range("force", t.force, 1, model.force_max, model, job.material);
    for (const Vec2& q : p.points) {
      const double eps = 1e-9;
      if (q.x < -eps || q.y < -eps || q.x > max_x + eps || q.y > max_y + eps || q.x - origin.x < -eps ||
          q.y - origin.y < -eps)
        throw InputError(path_name(job, p),
                         "point (" + mm(q.x) + ", " + mm(q.y) + ") mm lies outside the cut area " +
                             (origin.x > 0 || origin.y > 0
                                  ? "inside the registration marks (from " + mm(origin.x) + ", " + mm(origin.y) + ") "
                                  : std::string()) +
                             "0.." + mm(max_x) + " x 0.." + mm(max_y) + " mm of the " + model.name + " and the sheet");
    }
  }
}

std::string units(double v) { return std::to_string(std::lround(v * kUnitsPerMm)); }

// Writes one validated job: set-up, then each path with the tool commands it needs, then the
// end of job, recording which bytes belong to which path.
class GpglWriter {
 public:
  GpglWriter(const PlannedJob& job, const SilhouetteModel& model, const GpglOptions& o, Vec2 origin)
      : job_(job), model_(model), o_(o), origin_(origin), w_(out_.bytes), bottom_(units(job.height_mm)),
        right_(units(job.width_mm)), legacy_(model.dialect == GpglDialect::Legacy) {
    out_.protocol = Protocol::Gpgl;
    out_.page_number = job.page_number;
    out_.page_index = job.page_index;
  }

  EncodedJob write() {
    write_setup();
    // The legacy set-up carries the first tool: a resume sends it again with the set-up.
    out_.setup_end = out_.bytes.size();
    for (std::size_t i = 0; i < job_.paths.size(); ++i) write_path(i);
    out_.end_begin = out_.bytes.size();
    write_end();
    return std::move(out_);
  }

 private:
  void mark_commands() {
    if (!job_.registration_marks) return;
    for (const char* c : {"TB50,0", "TB99", "TB52,2", "TB51,400", "TB53,10", "TB55,1"}) w_.cmd(c);
    const RegistrationMarks& m = o_.marks;
    const std::string size = units(m.height_mm) + "," + units(m.width_mm);
    if (m.automatic_search)
      w_.cmd(gpgl::kMarksAutoSearch, ",", size, ",", units(std::max(m.top_mm - m.search_margin_mm, 0.0)), ",",
             units(std::max(m.left_mm - m.search_margin_mm, 0.0)));
    else w_.cmd(gpgl::kMarksManualSearch, size);
  }

  void write_tool(const ToolSetting& t) {
    tool_begin_ = out_.bytes.size();
    tool_commands(w_, t, model_);
    tool_end_ = out_.bytes.size();
    current_ = &t;
  }

  void write_setup() {
    if (legacy_) {
      // Graphtec.py setup()/plot() for models before the Cameo 3 (robocut's Cut() likewise): the
      // media preset (300 = "Custom" in both drivers' tables; the `!`/`FX` that follow set the
      // values), the first tool, track enhancing off, portrait, no lift; marks; then the cut
      // area, `L0`, `FE0,0`, `FF0,0,0`.
      w_.cmd("FW300");
      for (const PlannedPath& p : job_.paths)
        if (p.points.size() >= 2) {
          write_tool(p.tool);
          break;
        }
      for (const char* c : {"FY1", "FN0", "TB50,0", "FE0,0"}) w_.cmd(c);
      mark_commands();
      w_.cmd("\\0,0");
      w_.cmd("Z", bottom_, ",", right_);
      for (const char* c : {"L0", "FE0,0", "FF0,0,0"}) w_.cmd(c);
    } else {
      // Studio's captures: `TG1|FN0|TB50,0|\0,0|Z6096,6096|`, then the tool (the Portrait 3 log
      // puts the mark search before the tool, as here).
      int mat = o_.mat;
      if (mat < 0)
        mat = job_.height_mm <= model_.mat_small_length_mm + 1e-9 || model_.mat_long == 0 ? model_.mat_small
                                                                                          : model_.mat_long;
      w_.cmd("TG", std::to_string(mat));
      w_.cmd("FN0");
      w_.cmd("TB50,0");
      w_.cmd("\\0,0");
      w_.cmd("Z", bottom_, ",", right_);
      mark_commands();
    }
  }

  void write_path(std::size_t i) {
    const PlannedPath& p = job_.paths[i];
    if (p.points.size() < 2) return;
    const ToolSetting& t = p.tool;
    if (!current_ || !(*current_ == t)) write_tool(t);
    PathSpan span;
    span.tool_commands = out_.bytes.substr(tool_begin_, tool_end_ - tool_begin_);
    span.begin = out_.bytes.size();
    span.planned_index = static_cast<int>(i);
    span.source_path = p.source_path;
    span.op = p.op;
    // Device units, without repeats that rounding creates.
    std::vector<std::pair<long, long>> pts;  // (feed, carriage)
    for (const Vec2& q : p.points) {
      const std::pair<long, long> u{std::lround((q.y - origin_.y) * kUnitsPerMm),
                                    std::lround((q.x - origin_.x) * kUnitsPerMm)};
      if (pts.empty() || pts.back() != u) pts.push_back(u);
    }
    if (pts.size() < 2) return;
    for (int pass = 0; pass < p.passes; ++pass) {
      w_.cmd("M", std::to_string(pts[0].first), ",", std::to_string(pts[0].second));
      for (std::size_t k = 1; k < pts.size();) {
        std::string d = "D";
        for (int c = 0; c < o_.max_points_per_draw && k < pts.size(); ++c, ++k) {
          if (c) d += ',';
          d += std::to_string(pts[k].first) + "," + std::to_string(pts[k].second);
        }
        w_.cmd(d);
      }
    }
    span.end = out_.bytes.size();
    out_.spans.push_back(span);
  }

  void write_end() {
    if (o_.end == JobEnd::FeedPast) {
      w_.cmd("M", bottom_, ",0");
      w_.cmd(gpgl::kFeedOut);
    } else if (!legacy_) {
      for (const char* c : {"L0", "\\0,0", "M0,0", "J0", "FN0", "TB50,0"}) w_.cmd(c);
    } else {
      w_.cmd(gpgl::kHome);
    }
  }

  const PlannedJob& job_;
  const SilhouetteModel& model_;
  const GpglOptions& o_;
  const Vec2 origin_;
  EncodedJob out_;
  Writer w_;
  const std::string bottom_, right_;
  const bool legacy_;
  const ToolSetting* current_ = nullptr;  // the tool the commands so far set up
  std::size_t tool_begin_ = 0, tool_end_ = 0;
};

}  // namespace

EncodedJob encode_gpgl(const PlannedJob& job, const SilhouetteModel& model, const GpglOptions& o) {
  const Vec2 origin =
      job.registration_marks && o.marks.relative_to_marks ? Vec2{o.marks.left_mm, o.marks.top_mm} : Vec2{0, 0};
  // Sheet and machine limits, in mm along the carriage (x) and the feed (y).
  const double max_x = std::min(job.width_mm, model.cut_width_mm);
  const double max_y = std::min(job.height_mm, model.cut_length_mm);
  check_job(job, model, o, origin, max_x, max_y);
  return GpglWriter(job, model, o, origin).write();
}

}  // namespace foldkit::plotter
