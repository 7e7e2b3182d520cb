#include "foldkit/layout/seam_label.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace foldkit {

std::string seam_label_text(int index, bool letters) {
  if (!letters) return std::to_string(index + 1);
  std::string s;
  for (int n = index + 1; n > 0; n = (n - 1) / 26) s.push_back(static_cast<char>('A' + (n - 1) % 26));
  return {s.rbegin(), s.rend()};
}

bool reads_differently_rotated(const std::string& text) {
  static const std::map<char, char> turned = {{'0', '0'}, {'1', '1'}, {'8', '8'}, {'6', '9'}, {'9', '6'},
                                              {'H', 'H'}, {'I', 'I'}, {'N', 'N'}, {'O', 'O'}, {'S', 'S'},
                                              {'X', 'X'}, {'Z', 'Z'}, {'M', 'W'}, {'W', 'M'}};
  if (text.empty()) return false;
  std::string r;
  for (auto it = text.rbegin(); it != text.rend(); ++it) {
    auto t = turned.find(*it);
    if (t == turned.end()) return false;
    r.push_back(t->second);
  }
  // A digit label turned into something with a leading zero is not a valid number.
  if (std::isdigit(static_cast<unsigned char>(r[0])) && r.size() > 1 && r[0] == '0') return false;
  return r != text;
}

double text_width_em(const std::string& text) {
  double w = 0;
  for (char c : text) {
    if (c == 'M' || c == 'W') w += 0.99;
    else if (c == 'I') w += 0.3;
    else if (std::isdigit(static_cast<unsigned char>(c))) w += 0.64;
    else w += 0.75;
  }
  return w;
}

LabelPlacement place_label_along_edge(Vec2 a, Vec2 b, Vec2 c, double width_em, double min_size, double max_size) {
  const double len = norm(b - a);
  const Vec2 u = (1.0 / len) * (b - a);
  Vec2 n{-u.y, u.x};
  if (dot(n, c - a) < 0) n = -1.0 * n;
  const double sc = dot(c - a, u), hc = dot(c - a, n);  // apex in edge coordinates
  // Cross-section of the triangle at height t above the edge.
  auto left = [&](double t) { return sc * t / hc; };
  auto right = [&](double t) { return len + (sc - len) * t / hc; };
  struct Box {
    bool ok;
    double s_center;
    double t_center;
  };
  auto box_for = [&](double size) {
    const double gap = 0.2 * size + 0.3, height = kCapHeightEm * size, pad = 0.15 * size;
    const double t1 = gap, t2 = gap + height;
    const double lo = std::max(left(t1), left(t2)) + pad, hi = std::min(right(t1), right(t2)) - pad;
    const double w = width_em * size;
    Box box{t2 < hc && hi - lo >= w, 0, t1 + height / 2};
    box.s_center = std::clamp(len / 2, lo + w / 2, std::max(lo + w / 2, hi - w / 2));
    return box;
  };
  double size = max_size;
  Box box = box_for(size);
  if (!box.ok) {
    double lo = min_size, hi = max_size;
    box = box_for(lo);
    if (box.ok) {
      for (int i = 0; i < 30; ++i) {
        const double mid = 0.5 * (lo + hi);
        if (box_for(mid).ok) lo = mid;
        else hi = mid;
      }
      box = box_for(lo);
    }
    size = lo;
  }
  LabelPlacement p;
  p.size_mm = size;
  p.fits = box.ok;
  if (!box.ok) box.s_center = len / 2;
  p.center = a + box.s_center * u + box.t_center * n;
  // Upright with the foot towards the edge: the text's up direction (sin, -cos) in a y-down
  // frame equals n, so the reading direction is (-n.y, n.x).
  p.along = Vec2{-n.y, n.x};
  p.angle_deg = std::atan2(p.along.y, p.along.x) * 180.0 / M_PI;
  return p;
}

}  // namespace foldkit
