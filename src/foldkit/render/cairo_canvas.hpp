// The canvas for PDF and PNG pages: draws straight into a Cairo context whose user unit is one
// page millimetre. Layers only order the drawing; Cairo keeps no groups.
#pragma once

#include <cairo.h>

#include <string>

#include "foldkit/render/canvas.hpp"
#include "foldkit/render/texture_surface.hpp"

namespace foldkit {

class CairoCanvas : public Canvas {
 public:
  // `textures`: image surfaces shared across pages (one PDF image per texture); null: own cache.
  CairoCanvas(cairo_t* cr, std::string font, TextureSurfaces* textures = nullptr)
      : cr_(cr), font_(std::move(font)), textures_(textures ? textures : &own_textures_) {}
  void fill_polygon(CanvasLayer layer, const std::vector<Vec2>& pts, Rgb color, const CanvasTags& tags = {}) override;
  bool fill_textured_triangle(CanvasLayer layer, const std::array<Vec2, 3>& pts, const Texture& texture,
                              const FaceUv& uv, const CanvasTags& tags = {}) override;
  void stroke_polyline(CanvasLayer layer, const std::vector<Vec2>& pts, bool closed, const StrokeStyle& style,
                       const CanvasTags& tags = {}) override;
  void text(CanvasLayer layer, const std::string& text, Vec2 anchor, double angle_deg, double size_mm, Rgb color,
            bool centered, bool underline, const CanvasTags& tags = {}) override;

 private:
  cairo_t* cr_;
  std::string font_;
  TextureSurfaces own_textures_;
  TextureSurfaces* textures_;
};

// Appends the outline of `text` (as cairo_text_path would draw it, laid out as Canvas::text
// says) to the current path of `cr`, in the user space current when this is called.
// Returns the advance width (mm) of the text.
double append_text_path(cairo_t* cr, const std::string& font, const std::string& text, Vec2 anchor, double angle_deg,
                        double size_mm, bool centered);

// Cap height of DejaVu capitals and digits, in ems.
constexpr double kCanvasCapHeightEm = 0.73;

}  // namespace foldkit
