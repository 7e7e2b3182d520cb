#include "foldkit/render/render_layout.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <utility>

#include "foldkit/error.hpp"
#include "foldkit/io/atomic_file.hpp"
#include "foldkit/render/cairo_canvas.hpp"
#include "foldkit/render/draw_layout_page.hpp"
#include "foldkit/render/draw_storyboard.hpp"
#include "foldkit/render/svg_canvas.hpp"

namespace foldkit {

namespace {

constexpr double kPtPerMm = 72.0 / 25.4;

void draw_page(cairo_t* cr, const LayoutResult& L, const LayoutPage& page, const RenderOptions& o,
               bool paint_background, TextureSurfaces* textures) {
  if (paint_background) {
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
  }
  CairoCanvas canvas(cr, o.font, textures);
  draw_layout_page(canvas, L, page, {o.color_faces, o.textures, o.legend});
}

// The instructions page (A4 portrait, in PDF points): storyboard, glue order, legend.
void draw_instructions(cairo_t* cr, const LayoutResult& L, const RenderOptions& o) {
  StoryboardOptions so;
  so.font = o.font;
  so.steps = std::clamp(o.storyboard_steps, 2, 12);
  so.reserved_bottom_pt = 55 * kPtPerMm;
  const std::string name = L.model.empty() ? std::string("model") : L.model;
  double y = draw_storyboard(
      cr, *o.instructions, name + ": how it folds",
      "Cut out the " + std::to_string(L.pieces.size()) +
          " piece(s) and crease every fold line first (mountain "
          "and valley as printed), then fold all creases together a little at a time, as in the steps above "
          "(t = 0 flat, t = 1 closed). Glue the seams in the order below; both edges of a seam carry its label.",
      so);
  // Say so when the net's linear folding is known to collide: the storyboard then shows faces
  // passing through each other, and folding goes step by step instead.
  const auto linear = o.instructions->verdicts.find("linear");
  if (linear != o.instructions->verdicts.end() && linear->second.status == PathVerdict::Status::Collides) {
    char note[200];
    std::snprintf(note, sizeof note,
                  "Note: folding all creases together collides (faces %d and %d at t = %.2f): fold it step "
                  "by step, closing the seams in order.",
                  linear->second.face_a, linear->second.face_b, linear->second.time);
    y = draw_paragraph(cr, o.font, 15 * kPtPerMm, y + 4, 10, note, 180 * kPtPerMm, true);
  }
  std::string order;
  for (const Seam& s : L.seams) {
    if (!order.empty()) order += ",  ";
    order += std::to_string(s.order);
    if (s.label != std::to_string(s.order)) order += " " + s.label;
    if (s.tab < 0) order += " (no tab)";
  }
  y = draw_paragraph(cr, o.font, 15 * kPtPerMm, y + 8, 11, "Glue order", 180 * kPtPerMm, true);
  y = draw_paragraph(cr, o.font, 15 * kPtPerMm, y + 2, 8, order, 180 * kPtPerMm);
  cairo_save(cr);
  cairo_scale(cr, kPtPerMm, kPtPerMm);
  CairoCanvas canvas(cr, o.font);
  draw_legend(canvas, 15, y / kPtPerMm + 6);
  cairo_restore(cr);
}

// Where --instructions goes for one-file-per-page formats: OUT-instructions.png / .svg.
std::string instructions_path(const std::string& path) {
  const std::filesystem::path p(path);
  return (p.parent_path() / (p.stem().string() + "-instructions" + p.extension().string())).string();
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
  return (p.parent_path() / (p.stem().string() + "-" + std::to_string(index + 1) + p.extension().string())).string();
}

namespace {
// Pixel size of a PNG page; refuses (UsageError) an image larger than options.max_png_pixels or
// Cairo's 32767 a side rather than exhausting memory (A4 at 2400 dpi would take 2.2 GB).
std::pair<int, int> png_pixels(double width_mm, double height_mm, const RenderOptions& o) {
  const double w = std::ceil(width_mm * o.dpi / 25.4), h = std::ceil(height_mm * o.dpi / 25.4);
  if (!(w <= 32767 && h <= 32767 && w * h <= o.max_png_pixels)) {
    char msg[256];
    std::snprintf(msg, sizeof msg,
                  "a %.0f x %.0f mm page at %.0f dpi would be %.0f x %.0f pixels, more than the limit of %.0f "
                  "pixels (32767 a side): lower the dpi",
                  width_mm, height_mm, o.dpi, w, h, o.max_png_pixels);
    throw UsageError(msg);
  }
  return {static_cast<int>(w), static_cast<int>(h)};
}

// All pages in one PDF, each at its own size, then the instructions page (A4) if asked for.
void write_pdf(const LayoutResult& L, const RenderOptions& o, const std::string& path) {
  produce_file_atomic(path, [&](const std::string& tmp) {
    const LayoutPage& first = L.pages.front();
    cairo_surface_t* s = cairo_pdf_surface_create(tmp.c_str(), first.width_mm * kPtPerMm, first.height_mm * kPtPerMm);
    check(s, path);
    cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_TITLE, (L.model + " net").c_str());
    cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATOR, "foldkit layout");
    cairo_t* cr = cairo_create(s);
    TextureSurfaces textures;  // shared by all pages: each texture is one PDF image
    for (const LayoutPage& page : L.pages) {
      cairo_pdf_surface_set_size(s, page.width_mm * kPtPerMm, page.height_mm * kPtPerMm);
      cairo_save(cr);
      cairo_scale(cr, kPtPerMm, kPtPerMm);
      draw_page(cr, L, page, o, false, &textures);
      cairo_restore(cr);
      cairo_show_page(cr);
    }
    if (o.instructions) {
      cairo_pdf_surface_set_size(s, kA4WidthPt, kA4HeightPt);
      draw_instructions(cr, L, o);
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
}

// One page as a PNG at o.dpi on a white background.
void write_png_page(const LayoutResult& L, const LayoutPage& page, const RenderOptions& o, const std::string& out) {
  produce_file_atomic(out, [&](const std::string& tmp) {
    if (!(o.dpi > 0 && o.dpi <= 2400)) throw UsageError("dpi must be in (0, 2400]");
    const double unit = o.dpi / 25.4;  // device units per mm
    const auto [w, h] = png_pixels(page.width_mm, page.height_mm, o);
    cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
    check(s, out);
    cairo_t* cr = cairo_create(s);
    cairo_scale(cr, unit, unit);
    draw_page(cr, L, page, o, true, nullptr);
    cairo_status_t st = cairo_status(cr);
    cairo_destroy(cr);
    if (st == CAIRO_STATUS_SUCCESS) st = cairo_surface_write_to_png(s, tmp.c_str());
    cairo_surface_finish(s);
    if (st == CAIRO_STATUS_SUCCESS) st = cairo_surface_status(s);
    cairo_surface_destroy(s);
    if (st != CAIRO_STATUS_SUCCESS) throw OutputError(out, std::string("cairo: ") + cairo_status_to_string(st));
  });
}

// The instructions page (A4) as a file of its own, SVG (through Cairo) or PNG.
void write_instructions_file(const LayoutResult& L, const RenderOptions& o, bool svg, const std::string& out) {
  produce_file_atomic(out, [&](const std::string& tmp) {
    const double unit = svg ? 1.0 : o.dpi / 72.0;  // device units per PDF point
    cairo_surface_t* s = svg ? cairo_svg_surface_create(tmp.c_str(), kA4WidthPt, kA4HeightPt)
                             : cairo_image_surface_create(CAIRO_FORMAT_RGB24, png_pixels(210, 297, o).first,
                                                          png_pixels(210, 297, o).second);
    check(s, out);
    cairo_t* cr = cairo_create(s);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_scale(cr, unit, unit);
    draw_instructions(cr, L, o);
    cairo_status_t st = cairo_status(cr);
    cairo_destroy(cr);
    if (st == CAIRO_STATUS_SUCCESS && !svg) st = cairo_surface_write_to_png(s, tmp.c_str());
    cairo_surface_finish(s);
    if (st == CAIRO_STATUS_SUCCESS) st = cairo_surface_status(s);
    cairo_surface_destroy(s);
    if (st != CAIRO_STATUS_SUCCESS) throw OutputError(out, std::string("cairo: ") + cairo_status_to_string(st));
  });
}

}  // namespace

std::vector<std::string> render_layout(const LayoutResult& L, const RenderOptions& o, const std::string& path) {
  const auto format = format_of(o, path);
  if (L.pages.empty()) throw UsageError("the layout has no pages");
  if (format == RenderOptions::Format::Pdf) {
    write_pdf(L, o, path);
    return {path};
  }
  std::vector<std::string> written;
  for (const LayoutPage& page : L.pages) {
    const std::string out = page_file_path(path, page.index);
    if (format == RenderOptions::Format::Svg) {
      // Written by hand rather than by Cairo's SVG surface: named cut/score/print groups and
      // no transforms, as Cricut Design Space and Silhouette Studio import them.
      SvgCanvas canvas(page.width_mm, page.height_mm, o.font, page.title);
      draw_layout_page(canvas, L, page, {o.color_faces, o.textures, o.legend});
      write_file_atomic(out, canvas.document());
    } else {
      write_png_page(L, page, o, out);
    }
    written.push_back(out);
  }
  if (o.instructions) {
    const std::string out = instructions_path(path);
    write_instructions_file(L, o, format == RenderOptions::Format::Svg, out);
    written.push_back(out);
  }
  return written;
}

}  // namespace foldkit
