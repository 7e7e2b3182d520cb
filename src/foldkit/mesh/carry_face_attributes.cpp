// Nearest-face lookups through a CGAL AABB tree over the input triangles. Texture coordinates
// cannot simply follow the nearest face: an output face spans many input faces, often across a
// seam of the texture atlas (see carry_texture).
#include "foldkit/mesh/carry_face_attributes.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "foldkit/mesh/texture.hpp"

namespace foldkit {

namespace {

using K = CGAL::Simple_cartesian<double>;

// Closest-point queries on the input surface: which input face, and where on it.
class InputSurface {
 public:
  using Triangle = K::Triangle_3;
  using Iterator = std::vector<Triangle>::const_iterator;
  using Primitive = CGAL::AABB_triangle_primitive<K, Iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

  explicit InputSurface(const TriangleMesh& input) {
    tris_.reserve(input.faces.size());
    for (const Face& f : input.faces)
      tris_.emplace_back(pt(input.vertices[f[0]]), pt(input.vertices[f[1]]), pt(input.vertices[f[2]]));
    tree_.insert(tris_.begin(), tris_.end());
    tree_.build();
    tree_.accelerate_distance_queries();
  }
  int closest_face(const Vec3& p) const {
    return static_cast<int>(tree_.closest_point_and_primitive(pt(p)).second - tris_.cbegin());
  }

 private:
  static K::Point_3 pt(const Vec3& p) { return K::Point_3(p.x, p.y, p.z); }
  std::vector<Triangle> tris_;
  Tree tree_;
};

// Maps each output face to the input face nearest to its centroid: output vertices are input
// vertices, so a face's centroid lies on or near the input surface region it replaces.
std::vector<int> nearest_input_faces(const InputSurface& surface, const TriangleMesh& output) {
  std::vector<int> map;
  map.reserve(output.faces.size());
  for (const Face& f : output.faces) {
    const Vec3 c = (1.0 / 3.0) * (output.vertices[f[0]] + output.vertices[f[1]] + output.vertices[f[2]]);
    map.push_back(surface.closest_face(c));
  }
  return map;
}

// Texture coordinate of point p under the affine UV map of input face g (p projected onto the
// face's plane; barycentric coordinates may leave the face, which extrapolates the map).
Vec2 uv_on_face(const TriangleMesh& in, int g, const Vec3& p) {
  const Face& t = in.faces[g];
  const Vec3 a = in.vertices[t[0]], e1 = in.vertices[t[1]] - a, e2 = in.vertices[t[2]] - a, d = p - a;
  const double d11 = dot(e1, e1), d12 = dot(e1, e2), d22 = dot(e2, e2), den = d11 * d22 - d12 * d12;
  if (!(std::abs(den) > 0)) return in.face_uvs[g][0];
  const double v = (d22 * dot(d, e1) - d12 * dot(d, e2)) / den, w = (d11 * dot(d, e2) - d12 * dot(d, e1)) / den;
  const FaceUv& uv = in.face_uvs[g];
  return uv[0] + v * (uv[1] - uv[0]) + w * (uv[2] - uv[0]);
}

double area3(const Vec3& a, const Vec3& b, const Vec3& c) { return 0.5 * norm(cross(b - a, c - a)); }
double signed_area_uv(const FaceUv& t) { return 0.5 * cross(t[1] - t[0], t[2] - t[0]); }

// Carries texture coordinates onto the simplified faces. A corner takes its UV from the input
// face nearest to a point just inside the output face at that corner; the face keeps its
// texture only when all three corners agree on the texture, the UV triangle keeps the input's
// orientation and its texel density stays within 4x of the input faces' (a face straddling a
// texture seam fails that). Others get -1 and their average colour, sampled from the texture
// through the input surface. Returns how many textured faces lost their texture.
int carry_texture(const TriangleMesh& in, const InputSurface& surface, TriangleMesh& out) {
  const int nf = out.num_faces();
  out.textures = in.textures;
  out.face_texture.assign(nf, -1);
  out.face_uvs.assign(nf, FaceUv{});
  const bool has_colors = in.face_colors.size() == in.faces.size();
  int dropped = 0;
  auto colour_at = [&](const Vec3& p) {
    const int g = surface.closest_face(p);
    if (in.face_texture[g] >= 0) return sample_texture(*in.textures[in.face_texture[g]], uv_on_face(in, g, p));
    return has_colors ? in.face_colors[g] : Color{};
  };
  for (int f = 0; f < nf; ++f) {
    const Face& t = out.faces[f];
    const Vec3 p[3] = {out.vertices[t[0]], out.vertices[t[1]], out.vertices[t[2]]};
    const Vec3 c = (1.0 / 3.0) * (p[0] + p[1] + p[2]);
    int g[3];
    FaceUv uv;
    for (int k = 0; k < 3; ++k) {
      g[k] = surface.closest_face(p[k] + 0.1 * (c - p[k]));
      if (in.face_texture[g[k]] >= 0) uv[k] = uv_on_face(in, g[k], p[k]);
    }
    const int tex = in.face_texture[g[0]];
    if (tex < 0 && in.face_texture[g[1]] < 0 && in.face_texture[g[2]] < 0) continue;  // untextured region
    bool keep = tex >= 0 && in.face_texture[g[1]] == tex && in.face_texture[g[2]] == tex;
    if (keep) {
      const double a_out = area3(p[0], p[1], p[2]), uv_out = signed_area_uv(uv);
      double density = 0;
      for (int k = 0; k < 3 && keep; ++k) {
        const Face& s = in.faces[g[k]];
        const double a_in = area3(in.vertices[s[0]], in.vertices[s[1]], in.vertices[s[2]]);
        const double uv_in = signed_area_uv(in.face_uvs[g[k]]);
        if ((uv_in > 0) != (uv_out > 0)) keep = false;
        density += a_in > 0 ? std::abs(uv_in) / a_in / 3 : 0;
      }
      const double d_out = a_out > 0 ? std::abs(uv_out) / a_out : 0;
      keep = keep && density > 0 && d_out > density / 4 && d_out < density * 4;
    }
    if (keep) {
      out.face_texture[f] = tex;
      out.face_uvs[f] = uv;
      if (!out.face_colors.empty()) out.face_colors[f] = average_texture_color(*in.textures[tex], uv);
      continue;
    }
    ++dropped;
    // The face's average colour: samples on a barycentric grid, each through the input surface.
    double sum[4] = {0, 0, 0, 0};
    int n = 0;
    constexpr int kSteps = 6;
    for (int i = 0; i <= kSteps; ++i)
      for (int j = 0; i + j <= kSteps; ++j) {
        const double a = (i + 1.0 / 3) / (kSteps + 1), b = (j + 1.0 / 3) / (kSteps + 1);
        const Color k = colour_at(a * p[0] + b * p[1] + (1 - a - b) * p[2]);
        sum[0] += k.r, sum[1] += k.g, sum[2] += k.b, sum[3] += k.a;
        ++n;
      }
    if (!out.face_colors.empty())
      out.face_colors[f] = Color{float(sum[0] / n), float(sum[1] / n), float(sum[2] / n), float(sum[3] / n)};
  }
  return dropped;
}

}  // namespace

CarriedAttributes carry_face_attributes(const TriangleMesh& in, TriangleMesh& out) {
  CarriedAttributes result;
  const InputSurface surface(in);
  const std::vector<int> nearest = nearest_input_faces(surface, out);
  const bool has_source = in.source_face.size() == in.faces.size();
  const bool has_colors = in.face_colors.size() == in.faces.size();
  const bool has_groups = in.face_group.size() == in.faces.size();
  out.source_face.clear();
  out.face_colors.clear();
  out.face_group.clear();
  for (int f : nearest) {
    out.source_face.push_back(has_source ? in.source_face[f] : f);
    if (has_colors) out.face_colors.push_back(in.face_colors[f]);
    if (has_groups) out.face_group.push_back(in.face_group[f]);
  }
  out.group_names = has_groups ? in.group_names : std::vector<std::string>{};
  out.name = in.name;
  out.warnings = in.warnings;
  out.textures.clear();
  out.face_texture.clear();
  out.face_uvs.clear();
  if (in.has_texture()) {
    result.texture_dropped_faces = carry_texture(in, surface, out);
    result.textured_faces =
        static_cast<int>(std::count_if(out.face_texture.begin(), out.face_texture.end(), [](int t) { return t >= 0; }));
    if (result.texture_dropped_faces > 0)
      out.warnings.push_back("could not keep texture coordinates on " + std::to_string(result.texture_dropped_faces) +
                             " of " + std::to_string(result.texture_dropped_faces + result.textured_faces) +
                             " textured faces of the remeshed surface (they straddle a texture seam); those are "
                             "filled with their average texture colour");
  }
  return result;
}

}  // namespace foldkit
