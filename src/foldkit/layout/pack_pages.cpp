#include "foldkit/layout/pack_pages.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>

#include "foldkit/error.hpp"
#include "foldkit/layout/best_rotation.hpp"
#include "foldkit/layout/glue_tab.hpp"

namespace foldkit {

Vec2 rotate_deg(Vec2 p, double deg) {
  if (deg == 0) return p;
  const double a = deg * M_PI / 180.0, c = std::cos(a), s = std::sin(a);
  return {c * p.x - s * p.y, s * p.x + c * p.y};
}

std::vector<Vec2> grow_convex(const std::vector<Vec2>& poly, double d) {
  if (d <= 0) return poly;
  const double r = d / std::cos(M_PI / 8);
  std::vector<Vec2> pts;
  pts.reserve(8 * poly.size());
  for (const Vec2& p : poly)
    for (int k = 0; k < 8; ++k) {
      const double a = (k + 0.5) * M_PI / 4;
      pts.push_back({p.x + r * std::cos(a), p.y + r * std::sin(a)});
    }
  return convex_hull_points(pts);
}

namespace {

struct Box {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  void add(Vec2 p) { x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y); }
  void add(const Box& b) {
    x0 = std::min(x0, b.x0), y0 = std::min(y0, b.y0), x1 = std::max(x1, b.x1), y1 = std::max(y1, b.y1);
  }
  bool overlaps(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
  Box moved(Vec2 t) const { return {x0 + t.x, y0 + t.y, x1 + t.x, y1 + t.y}; }
};

Box box_of(const std::vector<Vec2>& pts) {
  Box b;
  for (const Vec2& p : pts) b.add(p);
  return b;
}

double polygon_area(const std::vector<Vec2>& p) {
  double s = 0;
  for (std::size_t i = 0; i < p.size(); ++i) s += cross(p[i], p[(i + 1) % p.size()]);
  return std::abs(0.5 * s);
}

// An item at one rotation, moved so that its box starts at (0, 0).
struct Shape {
  double rotation = 0;
  Vec2 shift;  // normalised = rotate(p) + shift
  std::vector<std::vector<Vec2>> raw, grown;
  std::vector<Box> raw_box, grown_box;
  std::vector<Vec2> samples;  // one interior point per raw polygon (its centroid)
  Box all_grown;
  double w = 0, h = 0;
};

Shape make_shape(const PackItem& item, double rotation, double gap) {
  Shape s;
  s.rotation = rotation;
  Box b;
  for (const auto& poly : item.polygons) {
    std::vector<Vec2> r;
    r.reserve(poly.size());
    for (const Vec2& p : poly) r.push_back(rotate_deg(p, rotation));
    for (const Vec2& p : r) b.add(p);
    s.raw.push_back(std::move(r));
  }
  s.shift = {-b.x0, -b.y0};
  s.w = b.x1 - b.x0;
  s.h = b.y1 - b.y0;
  for (auto& poly : s.raw) {
    Vec2 c{0, 0};
    for (Vec2& p : poly) p = p + s.shift, c = c + p;
    s.samples.push_back((1.0 / static_cast<double>(poly.size())) * c);
    s.raw_box.push_back(box_of(poly));
    s.grown.push_back(grow_convex(poly, gap));
    s.grown_box.push_back(box_of(s.grown.back()));
    s.all_grown.add(s.grown_box.back());
  }
  return s;
}

// What is already on a page: the polygons (region coordinates), a coarse grid of them for the
// exact tests, and a fine bitmap of cells lying wholly inside one of them for quick rejection.
class PageState {
 public:
  PageState(double w, double h) : w_(w), h_(h) {
    nx_ = std::max(1, static_cast<int>(std::ceil(w / kCoarse)));
    ny_ = std::max(1, static_cast<int>(std::ceil(h / kCoarse)));
    cells_.resize(static_cast<std::size_t>(nx_) * ny_);
    fx_ = std::max(1, static_cast<int>(std::ceil(w / kFine)));
    fy_ = std::max(1, static_cast<int>(std::ceil(h / kFine)));
    full_.assign(static_cast<std::size_t>(fx_) * fy_, 0);
  }

  void add(const Shape& s, Vec2 t) {
    for (std::size_t i = 0; i < s.raw.size(); ++i) {
      std::vector<Vec2> poly;
      for (const Vec2& p : s.raw[i]) poly.push_back(p + t);
      const Box b = s.raw_box[i].moved(t);
      const int id = static_cast<int>(polys_.size());
      polys_.push_back(poly);
      boxes_.push_back(b);
      for (int cy = coarse_y(b.y0); cy <= coarse_y(b.y1); ++cy)
        for (int cx = coarse_x(b.x0); cx <= coarse_x(b.x1); ++cx) cells_[cy * nx_ + cx].push_back(id);
      mark_full(poly, b);
    }
  }

  // True when the shape at offset t overlaps nothing on the page (grown polygons against the
  // placed ones, exactly). `hint` is the polygon that collided last time, tried first.
  bool free(const Shape& s, Vec2 t, int& hint) const {
    for (const Vec2& c : s.samples) {
      const Vec2 q = c + t;
      const int x = static_cast<int>(q.x / kFine), y = static_cast<int>(q.y / kFine);
      if (x >= 0 && y >= 0 && x < fx_ && y < fy_ && full_[y * fx_ + x]) return false;
    }
    if (hint >= 0 && hint < static_cast<int>(s.grown.size()) && collides(s, hint, t)) return false;
    for (int i = 0; i < static_cast<int>(s.grown.size()); ++i)
      if (i != hint && collides(s, i, t)) {
        hint = i;
        return false;
      }
    return true;
  }

  bool empty() const { return polys_.empty(); }

 private:
  static constexpr double kCoarse = 8, kFine = 1;
  int coarse_x(double x) const { return std::clamp(static_cast<int>(std::floor(x / kCoarse)), 0, nx_ - 1); }
  int coarse_y(double y) const { return std::clamp(static_cast<int>(std::floor(y / kCoarse)), 0, ny_ - 1); }

  bool collides(const Shape& s, int i, Vec2 t) const {
    const Box b = s.grown_box[i].moved(t);
    std::vector<Vec2> moved;
    for (int cy = coarse_y(b.y0); cy <= coarse_y(b.y1); ++cy)
      for (int cx = coarse_x(b.x0); cx <= coarse_x(b.x1); ++cx)
        for (int id : cells_[cy * nx_ + cx]) {
          if (!b.overlaps(boxes_[id])) continue;
          if (moved.empty())
            for (const Vec2& p : s.grown[i]) moved.push_back(p + t);
          if (convex_interiors_overlap(moved, polys_[id])) return true;
        }
    return false;
  }

  void mark_full(const std::vector<Vec2>& poly, const Box& b) {
    // A cell is full when its four corners lie inside the convex polygon (either orientation).
    double sign = 0;
    for (std::size_t i = 0; i < poly.size() && sign == 0; ++i) {
      const double c = cross(poly[(i + 1) % poly.size()] - poly[i], poly[(i + 2) % poly.size()] - poly[i]);
      sign = c > 0 ? 1 : c < 0 ? -1 : 0;
    }
    if (sign == 0) return;
    auto inside = [&](Vec2 q) {
      for (std::size_t i = 0; i < poly.size(); ++i)
        if (sign * cross(poly[(i + 1) % poly.size()] - poly[i], q - poly[i]) <= 1e-9) return false;
      return true;
    };
    const int x0 = std::max(0, static_cast<int>(std::floor(b.x0 / kFine)));
    const int y0 = std::max(0, static_cast<int>(std::floor(b.y0 / kFine)));
    const int x1 = std::min(fx_ - 1, static_cast<int>(std::floor(b.x1 / kFine)));
    const int y1 = std::min(fy_ - 1, static_cast<int>(std::floor(b.y1 / kFine)));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        if (full_[y * fx_ + x]) continue;
        const double px = x * kFine, py = y * kFine;
        if (inside({px, py}) && inside({px + kFine, py}) && inside({px, py + kFine}) &&
            inside({px + kFine, py + kFine}))
          full_[y * fx_ + x] = 1;
      }
  }

  double w_, h_;
  int nx_, ny_, fx_, fy_;
  std::vector<std::vector<Vec2>> polys_;
  std::vector<Box> boxes_;
  std::vector<std::vector<int>> cells_;
  std::vector<std::uint8_t> full_;
};

std::vector<double> positions(double room, double step) {
  std::vector<double> out;
  if (room < 0) return out;
  for (double v = 0; v < room; v += step) out.push_back(v);
  out.push_back(room);
  return out;
}

// The rotations to try: multiples of the step below 360 degrees (only 0 without a valid step).
std::vector<double> rotation_angles(const PackOptions& o) {
  const double step = o.rotation_step_deg > 0 && o.rotation_step_deg < 360 ? o.rotation_step_deg : 360;
  std::vector<double> rotations;
  for (double r = 0; r < 360 - 1e-9; r += step) rotations.push_back(r);
  return rotations;
}

// Own-page items first, in their order (their page numbers follow the input), then the
// rest largest first.
std::vector<int> packing_order(const std::vector<PackItem>& items, const std::vector<double>& area) {
  std::vector<int> order(items.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    if (items[a].own_page != items[b].own_page) return items[a].own_page;
    if (items[a].own_page) return a < b;
    return area[a] > area[b];
  });
  return order;
}

// The item at each rotation at which it fits the region.
std::vector<Shape> fitting_shapes(const PackItem& item, const std::vector<double>& rotations, const PackOptions& o) {
  std::vector<Shape> shapes;
  for (double r : rotations) {
    Shape s = make_shape(item, r, o.gap_mm);
    if (s.w <= o.width + 1e-9 && s.h <= o.height + 1e-9) shapes.push_back(std::move(s));
  }
  if (shapes.empty()) throw UsageError("packing: a piece does not fit the printable area at any rotation");
  return shapes;
}

// The pages so far. Two bounds keep packing thousands of small items (the glue strips of a
// detailed net) near-linear instead of scanning every full page for each: items come largest
// first, so a page where kClosingFailures items in a row found no room is closed to the rest,
// and the scan of a page starts a row above where its last item went (rows further up were
// full for an item at least as large).
struct Pages {
  static constexpr int kClosingFailures = 16;
  std::vector<PageState> state;
  std::vector<bool> has_own;
  std::vector<std::vector<int>> items;
  std::vector<int> failures_in_a_row;
  std::vector<double> resume_y;

  int size() const { return static_cast<int>(state.size()); }
  int open(double width, double height) {
    state.emplace_back(width, height);
    has_own.push_back(false);
    items.emplace_back();
    failures_in_a_row.push_back(0);
    resume_y.push_back(0);
    return size() - 1;
  }
  // Puts item i, shape s at offset t, on page p.
  void place(int p, int i, bool own_page, const Shape& s, Vec2 t) {
    state[p].add(s, t);
    failures_in_a_row[p] = 0;
    resume_y[p] = std::max(0.0, t.y - s.h);
    has_own[p] = has_own[p] || own_page;
    items[p].push_back(i);
  }
};

// The best place on page p for one of `shapes`: lowest bottom edge, then leftmost right edge,
// scanning rows from top to bottom. False when none fits (best_shape, best_t are left alone).
bool best_place_on_page(const Pages& pages, int p, const std::vector<Shape>& shapes, const PackOptions& o,
                        int& best_shape, Vec2& best_t) {
  bool placed = false;
  double best_score = std::numeric_limits<double>::infinity(), best_x = best_score;
  for (int si = 0; si < static_cast<int>(shapes.size()); ++si) {
    const Shape& s = shapes[si];
    int hint = -1;
    bool found = false;
    for (double y : positions(o.height - s.h, o.grid_mm)) {
      if (y < pages.resume_y[p]) continue;
      if (y + s.h >= best_score - 1e-9) break;
      for (double x : positions(o.width - s.w, o.grid_mm))
        if (pages.state[p].free(s, {x, y}, hint)) {
          const double score = y + s.h;
          if (score < best_score - 1e-9 || (score < best_score + 1e-9 && x + s.w < best_x)) {
            best_score = score, best_x = x + s.w;
            best_shape = si, best_t = {x, y};
            placed = true;
          }
          found = true;
          break;
        }
      if (found) break;
    }
  }
  return placed;
}

// Centres each page's items as a group in the region.
void centre_pages(const std::vector<PackItem>& items, const std::vector<std::vector<int>>& on_page,
                  const PackOptions& o, PackResult& res) {
  for (std::size_t p = 0; p < on_page.size(); ++p) {
    Box b;
    for (int i : on_page[p])
      for (const auto& poly : items[i].polygons)
        for (const Vec2& q : poly) b.add(rotate_deg(q, res.placements[i].rotation_deg) + res.placements[i].offset);
    const Vec2 t{(o.width - (b.x1 - b.x0)) / 2 - b.x0, (o.height - (b.y1 - b.y0)) / 2 - b.y0};
    for (int i : on_page[p]) res.placements[i].offset = res.placements[i].offset + t;
  }
}

}  // namespace

PackResult pack_items(const std::vector<PackItem>& items, const PackOptions& o) {
  PackResult res;
  res.placements.resize(items.size());
  if (!(o.width > 0 && o.height > 0)) throw UsageError("packing: the region is empty");
  const std::vector<double> rotations = rotation_angles(o);

  std::vector<double> area(items.size(), 0);
  double total = 0;
  for (std::size_t i = 0; i < items.size(); ++i) {
    for (const auto& p : items[i].polygons) area[i] += polygon_area(p);
    total += area[i];
  }

  Pages pages;
  for (int i : packing_order(items, area)) {
    const PackItem& item = items[i];
    const std::vector<Shape> shapes = fitting_shapes(item, rotations, o);
    int page = -1, best_shape = -1;
    Vec2 best_t;
    for (int p = item.own_page ? pages.size() : 0; p < pages.size() && page < 0; ++p) {
      if (item.own_page && pages.has_own[p]) continue;
      if (pages.failures_in_a_row[p] >= Pages::kClosingFailures) continue;
      if (best_place_on_page(pages, p, shapes, o, best_shape, best_t)) page = p;
      else ++pages.failures_in_a_row[p];
    }
    if (page < 0) {
      page = pages.open(o.width, o.height);
      best_shape = 0;  // an empty page: the item as it comes, at the top left
      best_t = {0, 0};
    }
    const Shape& s = shapes[best_shape];
    pages.place(page, i, item.own_page, s, best_t);
    res.placements[i] = {page, s.rotation, s.shift + best_t};
  }
  if (o.centre) centre_pages(items, pages.items, o, res);
  res.pages = pages.size();
  int own = 0;
  for (const PackItem& it : items) own += it.own_page;
  res.lower_bound = std::max(own, static_cast<int>(std::ceil(total / (o.width * o.height) - 1e-9)));
  if (items.empty()) res.lower_bound = 0;
  res.fill = res.pages > 0 ? total / (res.pages * o.width * o.height) : 0;
  return res;
}

}  // namespace foldkit
