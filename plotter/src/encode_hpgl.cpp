#include "foldkit/plotter/encode_hpgl.hpp"

#include <cmath>
#include <cstdio>

#include "foldkit/error.hpp"

namespace foldkit::plotter {

namespace {

std::string num(double v) {
  char buf[32];
  if (std::abs(v - std::round(v)) < 1e-9) std::snprintf(buf, sizeof buf, "%ld", std::lround(v));
  else std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

std::string mm(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

}  // namespace

EncodedJob encode_hpgl(const PlannedJob& job, const HpglOptions& o) {
  if (!(o.units_per_mm > 0)) throw UsageError("HPGL units per mm must be positive");
  const double max_x = o.max_width_mm > 0 ? std::min(job.width_mm, o.max_width_mm) : job.width_mm;
  const double max_y = o.max_length_mm > 0 ? std::min(job.height_mm, o.max_length_mm) : job.height_mm;
  for (const PlannedPath& p : job.paths)
    for (const Vec2& q : p.points)
      if (q.x < -1e-9 || q.y < -1e-9 || q.x > max_x + 1e-9 || q.y > max_y + 1e-9)
        throw InputError("page " + std::to_string(job.page_number + 1) + " path " + std::to_string(p.source_path) +
                             " (" + to_string(p.op) + ")",
                         "point (" + mm(q.x) + ", " + mm(q.y) + ") mm lies outside the cut area 0.." + mm(max_x) +
                             " x 0.." + mm(max_y) + " mm (blade offset included)");

  EncodedJob out;
  out.protocol = Protocol::Hpgl;
  out.page_number = job.page_number;
  out.page_index = job.page_index;
  std::string& b = out.bytes;
  auto device = [&](Vec2 q) {
    const double y = o.flip_y ? job.height_mm - q.y : q.y;
    double dx = q.x, dy = y;
    if (o.swap_xy) std::swap(dx, dy);
    // Non-negative by the check above; max() only absorbs -0 from rounding.
    return std::pair<long, long>{std::max(0L, std::lround(dx * o.units_per_mm)),
                                 std::max(0L, std::lround(dy * o.units_per_mm))};
  };
  b += "IN;";
  out.setup_end = b.size();
  const ToolSetting* current = nullptr;
  for (std::size_t i = 0; i < job.paths.size(); ++i) {
    const PlannedPath& p = job.paths[i];
    std::vector<std::pair<long, long>> pts;
    for (const Vec2& q : p.points) {
      const auto u = device(q);
      if (pts.empty() || pts.back() != u) pts.push_back(u);
    }
    if (pts.size() < 2) continue;
    const ToolSetting& t = p.tool;
    if (!current || current->holder != t.holder) b += "SP" + std::to_string(t.holder) + ";";
    if (!current || current->hpgl_velocity_cm_s != t.hpgl_velocity_cm_s) b += "VS" + num(t.hpgl_velocity_cm_s) + ";";
    if (!current || current->hpgl_force_g != t.hpgl_force_g) b += "FS" + num(t.hpgl_force_g) + ";";
    current = &t;
    PathSpan span{
        b.size(),
        0,
        static_cast<int>(i),
        p.source_path,
        p.op,
        "SP" + std::to_string(t.holder) + ";VS" + num(t.hpgl_velocity_cm_s) + ";FS" + num(t.hpgl_force_g) + ";"};
    for (int pass = 0; pass < p.passes; ++pass) {
      b += "PU" + std::to_string(pts[0].first) + "," + std::to_string(pts[0].second) + ";PD";
      for (std::size_t k = 1; k < pts.size(); ++k) {
        if (k > 1) b += ',';
        b += std::to_string(pts[k].first) + "," + std::to_string(pts[k].second);
      }
      b += ";";
    }
    span.end = b.size();
    out.spans.push_back(span);
  }
  out.end_begin = b.size();
  b += "PU0,0;IN;";
  return out;
}

}  // namespace foldkit::plotter
