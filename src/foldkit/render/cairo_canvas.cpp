#include "foldkit/render/cairo_canvas.hpp"

#include <algorithm>
#include <cmath>

namespace foldkit {

namespace {
void polyline(cairo_t* cr, const std::vector<Vec2>& pts, bool closed) {
  if (pts.empty()) return;
  cairo_move_to(cr, pts[0].x, pts[0].y);
  for (std::size_t i = 1; i < pts.size(); ++i) cairo_line_to(cr, pts[i].x, pts[i].y);
  if (closed) cairo_close_path(cr);
}
}  // namespace

double append_text_path(cairo_t* cr, const std::string& font, const std::string& text, Vec2 anchor, double angle_deg,
                        double size_mm, bool centered) {
  cairo_save(cr);
  cairo_select_font_face(cr, font.c_str(), CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_translate(cr, anchor.x, anchor.y);
  cairo_rotate(cr, angle_deg * M_PI / 180.0);
  cairo_set_font_size(cr, size_mm);
  cairo_text_extents_t ext;
  cairo_text_extents(cr, text.c_str(), &ext);
  if (centered) cairo_move_to(cr, -ext.x_advance / 2, kCanvasCapHeightEm * size_mm / 2);
  else cairo_move_to(cr, 0, 0);
  cairo_text_path(cr, text.c_str());
  // The path stays in device space across the restore, so it reads back in the caller's space.
  cairo_restore(cr);
  return ext.x_advance;
}

void CairoCanvas::fill_polygon(CanvasLayer, const std::vector<Vec2>& pts, Rgb c, const CanvasTags&) {
  polyline(cr_, pts, true);
  cairo_set_source_rgb(cr_, c.r, c.g, c.b);
  cairo_fill(cr_);
}

bool CairoCanvas::fill_textured_triangle(CanvasLayer, const std::array<Vec2, 3>& pts, const Texture& texture,
                                         const FaceUv& uv, const CanvasTags&) {
  const auto m = page_to_texels(pts, uv, texture.width, texture.height);
  cairo_surface_t* surface = textures_->surface(texture);
  if (!m || cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS) return false;
  cairo_pattern_t* pattern = cairo_pattern_create_for_surface(surface);
  cairo_pattern_set_matrix(pattern, &*m);
  cairo_pattern_set_extend(pattern, texture.wrap == Texture::Wrap::ClampToEdge      ? CAIRO_EXTEND_PAD
                                    : texture.wrap == Texture::Wrap::MirroredRepeat ? CAIRO_EXTEND_REFLECT
                                                                                    : CAIRO_EXTEND_REPEAT);
  cairo_pattern_set_filter(pattern, CAIRO_FILTER_GOOD);
  polyline(cr_, {pts.begin(), pts.end()}, true);
  cairo_set_source(cr_, pattern);
  cairo_fill(cr_);
  cairo_pattern_destroy(pattern);
  return true;
}

void CairoCanvas::stroke_polyline(CanvasLayer, const std::vector<Vec2>& pts, bool closed, const StrokeStyle& s,
                                  const CanvasTags&) {
  polyline(cr_, pts, closed);
  cairo_set_source_rgb(cr_, s.color.r, s.color.g, s.color.b);
  cairo_set_line_width(cr_, s.width_mm);
  cairo_set_line_join(cr_, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr_, CAIRO_LINE_CAP_BUTT);
  cairo_set_dash(cr_, s.dash_mm.empty() ? nullptr : s.dash_mm.data(), static_cast<int>(s.dash_mm.size()), 0);
  cairo_stroke(cr_);
  cairo_set_dash(cr_, nullptr, 0, 0);
}

void CairoCanvas::text(CanvasLayer, const std::string& text, Vec2 anchor, double angle_deg, double size, Rgb c,
                       bool centered, bool underline, const CanvasTags&) {
  // Glyphs through cairo_show_text, so PDFs keep real (searchable, subset-embedded) text.
  cairo_save(cr_);
  cairo_select_font_face(cr_, font_.c_str(), CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_translate(cr_, anchor.x, anchor.y);
  cairo_rotate(cr_, angle_deg * M_PI / 180.0);
  cairo_set_font_size(cr_, size);
  cairo_text_extents_t ext;
  cairo_text_extents(cr_, text.c_str(), &ext);
  const double x0 = centered ? -ext.x_advance / 2 : 0, y0 = centered ? kCanvasCapHeightEm * size / 2 : 0;
  cairo_set_source_rgb(cr_, c.r, c.g, c.b);
  cairo_move_to(cr_, x0, y0);
  cairo_show_text(cr_, text.c_str());
  if (underline) {
    cairo_set_line_width(cr_, std::max(0.06, 0.07 * size));
    cairo_move_to(cr_, x0, y0 + 0.15 * size);
    cairo_line_to(cr_, x0 + ext.x_advance, y0 + 0.15 * size);
    cairo_stroke(cr_);
  }
  cairo_restore(cr_);
}

}  // namespace foldkit
