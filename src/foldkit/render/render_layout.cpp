#include "foldkit/render/render_layout.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "foldkit/error.hpp"
#include "foldkit/io/atomic_file.hpp"

namespace foldkit {

namespace {

constexpr double kPtPerMm = 72.0 / 25.4;

// Line styles (mm). Valley dashed and mountain dash-dot follow the origami convention
// (Yoshizawa-Randlett); the colours only help, the dashes alone tell the kinds apart.
constexpr double kCutWidth = 0.25, kScoreWidth = 0.2, kFlatWidth = 0.1;
const double kValleyDash[] = {2.0, 1.2};
const double kMountainDash[] = {2.4, 0.8, 0.3, 0.8};

struct Rgb {
  double r, g, b;
};
constexpr Rgb kCut{0, 0, 0}, kValley{0.1, 0.3, 0.85}, kMountain{0.85, 0.15, 0.1}, kFlat{0.75, 0.75, 0.75},
    kTabFill{0.9, 0.9, 0.9}, kText{0, 0, 0}, kOrderText{0.1, 0.3, 0.85};

void set_rgb(cairo_t* cr, Rgb c) { cairo_set_source_rgb(cr, c.r, c.g, c.b); }

double linear_to_srgb(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
}

void polyline(cairo_t* cr, const std::vector<Vec2>& pts, bool closed) {
  if (pts.empty()) return;
  cairo_move_to(cr, pts[0].x, pts[0].y);
  for (std::size_t i = 1; i < pts.size(); ++i) cairo_line_to(cr, pts[i].x, pts[i].y);
  if (closed) cairo_close_path(cr);
}

void stroke_styled(cairo_t* cr, Rgb color, double width, const double* dash, int ndash) {
  set_rgb(cr, color);
  cairo_set_line_width(cr, width);
  cairo_set_dash(cr, dash, ndash, 0);
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
}

// Centred text (cap-height centre on `pos`), rotated; optional underline.
void draw_text(cairo_t* cr, const std::string& text, Vec2 pos, double angle_deg, double size,
               bool underline, Rgb color) {
  cairo_save(cr);
  cairo_translate(cr, pos.x, pos.y);
  cairo_rotate(cr, angle_deg * M_PI / 180.0);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t ext;
  cairo_text_extents(cr, text.c_str(), &ext);
  const double cap = 0.73 * size;
  set_rgb(cr, color);
  cairo_move_to(cr, -ext.x_advance / 2, cap / 2);
  cairo_show_text(cr, text.c_str());
  if (underline) {
    cairo_set_line_width(cr, std::max(0.06, 0.07 * size));
    cairo_move_to(cr, -ext.x_advance / 2, cap / 2 + 0.15 * size);
    cairo_line_to(cr, ext.x_advance / 2, cap / 2 + 0.15 * size);
    cairo_stroke(cr);
  }
  cairo_restore(cr);
}

void draw_legend_item(cairo_t* cr, double x, double y, const char* name, Rgb c, double width,
                      const double* dash, int ndash) {
  cairo_move_to(cr, x, y);
  cairo_line_to(cr, x + 10, y);
  stroke_styled(cr, c, width, dash, ndash);
  cairo_set_font_size(cr, 2.6);
  set_rgb(cr, kText);
  cairo_move_to(cr, x + 11.5, y + 0.9);
  cairo_show_text(cr, name);
}

void draw_page(cairo_t* cr, const LayoutResult& L, const LayoutPage& page, const RenderOptions& o,
               bool paint_background) {
  if (paint_background) {
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
  }
  cairo_select_font_face(cr, o.font.c_str(), CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);

  // Faces (colours), then glue tabs shaded so the glue area is obvious.
  const bool colors = o.color_faces && L.face_colors.size() == L.face_points.size();
  for (std::size_t f = 0; f < L.face_points.size(); ++f) {
    if (L.face_page[f] != page.index) continue;
    if (!colors) break;
    const Color& c = L.face_colors[f];
    const auto& t = L.face_points[f];
    polyline(cr, {t.begin(), t.end()}, true);
    cairo_set_source_rgb(cr, linear_to_srgb(c.r), linear_to_srgb(c.g), linear_to_srgb(c.b));
    cairo_fill(cr);
  }
  for (const GlueTab& t : L.tabs) {
    if (t.page != page.index) continue;
    polyline(cr, {t.corners.begin(), t.corners.end()}, true);
    set_rgb(cr, kTabFill);
    cairo_fill(cr);
  }

  for (const LayoutPath& p : page.paths) {
    if (p.op != PathOp::Score) continue;
    polyline(cr, p.points, p.closed);
    if (p.flat)
      stroke_styled(cr, kFlat, kFlatWidth, nullptr, 0);
    else if (p.kind == CreaseKind::Valley)
      stroke_styled(cr, kValley, kScoreWidth, kValleyDash, 2);
    else
      stroke_styled(cr, kMountain, kScoreWidth, kMountainDash, 4);
  }
  for (const LayoutPath& p : page.paths) {
    if (p.op == PathOp::Score) continue;
    polyline(cr, p.points, p.closed);
    stroke_styled(cr, kCut, p.op == PathOp::Cut ? kCutWidth : kScoreWidth, nullptr, 0);
  }
  for (const LayoutLabel& l : page.labels)
    draw_text(cr, l.text, l.pos, l.angle_deg, l.size_mm, l.underline,
              l.role == LayoutLabel::Role::Order ? kOrderText : kText);

  // Title and legend in the band above the net.
  const double x = L.margin_mm, y = L.margin_mm;
  cairo_set_font_size(cr, 3.5);
  set_rgb(cr, kText);
  cairo_move_to(cr, x, y + 3);
  cairo_show_text(cr, page.title.c_str());
  if (o.legend) {
    const double ly = y + 8;
    draw_legend_item(cr, x, ly, "cut", kCut, kCutWidth, nullptr, 0);
    draw_legend_item(cr, x + 28, ly, "mountain fold", kMountain, kScoreWidth, kMountainDash, 4);
    draw_legend_item(cr, x + 70, ly, "valley fold", kValley, kScoreWidth, kValleyDash, 2);
    cairo_set_font_size(cr, 2.6);
    set_rgb(cr, kText);
    cairo_move_to(cr, x + 108, ly + 0.9);
    cairo_show_text(cr, "grey: glue tab   blue number: glue order   underlined: read upright");
  }
}

void check(cairo_surface_t* s, const std::string& path) {
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS)
    throw OutputError(path, std::string("cairo: ") + cairo_status_to_string(cairo_surface_status(s)));
}

RenderOptions::Format format_of(const RenderOptions& o, const std::string& path) {
  if (o.format != RenderOptions::Format::Auto) return o.format;
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".pdf") return RenderOptions::Format::Pdf;
  if (ext == ".svg") return RenderOptions::Format::Svg;
  if (ext == ".png") return RenderOptions::Format::Png;
  throw UsageError("output must end in .pdf, .svg or .png: " + path);
}

}  // namespace

std::string page_file_path(const std::string& path, int index) {
  if (index == 0) return path;
  const std::filesystem::path p(path);
  return (p.parent_path() / (p.stem().string() + "-" + std::to_string(index + 1) + p.extension().string()))
      .string();
}

std::vector<std::string> render_layout(const LayoutResult& L, const RenderOptions& o,
                                       const std::string& path) {
  const auto format = format_of(o, path);
  if (L.pages.empty()) throw UsageError("the layout has no pages");
  std::vector<std::string> written;
  if (format == RenderOptions::Format::Pdf) {
    produce_file_atomic(path, [&](const std::string& tmp) {
      const LayoutPage& first = L.pages.front();
      cairo_surface_t* s = cairo_pdf_surface_create(tmp.c_str(), first.width_mm * kPtPerMm, first.height_mm * kPtPerMm);
      check(s, path);
      cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_TITLE, (L.model + " net").c_str());
      cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATOR, "foldkit layout");
      cairo_t* cr = cairo_create(s);
      for (const LayoutPage& page : L.pages) {
        cairo_pdf_surface_set_size(s, page.width_mm * kPtPerMm, page.height_mm * kPtPerMm);
        cairo_save(cr);
        cairo_scale(cr, kPtPerMm, kPtPerMm);
        draw_page(cr, L, page, o, false);
        cairo_restore(cr);
        cairo_show_page(cr);
      }
      const cairo_status_t st = cairo_status(cr);
      cairo_destroy(cr);
      cairo_surface_finish(s);
      const cairo_status_t sst = cairo_surface_status(s);
      cairo_surface_destroy(s);
      if (st != CAIRO_STATUS_SUCCESS || sst != CAIRO_STATUS_SUCCESS)
        throw OutputError(path, std::string("cairo: ") + cairo_status_to_string(st != CAIRO_STATUS_SUCCESS ? st : sst));
    });
    written.push_back(path);
    return written;
  }
  for (const LayoutPage& page : L.pages) {
    const std::string out = page_file_path(path, page.index);
    produce_file_atomic(out, [&](const std::string& tmp) {
      cairo_surface_t* s = nullptr;
      double unit = 1;  // device units per mm
      if (format == RenderOptions::Format::Svg) {
        // With the document unit set to mm, cairo writes width="210mm" and a viewBox in the same
        // numbers, so one user unit is one millimetre in Cricut/Silhouette importers.
        s = cairo_svg_surface_create(tmp.c_str(), page.width_mm, page.height_mm);
        cairo_svg_surface_set_document_unit(s, CAIRO_SVG_UNIT_MM);
      } else {
        if (!(o.dpi > 0 && o.dpi <= 2400)) throw UsageError("--dpi must be in (0, 2400]");
        unit = o.dpi / 25.4;
        s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(std::ceil(page.width_mm * unit)),
                                       static_cast<int>(std::ceil(page.height_mm * unit)));
      }
      check(s, out);
      cairo_t* cr = cairo_create(s);
      cairo_scale(cr, unit, unit);
      draw_page(cr, L, page, o, true);
      cairo_status_t st = cairo_status(cr);
      cairo_destroy(cr);
      if (st == CAIRO_STATUS_SUCCESS && format == RenderOptions::Format::Png)
        st = cairo_surface_write_to_png(s, tmp.c_str());
      cairo_surface_finish(s);
      if (st == CAIRO_STATUS_SUCCESS) st = cairo_surface_status(s);
      cairo_surface_destroy(s);
      if (st != CAIRO_STATUS_SUCCESS) throw OutputError(out, std::string("cairo: ") + cairo_status_to_string(st));
    });
    written.push_back(out);
  }
  return written;
}

}  // namespace foldkit
