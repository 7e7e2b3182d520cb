// The canvas for SVG pages: collects the drawing in three groups, `print`, `score` and `cut`
// (Inkscape layers, also plain <g id="..."> for Cricut Design Space and Silhouette Studio),
// with every coordinate in page millimetres and no transform anywhere: text is turned into
// glyph outlines (Cairo) at its final position. document() returns the whole file.
#pragma once

#include <cairo.h>

#include <map>
#include <string>

#include "foldkit/render/canvas.hpp"

namespace foldkit {

class SvgCanvas : public Canvas {
 public:
  SvgCanvas(double width_mm, double height_mm, std::string font, std::string title);
  ~SvgCanvas() override;
  SvgCanvas(const SvgCanvas&) = delete;
  SvgCanvas& operator=(const SvgCanvas&) = delete;

  void fill_polygon(CanvasLayer layer, const std::vector<Vec2>& pts, Rgb color, const CanvasTags& tags = {}) override;
  // The print layer's one exception to "no transform": the texture is an <image> in <defs>
  // (once per page), and each face a path in page mm filled with a <pattern> whose
  // patternTransform maps texels onto the face. Cut and score paths never carry a transform.
  bool fill_textured_triangle(CanvasLayer layer, const std::array<Vec2, 3>& pts, const Texture& texture,
                              const FaceUv& uv, const CanvasTags& tags = {}) override;
  void stroke_polyline(CanvasLayer layer, const std::vector<Vec2>& pts, bool closed, const StrokeStyle& style,
                       const CanvasTags& tags = {}) override;
  void text(CanvasLayer layer, const std::string& text, Vec2 anchor, double angle_deg, double size_mm, Rgb color,
            bool centered, bool underline, const CanvasTags& tags = {}) override;

  std::string document() const;

 private:
  std::string& layer(CanvasLayer l);
  double width_, height_;
  std::string font_, title_;
  std::string print_, score_, cut_;
  std::string defs_;                              // embedded images and texture patterns
  std::map<const Texture*, std::string> images_;  // texture -> id of its <image> in defs_
  int patterns_ = 0;
  cairo_surface_t* scratch_surface_;  // glyph outlines are made on a 1x1 image surface
  cairo_t* scratch_;
};

// SVG number: fixed to 1e-4 mm, trailing zeros dropped ("210", "12.5").
std::string svg_number(double v);

}  // namespace foldkit
