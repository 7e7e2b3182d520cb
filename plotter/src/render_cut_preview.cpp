#include "foldkit/plotter/render_cut_preview.hpp"

#include <cairo-svg.h>
#include <cairo.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <memory>

#include "foldkit/error.hpp"
#include "foldkit/io/atomic_file.hpp"

namespace foldkit::plotter {

namespace {

struct Rgb {
  double r, g, b;
};

// Blade red, other tools (scoring tool, pen) blue then green, solid knife, dashed otherwise.
Rgb tool_colour(const DecodedStroke& s) {
  if (s.blade) return s.holder == 1 ? Rgb{0.85, 0.1, 0.1} : Rgb{0.6, 0.0, 0.5};
  return s.holder == 2 ? Rgb{0.1, 0.3, 0.9} : Rgb{0.1, 0.6, 0.2};
}

std::string tool_name(const DecodedStroke& s) {
  return "holder " + std::to_string(s.holder) + (s.blade ? " knife" : " tool/pen") + ", force " +
         std::to_string(s.force);
}

void draw(cairo_t* cr, const std::vector<DecodedStroke>& strokes, const CutPreviewOptions& o) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_set_line_width(cr, 0.3);
  cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
  cairo_rectangle(cr, 0, 0, o.width_mm, o.height_mm);
  cairo_stroke(cr);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  std::map<std::string, std::pair<Rgb, int>> legend;
  for (const DecodedStroke& s : strokes) {
    if (s.points.size() < 2) continue;
    const Rgb c = tool_colour(s);
    auto& entry = legend[tool_name(s)];
    entry.first = c;
    ++entry.second;
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    cairo_set_line_width(cr, 0.25);
    const double dash[] = {1.5, 0.8};
    cairo_set_dash(cr, dash, s.blade ? 0 : 2, 0);
    cairo_move_to(cr, s.points[0].x + o.origin_mm.x, s.points[0].y + o.origin_mm.y);
    for (std::size_t i = 1; i < s.points.size(); ++i)
      cairo_line_to(cr, s.points[i].x + o.origin_mm.x, s.points[i].y + o.origin_mm.y);
    cairo_stroke(cr);
    // Where the stroke starts.
    cairo_arc(cr, s.points[0].x + o.origin_mm.x, s.points[0].y + o.origin_mm.y, 0.4, 0, 2 * M_PI);
    cairo_fill(cr);
  }
  cairo_set_dash(cr, nullptr, 0, 0);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 3.5);
  double y = 5;
  if (!o.title.empty()) {
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    cairo_move_to(cr, 3, y);
    cairo_show_text(cr, o.title.c_str());
    y += 4.5;
  }
  for (const auto& [name, entry] : legend) {
    cairo_set_source_rgb(cr, entry.first.r, entry.first.g, entry.first.b);
    cairo_move_to(cr, 3, y);
    cairo_show_text(cr, (name + ": " + std::to_string(entry.second) + " strokes").c_str());
    y += 4.5;
  }
}

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

void write_cut_preview(const std::string& path, const std::vector<DecodedStroke>& strokes, const CutPreviewOptions& o) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext != ".svg" && ext != ".png") throw UsageError("preview " + path + ": must end in .svg or .png");
  if (!(o.width_mm > 0 && o.height_mm > 0 && o.px_per_mm > 0)) throw UsageError("preview: empty sheet");
  std::string bytes;
  cairo_surface_t* surface = nullptr;
  if (ext == ".svg") {
    surface = cairo_svg_surface_create_for_stream(append, &bytes, o.width_mm, o.height_mm);
    cairo_svg_surface_set_document_unit(surface, CAIRO_SVG_UNIT_MM);
  } else {
    surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(std::ceil(o.width_mm * o.px_per_mm)),
                                         static_cast<int>(std::ceil(o.height_mm * o.px_per_mm)));
  }
  const std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> owner(surface, cairo_surface_destroy);
  cairo_t* cr = cairo_create(surface);
  if (ext == ".png") cairo_scale(cr, o.px_per_mm, o.px_per_mm);
  draw(cr, strokes, o);
  cairo_destroy(cr);
  if (ext == ".png") {
    cairo_surface_flush(surface);
    if (cairo_surface_write_to_png_stream(surface, append, &bytes) != CAIRO_STATUS_SUCCESS)
      throw OutputError(path, "cannot encode the PNG");
  } else {
    cairo_surface_finish(surface);
  }
  if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS)
    throw OutputError(path, cairo_status_to_string(cairo_surface_status(surface)));
  write_file_atomic(path, bytes);
}

}  // namespace foldkit::plotter
