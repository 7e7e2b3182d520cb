#include "foldkit/mesh/texture.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace foldkit {

namespace {

const std::array<float, 256>& srgb_table() {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (int i = 0; i < 256; ++i) t[i] = static_cast<float>(srgb_to_linear(i / 255.0));
    return t;
  }();
  return table;
}

double linear_to_srgb_value(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
}

// Pixel index along one axis of length n for coordinate t (in pixels), wrap applied.
int wrap_index(double t, int n, Texture::Wrap wrap) {
  if (!std::isfinite(t)) return 0;
  long long i = static_cast<long long>(std::floor(t));
  switch (wrap) {
    case Texture::Wrap::ClampToEdge: return static_cast<int>(std::clamp<long long>(i, 0, n - 1));
    case Texture::Wrap::MirroredRepeat: {
      const long long period = 2LL * n;
      long long m = ((i % period) + period) % period;
      return static_cast<int>(m < n ? m : period - 1 - m);
    }
    case Texture::Wrap::Repeat:
    default: return static_cast<int>(((i % n) + n) % n);
  }
}

}  // namespace

double srgb_to_linear(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

Color multiply(Color a, Color b) { return {a.r * b.r, a.g * b.g, a.b * b.b, a.a * b.a}; }

std::shared_ptr<Texture> make_texture(DecodedImage image, Color factor, Texture::Wrap wrap, std::string encoded) {
  auto t = std::make_shared<Texture>();
  t->width = image.width;
  t->height = image.height;
  t->mime = image.mime;
  t->wrap = wrap;
  t->factor = factor;
  t->encoded = std::move(encoded);
  t->rgba = std::move(image.rgba);
  const bool white = factor.r == 1 && factor.g == 1 && factor.b == 1 && factor.a == 1;
  if (!white) {
    const auto& lin = srgb_table();
    const float f[3] = {factor.r, factor.g, factor.b};
    for (std::size_t i = 0; i + 3 < t->rgba.size(); i += 4) {
      for (int k = 0; k < 3; ++k)
        t->rgba[i + k] = static_cast<std::uint8_t>(std::lround(255 * linear_to_srgb_value(lin[t->rgba[i + k]] * f[k])));
      t->rgba[i + 3] = static_cast<std::uint8_t>(std::lround(std::clamp(t->rgba[i + 3] * factor.a, 0.0f, 255.0f)));
    }
  }
  return t;
}

Color sample_texture(const Texture& t, Vec2 uv) {
  if (t.width <= 0 || t.height <= 0) return Color{};
  const int x = wrap_index(uv.x * t.width, t.width, t.wrap);
  const int y = wrap_index(uv.y * t.height, t.height, t.wrap);
  const std::uint8_t* p = &t.rgba[(static_cast<std::size_t>(y) * t.width + x) * 4];
  const auto& lin = srgb_table();
  return Color{lin[p[0]], lin[p[1]], lin[p[2]], p[3] / 255.0f};
}

Color average_texture_color(const Texture& t, const FaceUv& uv) {
  constexpr int kSteps = 12;  // 91 samples spread over the triangle
  double s[4] = {0, 0, 0, 0};
  int n = 0;
  for (int i = 0; i <= kSteps; ++i)
    for (int j = 0; i + j <= kSteps; ++j) {
      // Barycentric points pulled slightly inwards so edge samples stay on this face's texels.
      const double a = (i + 1.0 / 3) / (kSteps + 1), b = (j + 1.0 / 3) / (kSteps + 1), c = 1 - a - b;
      const Vec2 p = a * uv[0] + b * uv[1] + c * uv[2];
      const Color k = sample_texture(t, p);
      s[0] += k.r, s[1] += k.g, s[2] += k.b, s[3] += k.a;
      ++n;
    }
  return Color{float(s[0] / n), float(s[1] / n), float(s[2] / n), float(s[3] / n)};
}

}  // namespace foldkit
