#include "foldkit/render/draw_mesh_view.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

#include "foldkit/error.hpp"
#include "foldkit/io/atomic_file.hpp"

namespace foldkit {

namespace {

struct ViewAxes {
  Vec3 d, right, up;
};

ViewAxes view_axes() {
  ViewAxes v;
  v.d = normalized(Vec3{0.5, 0.6, 0.62});  // the storyboard's direction
  v.right = normalized(cross(Vec3{0, 1, 0}, v.d));
  v.up = cross(v.d, v.right);
  return v;
}

struct Extent {
  double minx = 1e300, maxx = -1e300, miny = 1e300, maxy = -1e300;
};

Extent extent(const ViewAxes& v, const TriangleMesh& m) {
  Extent e;
  for (const Face& f : m.faces)
    for (int i : f) {
      const Vec3& p = m.vertices[i];
      e.minx = std::min(e.minx, dot(p, v.right)), e.maxx = std::max(e.maxx, dot(p, v.right));
      e.miny = std::min(e.miny, dot(p, v.up)), e.maxy = std::max(e.maxy, dot(p, v.up));
    }
  return e;
}

cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

void draw_mesh_views(cairo_t* cr, const std::vector<const TriangleMesh*>& meshes,
                     const std::vector<std::string>& captions, double x0, double y0, double cell_w, double cell_h,
                     const std::vector<MeshViewOptions>& options) {
  const ViewAxes v = view_axes();
  const double caption_h = captions.empty() ? 0 : 28;
  double span = 1e-9;
  for (const TriangleMesh* m : meshes) {
    const Extent e = extent(v, *m);
    if (e.maxx >= e.minx) span = std::max({span, (e.maxx - e.minx) / cell_w, (e.maxy - e.miny) / (cell_h - caption_h)});
  }
  const double s = 0.9 / span;
  const Vec3 light = normalized(Vec3{0.3, 0.8, 0.5});
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    const TriangleMesh& m = *meshes[i];
    const MeshViewOptions o = i < options.size() ? options[i] : MeshViewOptions{};
    const Extent e = extent(v, m);
    const double cx = x0 + (i + 0.5) * cell_w, cy = y0 + (cell_h - caption_h) / 2;
    const double mx = (e.minx + e.maxx) / 2, my = (e.miny + e.maxy) / 2;
    // Faces turned away first, then those facing the viewer, each far (small p.d) to near: on
    // a closed mesh a back face is always hidden, and depth sorting by centroid alone lets a
    // large back triangle win over a smaller front one.
    std::vector<std::tuple<bool, double, int>> order;
    order.reserve(m.faces.size());
    for (int f = 0; f < m.num_faces(); ++f) {
      const Face& t = m.faces[f];
      const Vec3 a = m.vertices[t[0]], b = m.vertices[t[1]], c = m.vertices[t[2]];
      order.push_back({dot(cross(b - a, c - a), v.d) > 0, dot(a + b + c, v.d), f});
    }
    std::sort(order.begin(), order.end());
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_width(cr, o.edge_width);
    const bool colours = m.face_colors.size() == m.faces.size();
    for (const auto& [facing, depth, f] : order) {
      const Face& t = m.faces[f];
      const Vec3 a = m.vertices[t[0]], b = m.vertices[t[1]], c = m.vertices[t[2]];
      Vec3 n = cross(b - a, c - a);
      if (!(norm(n) > 0)) continue;
      n = normalized(n);
      const double shade = 0.35 + 0.65 * std::abs(dot(n, light));
      for (int k = 0; k < 3; ++k) {
        const Vec3& p = m.vertices[t[k]];
        const double px = cx + (dot(p, v.right) - mx) * s, py = cy - (dot(p, v.up) - my) * s;
        if (k == 0) cairo_move_to(cr, px, py);
        else cairo_line_to(cr, px, py);
      }
      cairo_close_path(cr);
      Color col = colours ? m.face_colors[f] : Color{0.95f, 0.82f, 0.62f, 1};
      if (dot(n, v.d) <= 0) col = Color{0.6f, 0.6f, 0.7f, 1};  // an inside seen through a hole
      cairo_set_source_rgb(cr, col.r * shade, col.g * shade, col.b * shade);
      if (o.edges) {
        cairo_fill_preserve(cr);
        cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
        cairo_stroke(cr);
      } else {
        cairo_fill_preserve(cr);
        cairo_set_line_width(cr, 0.5);  // closes the hairline gaps between filled faces
        cairo_stroke(cr);
        cairo_set_line_width(cr, o.edge_width);
      }
    }
    if (i < captions.size()) {
      cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
      cairo_set_font_size(cr, 18);
      cairo_text_extents_t te;
      cairo_text_extents(cr, captions[i].c_str(), &te);
      cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
      cairo_move_to(cr, x0 + (i + 0.5) * cell_w - te.width / 2 - te.x_bearing, y0 + cell_h - 8);
      cairo_show_text(cr, captions[i].c_str());
    }
  }
}

void write_mesh_views_png(const std::string& path, const std::vector<const TriangleMesh*>& meshes,
                          const std::vector<std::string>& captions, const std::vector<MeshViewOptions>& options,
                          int width, int height) {
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  const double cell_w = meshes.empty() ? width : double(width) / meshes.size();
  draw_mesh_views(cr, meshes, captions, 0, 0, cell_w, height, options);
  cairo_destroy(cr);
  std::string bytes;
  const cairo_status_t st = cairo_surface_write_to_png_stream(surface, append_bytes, &bytes);
  cairo_surface_destroy(surface);
  if (st != CAIRO_STATUS_SUCCESS)
    throw OutputError(path, std::string("cannot encode PNG: ") + cairo_status_to_string(st));
  write_file_atomic(path, bytes);
}

}  // namespace foldkit
