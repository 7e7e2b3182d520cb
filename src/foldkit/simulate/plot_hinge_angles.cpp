#include "foldkit/simulate/plot_hinge_angles.hpp"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "foldkit/error.hpp"
#include "foldkit/io/atomic_file.hpp"

namespace foldkit {

namespace {

struct Rgb {
  double r, g, b;
};

// Distinct colours for many lines: golden-angle hue steps at fixed saturation and value.
Rgb line_color(std::size_t i) {
  const double h = std::fmod(i * 137.50776, 360.0) / 60.0;
  const double s = 0.75, v = i % 2 ? 0.7 : 0.9;
  const double c = v * s, x = c * (1 - std::abs(std::fmod(h, 2.0) - 1)), m = v - c;
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(h) % 6) {
    case 0: r = c, g = x; break;
    case 1: r = x, g = c; break;
    case 2: g = c, b = x; break;
    case 3: g = x, b = c; break;
    case 4: r = x, b = c; break;
    default: r = c, b = x; break;
  }
  return {r + m, g + m, b + m};
}

// A "nice" tick step (1, 2, 5 x 10^k) giving about `target` ticks over `range`.
double nice_step(double range, int target) {
  const double raw = range / std::max(target, 1);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

// The plot area in pixels and the data range it shows, with the mapping between them.
struct PlotFrame {
  double height, left, right, top, bottom;
  double ymin, ymax, ystep;  // degrees
  double xmax, xstep;        // steps
  double X(double s) const { return left + (right - left) * s / xmax; }
  double Y(double a) const { return bottom - (bottom - top) * (a - ymin) / (ymax - ymin); }
};

// Room for the legend when there are hinges and for the title when there is one; the angle
// range covers every recorded angle and target, always including 0, in whole tick steps.
PlotFrame plot_frame(const SimulationResult& r, const HingePlotOptions& o) {
  PlotFrame f;
  const double W = o.width_px, H = o.height_px;
  const double legend_w = r.hinge_face.size() ? 170 : 0;
  f.height = H;
  f.left = 70, f.right = W - 20 - legend_w, f.top = o.title.empty() ? 25 : 50, f.bottom = H - 55;
  double ymin = 0, ymax = 0;
  for (const auto& row : r.angle_deg)
    for (double a : row) ymin = std::min(ymin, a), ymax = std::max(ymax, a);
  for (double t : r.target_deg) ymin = std::min(ymin, t), ymax = std::max(ymax, t);
  if (ymax - ymin < 1) ymax = ymin + 1;
  f.ystep = nice_step(ymax - ymin, 8);
  f.ymin = std::floor(ymin / f.ystep) * f.ystep;
  f.ymax = std::ceil(ymax / f.ystep) * f.ystep;
  f.xmax = std::max(1, r.steps);
  f.xstep = nice_step(f.xmax, 10);
  return f;
}

// Grid, ticks and their labels, the frame, the axis labels and the title.
void draw_axes(cairo_t* cr, const PlotFrame& f, const HingePlotOptions& o) {
  cairo_set_font_size(cr, 12);
  cairo_set_line_width(cr, 1);
  char buf[64];
  cairo_text_extents_t ext;
  for (double y = f.ymin; y <= f.ymax + 1e-9; y += f.ystep) {
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, f.left, f.Y(y));
    cairo_line_to(cr, f.right, f.Y(y));
    cairo_stroke(cr);
    std::snprintf(buf, sizeof buf, "%g", std::abs(y) < 1e-9 ? 0.0 : y);
    cairo_text_extents(cr, buf, &ext);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, f.left - 8 - ext.x_advance, f.Y(y) + 4);
    cairo_show_text(cr, buf);
  }
  for (double x = 0; x <= f.xmax + 1e-9; x += f.xstep) {
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, f.X(x), f.top);
    cairo_line_to(cr, f.X(x), f.bottom);
    cairo_stroke(cr);
    std::snprintf(buf, sizeof buf, "%g", x);
    cairo_text_extents(cr, buf, &ext);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, f.X(x) - ext.x_advance / 2, f.bottom + 18);
    cairo_show_text(cr, buf);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.5);
  cairo_rectangle(cr, f.left, f.top, f.right - f.left, f.bottom - f.top);
  cairo_stroke(cr);
  cairo_set_font_size(cr, 14);
  const char* xl = "step";
  cairo_text_extents(cr, xl, &ext);
  cairo_move_to(cr, (f.left + f.right) / 2 - ext.x_advance / 2, f.height - 15);
  cairo_show_text(cr, xl);
  const char* yl = "hinge angle (degrees)";
  cairo_text_extents(cr, yl, &ext);
  cairo_save(cr);
  cairo_move_to(cr, 22, (f.top + f.bottom) / 2 + ext.x_advance / 2);
  cairo_rotate(cr, -M_PI / 2);
  cairo_show_text(cr, yl);
  cairo_restore(cr);
  if (!o.title.empty()) {
    cairo_set_font_size(cr, 16);
    cairo_text_extents(cr, o.title.c_str(), &ext);
    cairo_move_to(cr, (f.left + f.right) / 2 - ext.x_advance / 2, 30);
    cairo_show_text(cr, o.title.c_str());
  }
}

// Targets (dotted) under the curves, then the curves and the first contact, clipped to the frame.
void draw_curves(cairo_t* cr, const PlotFrame& f, const SimulationResult& r) {
  const std::size_t nh = r.hinge_face.size();
  cairo_save(cr);
  cairo_rectangle(cr, f.left, f.top, f.right - f.left, f.bottom - f.top);
  cairo_clip(cr);
  const double dots[] = {2, 3};
  for (std::size_t i = 0; i < nh; ++i) {
    const Rgb c = line_color(i);
    cairo_set_source_rgba(cr, c.r, c.g, c.b, 0.6);
    cairo_set_line_width(cr, 1);
    cairo_set_dash(cr, dots, 2, 0);
    cairo_move_to(cr, f.left, f.Y(r.target_deg[i]));
    cairo_line_to(cr, f.right, f.Y(r.target_deg[i]));
    cairo_stroke(cr);
  }
  cairo_set_dash(cr, nullptr, 0, 0);
  cairo_set_line_width(cr, nh > 40 ? 1.0 : 1.8);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (std::size_t i = 0; i < nh; ++i) {
    const Rgb c = line_color(i);
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    for (std::size_t s = 0; s < r.angle_deg.size(); ++s) {
      if (s == 0) cairo_move_to(cr, f.X(0), f.Y(r.angle_deg[0][i]));
      else cairo_line_to(cr, f.X(double(s)), f.Y(r.angle_deg[s][i]));
    }
    cairo_stroke(cr);
  }
  if (r.first_contact) {  // the first contact, as a red vertical marker
    cairo_set_source_rgb(cr, 0.85, 0, 0);
    cairo_set_line_width(cr, 1.5);
    const double dash[] = {6, 4};
    cairo_set_dash(cr, dash, 2, 0);
    cairo_move_to(cr, f.X(r.first_contact->step), f.top);
    cairo_line_to(cr, f.X(r.first_contact->step), f.bottom);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
  }
  cairo_restore(cr);
}

// Legend right of the frame: "face f  target°" for the first `shown` hinges, how many more
// there are, and the first contact.
void draw_legend(cairo_t* cr, const PlotFrame& f, const SimulationResult& r, std::size_t shown) {
  const std::size_t nh = r.hinge_face.size();
  char buf[64];
  cairo_set_font_size(cr, 11);
  double ly = f.top + 10;
  const double lx = f.right + 15;
  for (std::size_t i = 0; i < shown; ++i, ly += 15) {
    const Rgb c = line_color(i);
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    cairo_set_line_width(cr, 2.5);
    cairo_move_to(cr, lx, ly - 4);
    cairo_line_to(cr, lx + 20, ly - 4);
    cairo_stroke(cr);
    std::snprintf(buf, sizeof buf, "face %d  %.1f\u00b0", r.hinge_face[i], r.target_deg[i]);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, lx + 26, ly);
    cairo_show_text(cr, buf);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  if (shown < nh) {
    std::snprintf(buf, sizeof buf, "+ %zu more hinges", nh - shown);
    cairo_move_to(cr, lx, ly);
    cairo_show_text(cr, buf);
    ly += 15;
  }
  if (r.first_contact) {
    cairo_set_source_rgb(cr, 0.85, 0, 0);
    std::snprintf(buf, sizeof buf, "contact %d-%d, step %d", r.first_contact->face_a, r.first_contact->face_b,
                  r.first_contact->step);
    cairo_move_to(cr, lx, ly + 5);
    cairo_show_text(cr, buf);
  }
}

void draw(cairo_t* cr, const SimulationResult& r, const HingePlotOptions& o) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, o.font.c_str(), CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  const PlotFrame f = plot_frame(r, o);
  draw_axes(cr, f, o);
  draw_curves(cr, f, r);
  const std::size_t shown = std::min<std::size_t>(r.hinge_face.size(), std::max(o.max_legend_entries, 0));
  draw_legend(cr, f, r, shown);
}

void check(cairo_status_t st, const std::string& path) {
  if (st != CAIRO_STATUS_SUCCESS) throw OutputError(path, cairo_status_to_string(st));
}

}  // namespace

void plot_hinge_angles(const SimulationResult& result, const std::string& svg_path, const std::string& png_path,
                       const HingePlotOptions& options) {
  if (!svg_path.empty())
    produce_file_atomic(svg_path, [&](const std::string& tmp) {
      cairo_surface_t* s = cairo_svg_surface_create(tmp.c_str(), options.width_px, options.height_px);
      cairo_t* cr = cairo_create(s);
      draw(cr, result, options);
      const cairo_status_t st = cairo_status(cr);
      cairo_destroy(cr);
      cairo_surface_finish(s);
      const cairo_status_t ss = cairo_surface_status(s);
      cairo_surface_destroy(s);
      check(st, svg_path);
      check(ss, svg_path);
    });
  if (!png_path.empty())
    produce_file_atomic(png_path, [&](const std::string& tmp) {
      cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, options.width_px, options.height_px);
      cairo_t* cr = cairo_create(s);
      draw(cr, result, options);
      const cairo_status_t st = cairo_status(cr);
      cairo_destroy(cr);
      const cairo_status_t ws = cairo_surface_write_to_png(s, tmp.c_str());
      cairo_surface_destroy(s);
      check(st, png_path);
      check(ws, png_path);
    });
}

}  // namespace foldkit
