#include "foldkit/mesh/flip_slivers.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <vector>

#include "foldkit/mesh/find_self_intersections.hpp"
#include "foldkit/mesh/triangle_angles.hpp"

namespace foldkit {

namespace {

Vec3 unit_normal(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = cross(b - a, c - a);
  const double l = norm(n);
  return l > 0 ? (1.0 / l) * n : Vec3{0, 0, 0};
}

struct Flip {
  int f1, f2;
  Face old1, old2;
};

}  // namespace

int flip_slivers(TriangleMesh& mesh, const FlipOptions& options) {
  const double cos_fold = std::cos(options.max_fold_deg * M_PI / 180.0);
  int kept = 0;
  for (int pass = 0; pass < options.max_passes; ++pass) {
    std::map<std::pair<int, int>, int> face_of;  // directed edge -> face
    std::set<std::pair<int, int>> edges;
    for (int f = 0; f < mesh.num_faces(); ++f)
      for (int k = 0; k < 3; ++k) {
        const int a = mesh.faces[f][k], b = mesh.faces[f][(k + 1) % 3];
        face_of[{a, b}] = f;
        edges.insert({std::min(a, b), std::max(a, b)});
      }
    std::vector<char> touched(mesh.faces.size(), 0);
    std::vector<Flip> flips;
    for (int f1 = 0; f1 < mesh.num_faces(); ++f1) {
      if (touched[f1]) continue;
      for (int k = 0; k < 3 && !touched[f1]; ++k) {
        const Face t1 = mesh.faces[f1];
        const int a = t1[k], b = t1[(k + 1) % 3], c = t1[(k + 2) % 3];
        const auto other = face_of.find({b, a});
        if (other == face_of.end()) continue;
        const int f2 = other->second;
        if (touched[f2]) continue;
        const Face t2 = mesh.faces[f2];
        int d = -1;
        for (int v : t2)
          if (v != a && v != b) d = v;
        if (d < 0 || d == c || edges.count({std::min(c, d), std::max(c, d)})) continue;
        const Vec3 &pa = mesh.vertices[a], &pb = mesh.vertices[b], &pc = mesh.vertices[c], &pd = mesh.vertices[d];
        const double before = std::min(smallest_angle_deg(pa, pb, pc), smallest_angle_deg(pb, pa, pd));
        const double after = std::min(smallest_angle_deg(pa, pd, pc), smallest_angle_deg(pd, pb, pc));
        if (after < before + options.min_gain_deg) continue;
        // Flat enough: the old pair and the new pair each fold by at most max_fold_deg, and the
        // new faces keep the old orientation (no flip through the surface).
        const Vec3 n1 = unit_normal(pa, pb, pc), n2 = unit_normal(pb, pa, pd);
        const Vec3 m1 = unit_normal(pa, pd, pc), m2 = unit_normal(pd, pb, pc);
        if (dot(n1, n2) < cos_fold || dot(m1, m2) < cos_fold) continue;
        if (dot(m1, n1) < cos_fold || dot(m2, n2) < cos_fold || dot(m1, n2) < cos_fold || dot(m2, n1) < cos_fold)
          continue;
        flips.push_back({f1, f2, t1, t2});
        mesh.faces[f1] = {a, d, c};
        mesh.faces[f2] = {d, b, c};
        touched[f1] = touched[f2] = 1;
        edges.insert({std::min(c, d), std::max(c, d)});
      }
    }
    if (flips.empty()) break;
    // Undo every flip whose faces now cross another face, until none does.
    for (;;) {
      SelfIntersectionOptions so;
      so.examples = 1 << 30;
      const SelfIntersections si = find_self_intersections(mesh, so);
      if (si.pairs == 0) break;
      std::set<int> bad;
      for (const auto& p : si.first) bad.insert(p[0]), bad.insert(p[1]);
      bool undone = false;
      for (Flip& fl : flips) {
        if (fl.f1 < 0 || (!bad.count(fl.f1) && !bad.count(fl.f2))) continue;
        mesh.faces[fl.f1] = fl.old1;
        mesh.faces[fl.f2] = fl.old2;
        fl.f1 = -1;
        undone = true;
      }
      if (!undone) break;  // crossings not caused by flips: the input had them
    }
    int this_pass = 0;
    for (const Flip& fl : flips) this_pass += fl.f1 >= 0;
    kept += this_pass;
    if (this_pass == 0) break;
  }
  return kept;
}

}  // namespace foldkit
