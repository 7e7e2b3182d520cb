#include "render_preview.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "foldkit/error.hpp"
#include "foldkit/io/atomic_file.hpp"

namespace foldkit::examples {

namespace {

constexpr int kPanel = 300;  // pixels per view
constexpr int kLabel = 28;

// Draws one orthographic view: `right` and `up` span the image plane, `toward` points to the
// viewer. Faces turned away are culled; the rest are painted back to front.
void draw_view(cairo_t* cr, const TriangleMesh& mesh, Vec3 right, Vec3 up, Vec3 toward, double x0, double y0,
               double scale, Vec3 centre) {
  const Vec3 light = normalized(Vec3{-0.4, 0.6, 0.7});
  const Vec3 light_view = normalized(light.x * right + light.y * up + light.z * toward);
  std::vector<int> order(mesh.faces.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<double> depth(mesh.faces.size());
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto& t = mesh.faces[f];
    depth[f] = dot(mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]], toward);
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return depth[a] < depth[b]; });
  cairo_set_line_width(cr, 0.6);
  for (int f : order) {
    const auto& t = mesh.faces[f];
    const Vec3 a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], c = mesh.vertices[t[2]];
    const Vec3 n = normalized(cross(b - a, c - a));
    if (dot(n, toward) <= 0) continue;
    const double shade = 0.25 + 0.75 * std::max(0.0, dot(n, light_view));
    for (int k = 0; k < 3; ++k) {
      const Vec3 p = mesh.vertices[t[k]] - centre;
      const double px = x0 + kPanel / 2.0 + scale * dot(p, right);
      const double py = y0 + kPanel / 2.0 - scale * dot(p, up);
      if (k == 0) cairo_move_to(cr, px, py);
      else cairo_line_to(cr, px, py);
    }
    cairo_close_path(cr);
    cairo_set_source_rgb(cr, 0.85 * shade, 0.45 * shade, 0.40 * shade);
    cairo_fill_preserve(cr);
    cairo_set_source_rgba(cr, 0.1, 0.05, 0.05, 0.6);
    cairo_stroke(cr);
  }
}

}  // namespace

void render_preview(const std::vector<NamedMesh>& meshes, const std::string& png_path) {
  const int columns = 3;  // each cell holds a front and a side view
  const int rows = static_cast<int>((meshes.size() + columns - 1) / columns);
  const int width = columns * 2 * kPanel, height = rows * (kPanel + kLabel);
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  // One scale for the whole sheet so relative sizes are visible.
  double extent = 1;
  for (const auto& m : meshes) {
    Vec3 lo = m.mesh.vertices[0], hi = lo;
    for (const Vec3& p : m.mesh.vertices) {
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    extent = std::max({extent, hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  }
  const double scale = 0.85 * kPanel / extent;
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    const TriangleMesh& mesh = meshes[i].mesh;
    Vec3 lo = mesh.vertices[0], hi = lo;
    for (const Vec3& p : mesh.vertices) {
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    const Vec3 centre = 0.5 * (lo + hi);
    const double x0 = static_cast<double>(i % columns) * 2 * kPanel;
    const double y0 = static_cast<double>(i / columns) * (kPanel + kLabel);
    draw_view(cr, mesh, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, x0, y0 + kLabel, scale, centre);
    draw_view(cr, mesh, {0, 0, -1}, {0, 1, 0}, {1, 0, 0}, x0 + kPanel, y0 + kLabel, scale, centre);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
    cairo_set_font_size(cr, 16);
    cairo_move_to(cr, x0 + 8, y0 + 20);
    const std::string label =
        meshes[i].name + "  " + std::to_string(mesh.num_faces()) + " faces  (front | from the viewer's right)";
    cairo_show_text(cr, label.c_str());
  }
  cairo_destroy(cr);
  cairo_surface_flush(surface);
  produce_file_atomic(png_path, [&](const std::string& temp) {
    if (cairo_surface_write_to_png(surface, temp.c_str()) != CAIRO_STATUS_SUCCESS)
      throw OutputError(png_path, "cannot write PNG");
  });
  cairo_surface_destroy(surface);
}

}  // namespace foldkit::examples
