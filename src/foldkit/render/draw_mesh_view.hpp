// A model seen from a fixed oblique direction, flat-shaded with its face colours, drawn with
// Cairo by the painter's algorithm (faces sorted by depth): the before/after picture of
// `foldkit simplify --preview` (input beside the folded mesh at one scale).
#pragma once

#include <cairo.h>

#include <string>
#include <vector>

#include "foldkit/mesh/triangle_mesh.hpp"

namespace foldkit {

struct MeshViewOptions {
  bool edges = true;  // outline every face (meshes of a few hundred faces: the paper faces)
  double edge_width = 0.6;
};

// Draws each mesh in its cell of a row (x0 + i * cell_w, y0, cell_w, cell_h), all at the scale
// that fits the largest; `captions` (may be shorter) go under the cells.
void draw_mesh_views(cairo_t* cr, const std::vector<const TriangleMesh*>& meshes,
                     const std::vector<std::string>& captions, double x0, double y0, double cell_w, double cell_h,
                     const std::vector<MeshViewOptions>& options);

// The same row written as a PNG of `width` x `height` pixels on white; throws OutputError.
void write_mesh_views_png(const std::string& path, const std::vector<const TriangleMesh*>& meshes,
                          const std::vector<std::string>& captions, const std::vector<MeshViewOptions>& options,
                          int width = 1600, int height = 800);

}  // namespace foldkit
