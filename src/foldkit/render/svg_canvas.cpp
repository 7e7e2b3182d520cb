#include "foldkit/render/svg_canvas.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "foldkit/render/cairo_canvas.hpp"
#include "foldkit/render/texture_surface.hpp"

namespace foldkit {

std::string svg_number(double v) {
  if (std::abs(v) < 5e-5) v = 0;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s;
}

namespace {

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string hex(Rgb c) {
  auto b = [](double v) { return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255)); };
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", b(c.r), b(c.g), b(c.b));
  return buf;
}

std::string attrs(const CanvasTags& tags) {
  std::string out;
  for (const auto& [k, v] : tags) out += " data-" + k + "=\"" + escape(v) + "\"";
  return out;
}

std::string polyline_data(const std::vector<Vec2>& pts, bool closed) {
  std::string d;
  for (std::size_t i = 0; i < pts.size(); ++i)
    d += (i == 0 ? "M" : " L") + svg_number(pts[i].x) + " " + svg_number(pts[i].y);
  if (closed && !pts.empty()) d += " Z";
  return d;
}

std::string base64(const std::string& in) {
  static const char k[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < in.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, in.size() - i);
    unsigned v = 0;
    for (std::size_t j = 0; j < 3; ++j) v = (v << 8) | (j < n ? static_cast<unsigned char>(in[i + j]) : 0u);
    for (std::size_t j = 0; j < 4; ++j) out += j <= n ? k[(v >> (18 - 6 * j)) & 63] : '=';
  }
  return out;
}

// Matrix entries need more digits than coordinates: they multiply texel counts in the hundreds.
std::string precise(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

}  // namespace

SvgCanvas::SvgCanvas(double width_mm, double height_mm, std::string font, std::string title)
    : width_(width_mm), height_(height_mm), font_(std::move(font)), title_(std::move(title)) {
  scratch_surface_ = cairo_image_surface_create(CAIRO_FORMAT_A8, 1, 1);
  scratch_ = cairo_create(scratch_surface_);
}

SvgCanvas::~SvgCanvas() {
  cairo_destroy(scratch_);
  cairo_surface_destroy(scratch_surface_);
}

std::string& SvgCanvas::layer(CanvasLayer l) {
  return l == CanvasLayer::Cut ? cut_ : l == CanvasLayer::Score ? score_ : print_;
}

void SvgCanvas::fill_polygon(CanvasLayer l, const std::vector<Vec2>& pts, Rgb c, const CanvasTags& tags) {
  if (pts.empty()) return;
  layer(l) +=
      "  <path d=\"" + polyline_data(pts, true) + "\" fill=\"" + hex(c) + "\" stroke=\"none\"" + attrs(tags) + "/>\n";
}

bool SvgCanvas::fill_textured_triangle(CanvasLayer l, const std::array<Vec2, 3>& pts, const Texture& texture,
                                       const FaceUv& uv, const CanvasTags& tags) {
  auto m = page_to_texels(pts, uv, texture.width, texture.height);
  if (!m || cairo_matrix_invert(&*m) != CAIRO_STATUS_SUCCESS) return false;
  auto it = images_.find(&texture);
  if (it == images_.end()) {
    std::string mime;
    const std::string file = texture_image_file(texture, mime);
    const std::string id = "texture" + std::to_string(images_.size());
    defs_ += "  <image id=\"" + id + "\" width=\"" + std::to_string(texture.width) + "\" height=\"" +
             std::to_string(texture.height) + "\" preserveAspectRatio=\"none\" xlink:href=\"data:" + mime + ";base64," +
             base64(file) + "\"/>\n";
    it = images_.emplace(&texture, id).first;
  }
  // SVG patterns only tile (repeat); clamp and mirrored wraps are drawn as repeat here.
  const std::string pid = "face-texture" + std::to_string(patterns_++);
  defs_ += "  <pattern id=\"" + pid + "\" patternUnits=\"userSpaceOnUse\" width=\"" + std::to_string(texture.width) +
           "\" height=\"" + std::to_string(texture.height) + "\" patternTransform=\"matrix(" + precise(m->xx) + " " +
           precise(m->yx) + " " + precise(m->xy) + " " + precise(m->yy) + " " + precise(m->x0) + " " + precise(m->y0) +
           ")\"><use xlink:href=\"#" + it->second + "\"/></pattern>\n";
  layer(l) += "  <path d=\"" + polyline_data({pts.begin(), pts.end()}, true) + "\" fill=\"url(#" + pid +
              ")\" stroke=\"none\"" + attrs(tags) + "/>\n";
  return true;
}

void SvgCanvas::stroke_polyline(CanvasLayer l, const std::vector<Vec2>& pts, bool closed, const StrokeStyle& s,
                                const CanvasTags& tags) {
  if (pts.empty()) return;
  std::string e = "  <path d=\"" + polyline_data(pts, closed) + "\" fill=\"none\" stroke=\"" + hex(s.color) +
                  "\" stroke-width=\"" + svg_number(s.width_mm) + "\" stroke-linejoin=\"round\"";
  if (!s.dash_mm.empty()) {
    e += " stroke-dasharray=\"";
    for (std::size_t i = 0; i < s.dash_mm.size(); ++i) {
      if (i) e += ' ';  // appended apart: GCC 12 warns falsely (-Wrestrict) on `" " + std::string`
      e += svg_number(s.dash_mm[i]);
    }
    e += "\"";
  }
  layer(l) += e + attrs(tags) + "/>\n";
}

void SvgCanvas::text(CanvasLayer l, const std::string& text, Vec2 anchor, double angle_deg, double size, Rgb c,
                     bool centered, bool underline, const CanvasTags& tags) {
  cairo_new_path(scratch_);
  const double advance = append_text_path(scratch_, font_, text, anchor, angle_deg, size, centered);
  if (underline) {
    // A thin bar under the text, as a filled quadrilateral in the text's direction.
    const double a = angle_deg * M_PI / 180.0;
    const Vec2 u{std::cos(a), std::sin(a)}, n{-u.y, u.x};  // n points down the page for angle 0
    const double x0 = centered ? -advance / 2 : 0, y0 = centered ? kCanvasCapHeightEm * size / 2 : 0;
    const double t = std::max(0.06, 0.07 * size), y = y0 + 0.15 * size;
    const Vec2 p0 = anchor + x0 * u + (y - t / 2) * n, p1 = p0 + advance * u;
    cairo_move_to(scratch_, p0.x, p0.y);
    cairo_line_to(scratch_, p1.x, p1.y);
    cairo_line_to(scratch_, p1.x + t * n.x, p1.y + t * n.y);
    cairo_line_to(scratch_, p0.x + t * n.x, p0.y + t * n.y);
    cairo_close_path(scratch_);
  }
  cairo_path_t* path = cairo_copy_path(scratch_);
  std::string d;
  for (int i = 0; i < path->num_data; i += path->data[i].header.length) {
    const cairo_path_data_t* p = &path->data[i];
    auto xy = [&](int k) { return svg_number(p[k].point.x) + " " + svg_number(p[k].point.y); };
    switch (p->header.type) {
      case CAIRO_PATH_MOVE_TO: d += (d.empty() ? "M" : " M") + xy(1); break;
      case CAIRO_PATH_LINE_TO: d += " L" + xy(1); break;
      case CAIRO_PATH_CURVE_TO: d += " C" + xy(1) + " " + xy(2) + " " + xy(3); break;
      case CAIRO_PATH_CLOSE_PATH: d += " Z"; break;
    }
  }
  cairo_path_destroy(path);
  cairo_new_path(scratch_);
  CanvasTags all = tags;
  all.insert(all.begin(), {"text", text});
  layer(l) += "  <path d=\"" + d + "\" fill=\"" + hex(c) + "\" stroke=\"none\"" + attrs(all) + "/>\n";
}

std::string SvgCanvas::document() const {
  const std::string w = svg_number(width_), h = svg_number(height_);
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" "
      "xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\" version=\"1.1\" width=\"" +
      w + "mm\" height=\"" + h + "mm\" viewBox=\"0 0 " + w + " " + h + "\">\n<title>" + escape(title_) + "</title>\n";
  if (!defs_.empty()) out += "<defs>\n" + defs_ + "</defs>\n";
  // Bottom to top: artwork, then creases, then the cut outline, as the machine works.
  auto group = [&](const char* id, const std::string& body) {
    out += std::string("<g id=\"") + id + "\" inkscape:groupmode=\"layer\" inkscape:label=\"" + id + "\">\n" + body +
           "</g>\n";
  };
  group("print", print_);
  group("score", score_);
  group("cut", cut_);
  out += "</svg>\n";
  return out;
}

}  // namespace foldkit
