#include "foldkit/render/draw_storyboard.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

namespace foldkit {

namespace {

constexpr double kMm = 72.0 / 25.4;  // PDF points per mm

// Flat-shaded orthographic view of the posed faces in a box: painter's algorithm by depth.
struct View {
  Vec3 d, right, up;
  double minx = 1e300, maxx = -1e300, miny = 1e300, maxy = -1e300;
};

View make_view() {
  View v;
  // A fixed oblique view direction, so every step is seen the same way.
  v.d = normalized(Vec3{0.5, 0.6, 0.62});
  v.right = normalized(cross(Vec3{0, 1, 0}, v.d));
  v.up = cross(v.d, v.right);
  return v;
}

void extend(View& v, const std::vector<Triangle3>& tris) {
  for (const auto& t : tris)
    for (const Vec3& p : t) {
      v.minx = std::min(v.minx, dot(p, v.right)), v.maxx = std::max(v.maxx, dot(p, v.right));
      v.miny = std::min(v.miny, dot(p, v.up)), v.maxy = std::max(v.maxy, dot(p, v.up));
    }
}

// One scale for all steps (the bounds of every pose), so the steps compare; each pose centred
// in its own cell (with one centre for all, a folded model sat in a corner of its cell).
void draw_pose(cairo_t* cr, const View& v, const std::vector<Triangle3>& tris, double x, double y, double w, double h) {
  if (tris.empty() || v.maxx <= v.minx) return;
  const double s = std::min(w / (v.maxx - v.minx), h / std::max(v.maxy - v.miny, 1e-9)) * 0.9;
  View own{v.d, v.right, v.up};
  extend(own, tris);
  const double cx = x + w / 2, cy = y + h / 2, mx = (own.minx + own.maxx) / 2, my = (own.miny + own.maxy) / 2;
  std::vector<std::pair<double, int>> order;
  for (int i = 0; i < static_cast<int>(tris.size()); ++i)
    order.push_back({dot(tris[i][0] + tris[i][1] + tris[i][2], v.d) / 3, i});
  std::sort(order.begin(), order.end());
  const Vec3 light = normalized(Vec3{0.3, 0.8, 0.5});
  // The viewer looks along -d, so larger p.d is nearer: draw ascending.
  cairo_set_line_width(cr, 0.3);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (const auto& [depth, i] : order) {
    const auto& t = tris[i];
    Vec3 n = cross(t[1] - t[0], t[2] - t[0]);
    if (norm(n) == 0) continue;
    n = normalized(n);
    const bool front = dot(n, v.d) > 0;  // the printed outside faces the viewer
    const double shade = 0.35 + 0.65 * std::abs(dot(n, light));
    for (int k = 0; k < 3; ++k) {
      const double px = cx + (dot(t[k], v.right) - mx) * s, py = cy - (dot(t[k], v.up) - my) * s;
      if (k == 0) cairo_move_to(cr, px, py);
      else cairo_line_to(cr, px, py);
    }
    cairo_close_path(cr);
    if (front) cairo_set_source_rgb(cr, 0.95 * shade, 0.85 * shade, 0.6 * shade);
    else cairo_set_source_rgb(cr, 0.75 * shade, 0.75 * shade, 0.8 * shade);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    cairo_stroke(cr);
  }
}

// One line of text with its baseline size * 1.35 below y; returns the new y.
double line(cairo_t* cr, const std::string& font, double x, double y, double size, const std::string& s, bool bold) {
  cairo_select_font_face(cr, font.c_str(), CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_set_source_rgb(cr, 0, 0, 0);
  y += size * 1.35;
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, s.c_str());
  return y;
}

}  // namespace

double draw_paragraph(cairo_t* cr, const std::string& font, double x, double y, double size, const std::string& s,
                      double width, bool bold) {
  cairo_select_font_face(cr, font.c_str(), CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  std::string text, word;
  auto flush_word = [&] {
    const std::string trial = text.empty() ? word : text + " " + word;
    cairo_text_extents_t e;
    cairo_text_extents(cr, trial.c_str(), &e);
    if (e.x_advance > width && !text.empty()) {
      y = line(cr, font, x, y, size, text, bold);
      text = word;
    } else {
      text = trial;
    }
    word.clear();
  };
  for (char c : s) {
    if (c == ' ' || c == '\n') flush_word();
    else word += c;
  }
  if (!word.empty()) flush_word();
  if (!text.empty()) y = line(cr, font, x, y, size, text, bold);
  return y;
}

double draw_storyboard(cairo_t* cr, const Net& net, const std::string& title, const std::string& footer,
                       const StoryboardOptions& o) {
  const double kW = kA4WidthPt, kH = kA4HeightPt;
  line(cr, o.font, 15 * kMm, 12 * kMm, 16, title, true);
  const ArticulatedNet an = make_articulated_net(net, 0);
  const int steps = std::max(2, o.steps);
  const int rows = (steps + 1) / 2;
  const double gx = 15 * kMm, gy = 30 * kMm, cw = (kW - 30 * kMm) / 2,
               ch = (kH - 70 * kMm - o.reserved_bottom_pt) / rows;
  std::vector<Rigid> poses;
  std::vector<std::vector<Triangle3>> tris(steps);
  View view = make_view();
  for (int k = 0; k < steps; ++k) {
    an.pose(o.path, static_cast<double>(k) / (steps - 1), poses);
    tris[k].resize(an.num_faces);
    for (int f = 0; f < an.num_faces; ++f) tris[k][f] = transform(poses[f], an.rest[f]);
    extend(view, tris[k]);
  }
  for (int k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) / (steps - 1);
    const double x = gx + (k % 2) * cw, y = gy + (k / 2) * ch;
    cairo_set_source_rgb(cr, 0.8, 0.8, 0.8);
    cairo_set_line_width(cr, 0.5);
    cairo_rectangle(cr, x + 3, y + 3, cw - 6, ch - 6);
    cairo_stroke(cr);
    draw_pose(cr, view, tris[k], x + 6, y + 6, cw - 12, ch - 26);
    char caption[64];
    std::snprintf(caption, sizeof caption, "step %d: t = %.*f", k + 1, steps == 6 ? 1 : 2, t);
    line(cr, o.font, x + 10, y + ch - 22, 10, caption, false);
  }
  return draw_paragraph(cr, o.font, 15 * kMm, gy + rows * ch + 4, 10, footer, kW - 30 * kMm);
}

}  // namespace foldkit
