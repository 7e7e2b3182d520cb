#include "foldkit/plotter/plan_paths.hpp"

#include <algorithm>
#include <limits>

#include "foldkit/plotter/blade_offset.hpp"

namespace foldkit::plotter {

namespace {

double polyline_length(const std::vector<Vec2>& pts) {
  double len = 0;
  for (std::size_t i = 1; i < pts.size(); ++i) len += norm(pts[i] - pts[i - 1]);
  return len;
}

double signed_area(const std::vector<Vec2>& poly) {
  double a = 0;
  for (std::size_t i = 0, n = poly.size(); i < n; ++i) a += cross(poly[i], poly[(i + 1) % n]);
  return a / 2;
}

bool point_in_polygon(Vec2 p, const std::vector<Vec2>& poly) {
  bool inside = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2 a = poly[i], b = poly[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) inside = !inside;
  }
  return inside;
}

struct Box {
  double x0, y0, x1, y1;
};
Box bounds(const std::vector<Vec2>& pts) {
  Box b{pts[0].x, pts[0].y, pts[0].x, pts[0].y};
  for (const Vec2& p : pts) {
    b.x0 = std::min(b.x0, p.x), b.y0 = std::min(b.y0, p.y);
    b.x1 = std::max(b.x1, p.x), b.y1 = std::max(b.y1, p.y);
  }
  return b;
}

// True if closed path `outer` encloses `inner`: bounding boxes nest and sampled points of
// `inner` are inside. Sampling keeps this cheap for long outlines; pieces do not overlap, so a
// hole is either wholly inside its piece or wholly outside.
bool encloses(const CutPath& outer, const CutPath& inner) {
  if (!outer.closed || &outer == &inner) return false;
  const Box bo = bounds(outer.points), bi = bounds(inner.points);
  if (bi.x0 < bo.x0 || bi.y0 < bo.y0 || bi.x1 > bo.x1 || bi.y1 > bo.y1) return false;
  if (inner.closed && std::abs(signed_area(inner.points)) >= std::abs(signed_area(outer.points))) return false;
  const std::size_t n = inner.points.size();
  const std::size_t samples = std::min<std::size_t>(n, 16);
  for (std::size_t k = 0; k < samples; ++k)
    if (!point_in_polygon(inner.points[k * n / samples], outer.points)) return false;
  return true;
}

struct Entry {
  double cost;
  std::size_t start;  // closed: vertex to start at; open: 0 = forwards
  bool reversed;
};

Entry best_entry(const CutPath& p, Vec2 pos) {
  if (p.closed) {
    Entry e{std::numeric_limits<double>::infinity(), 0, false};
    for (std::size_t i = 0; i < p.points.size(); ++i) {
      const double d = norm(p.points[i] - pos);
      if (d < e.cost) e = {d, i, false};
    }
    return e;
  }
  const double f = norm(p.points.front() - pos), b = norm(p.points.back() - pos);
  return b < f ? Entry{b, 0, true} : Entry{f, 0, false};
}

PlannedPath make_stroke(const CutPath& p, const Entry& entry, const PlanOptions& o) {
  PlannedPath s;
  s.op = p.op;
  s.kind = p.kind;
  s.closed = p.closed;
  s.tool = p.tool;
  s.passes = p.passes;
  s.source_path = p.source_path;
  if (p.closed) {
    const std::size_t n = p.points.size();
    for (std::size_t k = 0; k <= n; ++k) s.points.push_back(p.points[(entry.start + k) % n]);
    if (p.op == PathOp::Cut && o.overcut_mm > 0) {
      // Run on along the loop so the cut surely meets its own start.
      double left = o.overcut_mm;
      for (std::size_t k = 0; left > 0 && k < n; ++k) {
        const Vec2 a = p.points[(entry.start + k) % n], b = p.points[(entry.start + k + 1) % n];
        const double seg = norm(b - a);
        if (seg <= 0) continue;
        if (seg >= left) {
          s.points.push_back(a + (left / seg) * (b - a));
          left = 0;
        } else {
          s.points.push_back(b);
          left -= seg;
        }
      }
    }
  } else {
    s.points = p.points;
    if (entry.reversed) std::reverse(s.points.begin(), s.points.end());
  }
  if (o.blade_offset_mm > 0 && p.tool.kind == ToolKind::Blade)
    s.points = compensate_blade_offset(s.points, {o.blade_offset_mm, o.corner_threshold_deg, o.arc_step_deg});
  return s;
}

}  // namespace

double travel_distance_mm(const std::vector<PlannedPath>& paths, Vec2 start) {
  double travel = 0;
  Vec2 pos = start;
  for (const PlannedPath& s : paths) {
    if (s.points.empty()) continue;
    travel += norm(s.points.front() - pos);
    // Every further pass moves back to the stroke's start.
    travel += (s.passes - 1) * norm(s.points.front() - s.points.back());
    pos = s.points.back();
  }
  return travel;
}

PlannedJob plan_paths(const CutJob& job, const PlanOptions& options) {
  PlannedJob out;
  out.page_number = job.page_number;
  out.page_index = job.page_index;
  out.width_mm = job.width_mm;
  out.height_mm = job.height_mm;
  out.registration_marks = job.registration_marks;
  out.material = job.material;

  const std::size_t n = job.paths.size();
  std::vector<PlannedPath> as_given;
  for (const CutPath& p : job.paths) as_given.push_back(make_stroke(p, Entry{0, 0, false}, options));
  out.travel_before_mm = travel_distance_mm(as_given, options.start_mm);

  if (!options.optimise_order) {
    out.paths = std::move(as_given);
  } else {
    // blockers[j]: cuts inside closed cut j that are not cut yet; j waits for them.
    std::vector<int> blockers(n, 0);
    std::vector<std::vector<std::size_t>> containers(n);
    for (std::size_t i = 0; i < n; ++i) {
      if (job.paths[i].op != PathOp::Cut) continue;
      for (std::size_t j = 0; j < n; ++j)
        if (j != i && job.paths[j].op == PathOp::Cut && encloses(job.paths[j], job.paths[i])) {
          containers[i].push_back(j);
          ++blockers[j];
        }
    }
    std::vector<bool> done(n, false);
    Vec2 pos = options.start_mm;
    for (PathOp level : {PathOp::Score, PathOp::Draw, PathOp::Cut}) {
      while (true) {
        std::size_t best = n;
        Entry best_e{std::numeric_limits<double>::infinity(), 0, false};
        for (std::size_t i = 0; i < n; ++i) {
          if (done[i] || job.paths[i].op != level || blockers[i] > 0) continue;
          const Entry e = best_entry(job.paths[i], pos);
          if (e.cost < best_e.cost) best = i, best_e = e;
        }
        if (best == n) break;
        done[best] = true;
        for (std::size_t j : containers[best]) --blockers[j];
        out.paths.push_back(make_stroke(job.paths[best], best_e, options));
        pos = out.paths.back().points.back();
      }
    }
  }
  out.travel_after_mm = travel_distance_mm(out.paths, options.start_mm);
  for (const PlannedPath& s : out.paths) out.tool_down_mm += s.passes * polyline_length(s.points);
  return out;
}

}  // namespace foldkit::plotter
