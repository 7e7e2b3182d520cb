#include "organ_shapes.hpp"

#include <cmath>

namespace foldkit::examples {

namespace {

constexpr double kPi = 3.14159265358979323846;
double deg(double d) { return d * kPi / 180.0; }

// Ventricles as an egg tilted so the apex points down and to the viewer's right (the
// patient's left), atria on top at the back, and the stumps of the great vessels on top:
// the aortic arch, the pulmonary trunk in front of it and the superior vena cava.
double heart_unscaled(Vec3 p) {
  // Egg: narrower towards the apex.
  Vec3 q = rotate_z(p - Vec3{0, -5, 0}, deg(25));
  const double taper = 1.0 + 0.28 * std::clamp(q.y / 50.0, -1.0, 1.0);
  const double ventricles = ellipsoid(Vec3{q.x / taper, q.y, q.z / taper}, {}, {38, 50, 33});
  const double right_atrium = ellipsoid(p, {-30, 28, -2}, {20, 22, 22});
  const double left_atrium = ellipsoid(p, {14, 34, -14}, {24, 16, 20});
  const double aorta = tube_path(p, {{{-4, 25, 0}, 12}, {{-6, 62, 0}, 12}, {{6, 80, -8}, 11}, {{24, 78, -20}, 10}}, 6);
  const double pulmonary = tube_path(p, {{{14, 20, 22}, 12}, {{28, 52, 16}, 10.5}}, 4);
  const double vena_cava = tube_path(p, {{{-36, 35, -4}, 10}, {{-38, 66, -6}, 9}}, 4);
  double d = smooth_union(ventricles, right_atrium, 10);
  d = smooth_union(d, left_atrium, 10);
  d = smooth_union(d, aorta, 8);
  d = smooth_union(d, pulmonary, 8);
  d = smooth_union(d, vena_cava, 8);
  return d;
}

// Built 140 mm tall with the vessels, scaled to 120 mm like the other organs.
double heart(Vec3 p) {
  const double scale = 120.0 / 140.0;
  return scale * heart_unscaled((1.0 / scale) * p);
}

// A bean: an ellipsoid bent around a vertical arc, concave side facing the viewer's right,
// with the hilum dimple in the middle of the concave side. (A renal pelvis stump would be
// only one edge wide at papercraft resolution, so it is left out.)
double kidney(Vec3 p) {
  const double bend_radius = 58;
  // Coordinates along the arc: s (length along the bent axis), r (outwards from the arc).
  const double ux = bend_radius - p.x, uy = p.y;
  const double s = bend_radius * std::atan2(uy, ux);
  const double r = bend_radius - std::hypot(ux, uy);  // > 0 towards the concave side
  const double bean = ellipsoid(Vec3{-r, s, p.z}, {}, {30, 56, 22});
  const double hilum = ellipsoid(p, {33, 0, 0}, {16, 20, 14});
  return smooth_subtraction(bean, hilum, 8);
}

// A J: the oesophagus stump enters at the top, the fundus bulges up beside it, the wide body
// descends and the narrowing antrum turns up to the pylorus and a duodenum stump. Flattened
// front to back.
double stomach(Vec3 p) {
  const Vec3 q{p.x, p.y, p.z / 0.75};
  const double body = tube_path(q,
                                {{{-2, 58, 0}, 9},
                                 {{2, 42, 0}, 13},
                                 {{12, 20, 0}, 28},
                                 {{8, -10, 0}, 28},
                                 {{-6, -36, 0}, 23},
                                 {{-30, -44, 0}, 17},
                                 {{-52, -32, 0}, 12},
                                 {{-62, -16, 0}, 11},
                                 {{-64, -6, 0}, 11}},
                                10);
  const double fundus = sphere(q, {20, 34, 0}, 24);
  return smooth_union(body, fundus, 12);
}

// A right lung: a half-egg, narrow apex on top, a flat medial face (towards the viewer's
// right, where the heart is) with the hilum dent, and a concave base over the diaphragm.
double lung(Vec3 p) {
  const double taper = 1.0 - 0.38 * smoothstep(-40, 62, p.y);
  const double egg = ellipsoid(Vec3{p.x / taper, p.y, p.z / taper}, {}, {38, 62, 44});
  const double medial = p.x - 18;  // half-space x < 18
  double d = smooth_intersection(egg, medial, 10);
  const double diaphragm = sphere(p, {6, -112, 0}, 66);
  d = smooth_subtraction(d, diaphragm, 10);
  const double hilum = ellipsoid(p, {22, 4, 0}, {10, 16, 12});
  return smooth_subtraction(d, hilum, 6);
}

// A wedge: the thick rounded right lobe on the viewer's left tapering to the thin left lobe on
// the viewer's right, domed on top, the underside flattened.
double liver(Vec3 p) {
  const double thin = smoothstep(-45, 70, p.x);
  const double height = 1.0 - 0.62 * thin;
  const double depth = 1.0 - 0.35 * thin;
  const double lobes = ellipsoid(Vec3{p.x, (p.y - 8) / height, p.z / depth}, {}, {68, 42, 40});
  // Inferior surface: a plane sloping up towards the left lobe.
  const double underside = -(p.y + 18 - 0.22 * (p.x + 68));
  return smooth_intersection(lobes, underside, 10);
}

// Two hemispheres with the longitudinal fissure between them on top, temporal lobes at the
// sides, the cerebellum at the back underneath and a brainstem stump; shallow gyri bumps.
double brain(Vec3 p) {
  const double left = ellipsoid(p, {-21, 6, 0}, {33, 36, 54});
  const double right = ellipsoid(p, {21, 6, 0}, {33, 36, 54});
  double d = smooth_union(left, right, 4);
  d = smooth_union(d, ellipsoid(p, {-30, -14, 12}, {20, 18, 30}), 10);
  d = smooth_union(d, ellipsoid(p, {30, -14, 12}, {20, 18, 30}), 10);
  d = smooth_union(d, ellipsoid(p, {0, -22, -38}, {34, 16, 20}), 8);
  d = smooth_union(d, tapered_tube(p, {0, -20, -10}, {0, -50, -18}, 13, 12), 8);
  const double gyri = 1.6 * std::sin(p.x / 6.0) * std::sin(p.y / 7.0) * std::sin(p.z / 6.5);
  return d + gyri;
}

}  // namespace

std::vector<OrganShape> organ_shapes() {
  return {
      {"heart", heart, {0, 0, 0}, 120, 260},     {"kidney", kidney, {0, 0, 0}, 90, 200},
      {"stomach", stomach, {8, 0, 0}, 110, 240}, {"lung", lung, {0, 0, 0}, 100, 220},
      {"liver", liver, {-20, 10, 0}, 100, 200},  {"brain", brain, {0, 0, 0}, 100, 240},
  };
}

}  // namespace foldkit::examples
