// What a layout page is drawn on: filled polygons, stroked polylines and text, each on one of
// the three layers a cutting-machine program tells apart (print, score, cut). The Cairo canvas
// draws for PDF and PNG; the SVG canvas writes one group per layer with every coordinate in
// page millimetres, so the same page drawing serves both.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "foldkit/geometry/vec.hpp"
#include "foldkit/mesh/triangle_mesh.hpp"

namespace foldkit {

struct Rgb {
  double r = 0, g = 0, b = 0;
};

enum class CanvasLayer { Print, Score, Cut };

// Extra facts about a drawn thing (`data-*` attributes in the SVG: the seam, face, edge, piece
// or label text it stands for), so readers can check the drawing against the layout.
using CanvasTags = std::vector<std::pair<std::string, std::string>>;

struct StrokeStyle {
  Rgb color;
  double width_mm = 0.25;
  std::vector<double> dash_mm;  // empty: solid
};

class Canvas {
 public:
  virtual ~Canvas() = default;
  virtual void fill_polygon(CanvasLayer layer, const std::vector<Vec2>& pts, Rgb color,
                            const CanvasTags& tags = {}) = 0;
  // A triangle painted with `texture`, mapped affinely so that corner k shows texture
  // coordinate uv[k] (the texture's wrap mode outside 0..1). Returns false, drawing nothing,
  // when the mapping is degenerate.
  virtual bool fill_textured_triangle(CanvasLayer layer, const std::array<Vec2, 3>& pts, const Texture& texture,
                                      const FaceUv& uv, const CanvasTags& tags = {}) = 0;
  virtual void stroke_polyline(CanvasLayer layer, const std::vector<Vec2>& pts, bool closed, const StrokeStyle& style,
                               const CanvasTags& tags = {}) = 0;
  // Text whose cap-height centre is at `center` (align_center) or whose baseline starts at
  // `center` (left aligned), reading along angle_deg (from +x towards +y), `size_mm` em.
  virtual void text(CanvasLayer layer, const std::string& text, Vec2 anchor, double angle_deg, double size_mm,
                    Rgb color, bool centered, bool underline, const CanvasTags& tags = {}) = 0;
};

}  // namespace foldkit
