#include "foldkit/render/texture_surface.hpp"

#include <cmath>
#include <cstring>

namespace foldkit {

TextureSurfaces::~TextureSurfaces() {
  for (auto& [t, s] : surfaces_) cairo_surface_destroy(s);
}

cairo_surface_t* TextureSurfaces::surface(const Texture& t) {
  if (auto it = surfaces_.find(&t); it != surfaces_.end()) return it->second;
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, t.width, t.height);
  if (cairo_surface_status(s) == CAIRO_STATUS_SUCCESS) {
    cairo_surface_flush(s);
    unsigned char* data = cairo_image_surface_get_data(s);
    const int stride = cairo_image_surface_get_stride(s);
    for (int y = 0; y < t.height; ++y) {
      auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::size_t>(y) * stride);
      for (int x = 0; x < t.width; ++x) {
        const std::uint8_t* p = &t.rgba[(static_cast<std::size_t>(y) * t.width + x) * 4];
        const unsigned a = p[3];
        auto pre = [a](unsigned c) { return (c * a + 127) / 255; };
        row[x] = (a << 24) | (pre(p[0]) << 16) | (pre(p[1]) << 8) | pre(p[2]);
      }
    }
    cairo_surface_mark_dirty(s);
    // PDF: one image object per texture, and the model's JPEG itself when nothing was baked in.
    const std::string id = "foldkit-texture-" + std::to_string(reinterpret_cast<std::uintptr_t>(&t));
    auto* idcopy = static_cast<unsigned char*>(std::malloc(id.size()));
    std::memcpy(idcopy, id.data(), id.size());
    cairo_surface_set_mime_data(s, CAIRO_MIME_TYPE_UNIQUE_ID, idcopy, id.size(), std::free, idcopy);
    const bool white = t.factor.r == 1 && t.factor.g == 1 && t.factor.b == 1 && t.factor.a == 1;
    if (white && t.mime == "image/jpeg" && !t.encoded.empty())
      cairo_surface_set_mime_data(s, CAIRO_MIME_TYPE_JPEG, reinterpret_cast<const unsigned char*>(t.encoded.data()),
                                  t.encoded.size(), nullptr, nullptr);
  }
  surfaces_[&t] = s;
  return s;
}

std::optional<cairo_matrix_t> page_to_texels(const std::array<Vec2, 3>& p, const FaceUv& uv, int w, int h) {
  const Vec2 t0{uv[0].x * w, uv[0].y * h}, t1{uv[1].x * w, uv[1].y * h}, t2{uv[2].x * w, uv[2].y * h};
  // Texel -> page is M with M(t_k) = p_k; Cairo wants its inverse, built from page -> texel.
  const Vec2 e1 = p[1] - p[0], e2 = p[2] - p[0];
  const double det = cross(e1, e2);
  const Vec2 f1 = t1 - t0, f2 = t2 - t0;
  const double tdet = cross(f1, f2);
  if (!(std::abs(det) > 1e-12) || !(std::abs(tdet) > 1e-12)) return std::nullopt;
  // A = [f1 f2] * [e1 e2]^-1
  const double i00 = e2.y / det, i01 = -e2.x / det, i10 = -e1.y / det, i11 = e1.x / det;
  cairo_matrix_t m;
  m.xx = f1.x * i00 + f2.x * i10;
  m.xy = f1.x * i01 + f2.x * i11;
  m.yx = f1.y * i00 + f2.y * i10;
  m.yy = f1.y * i01 + f2.y * i11;
  m.x0 = t0.x - (m.xx * p[0].x + m.xy * p[0].y);
  m.y0 = t0.y - (m.yx * p[0].x + m.yy * p[0].y);
  for (double v : {m.xx, m.xy, m.yx, m.yy, m.x0, m.y0})
    if (!std::isfinite(v)) return std::nullopt;
  return m;
}

namespace {
cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}
}  // namespace

std::string texture_image_file(const Texture& t, std::string& mime) {
  const bool white = t.factor.r == 1 && t.factor.g == 1 && t.factor.b == 1 && t.factor.a == 1;
  if (white && !t.encoded.empty() && (t.mime == "image/png" || t.mime == "image/jpeg")) {
    mime = t.mime;
    return t.encoded;
  }
  TextureSurfaces one;
  std::string out;
  cairo_surface_write_to_png_stream(one.surface(t), &append_bytes, &out);
  mime = "image/png";
  return out;
}

}  // namespace foldkit
