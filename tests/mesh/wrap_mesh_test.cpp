#include "foldkit/mesh/wrap_mesh.hpp"

#include <gtest/gtest.h>

#include "foldkit/mesh/find_self_intersections.hpp"
#include "foldkit/mesh/prepare_mesh.hpp"
#include "foldkit/mesh/shape_distance.hpp"
#include "foldkit/mesh/shape_generators.hpp"

namespace foldkit {
namespace {

TriangleMesh translated(TriangleMesh m, Vec3 d) {
  for (Vec3& p : m.vertices) p = p + d;
  return m;
}

TriangleMesh merged(const TriangleMesh& a, const TriangleMesh& b) {
  TriangleMesh m = a;
  const int n = m.num_vertices();
  m.vertices.insert(m.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (Face f : b.faces) m.faces.push_back({f[0] + n, f[1] + n, f[2] + n});
  if (!a.face_colors.empty() || !b.face_colors.empty()) {
    m.face_colors.resize(a.faces.size(), Color{});
    for (std::size_t f = 0; f < b.faces.size(); ++f)
      m.face_colors.push_back(b.face_colors.empty() ? Color{} : b.face_colors[f]);
  }
  return m;
}

void expect_clean_shell(const TriangleMesh& m, int shells, const std::string& what) {
  const MeshReport r = analyze_mesh(repair_mesh(m));
  EXPECT_TRUE(r.closed_manifold) << what << ": " << r.first_problem;
  EXPECT_EQ(r.components, shells) << what;
  EXPECT_GT(r.volume_mm3, 0) << what;
  EXPECT_EQ(find_self_intersections(m).pairs, 0) << what;
}

// An open sphere (a cap cut off), an inner sphere inside it and a sphere crossing the outer
// one: every defect a file can have, wrapped into one closed shell.
TEST(WrapMesh, BrokenPartsBecomeOneClosedShell) {
  TriangleMesh outer = make_icosphere(3, 40.0);
  TriangleMesh open;  // drop faces above z = 38: a hole ~25 mm wide
  open.vertices = outer.vertices;
  for (const Face& f : outer.faces) {
    const double z = (outer.vertices[f[0]].z + outer.vertices[f[1]].z + outer.vertices[f[2]].z) / 3;
    if (z < 38) open.faces.push_back(f);
  }
  TriangleMesh inner = make_icosphere(2, 15.0);
  TriangleMesh crossing = translated(make_icosphere(2, 12.0), {38, 0, 0});
  TriangleMesh soup = merged(merged(open, inner), crossing);
  const MeshReport before = analyze_mesh(repair_mesh(soup));
  ASSERT_FALSE(before.closed_manifold);
  ASSERT_GT(find_self_intersections(soup).pairs, 0);

  WrapOptions o;
  o.target_faces = 200;
  const WrapResult w = wrap_mesh(soup, o);
  expect_clean_shell(w.mesh, 1, "wrap");
  EXPECT_GT(w.widest_border_mm, 30);
  EXPECT_GT(w.alpha_mm, 0);
  EXPECT_NEAR(w.offset_mm, w.alpha_mm / 20, 1e-9);
  // The wrap hugs the outer surface: Hausdorff distance to the input within alpha.
  const ShapeDistance d = shape_distance(w.mesh, soup);
  EXPECT_LT(d.to_reference * d.diagonal_mm, w.alpha_mm + w.offset_mm);
  EXPECT_EQ(w.mesh.source_face.size(), w.mesh.faces.size());
}

TEST(WrapMesh, ColoursComeFromTheNearestInputFace) {
  TriangleMesh red = make_icosphere(2, 10.0), blue = translated(make_icosphere(2, 10.0), {40, 0, 0});
  red.face_colors.assign(red.faces.size(), Color{1, 0, 0, 1});
  blue.face_colors.assign(blue.faces.size(), Color{0, 0, 1, 1});
  const TriangleMesh both = merged(red, blue);
  WrapOptions o;
  o.relative_alpha = 0.02;
  const WrapResult w = wrap_mesh(both, o);
  expect_clean_shell(w.mesh, 2, "two spheres");
  ASSERT_EQ(w.mesh.face_colors.size(), w.mesh.faces.size());
  for (int f = 0; f < w.mesh.num_faces(); ++f) {
    const Face& t = w.mesh.faces[f];
    const double x = (w.mesh.vertices[t[0]].x + w.mesh.vertices[t[1]].x + w.mesh.vertices[t[2]].x) / 3;
    EXPECT_FLOAT_EQ(w.mesh.face_colors[f].r, x < 20 ? 1.f : 0.f) << "face " << f;
  }
}

TEST(WrapMesh, SmallerAlphaGivesMoreFaces) {
  const TriangleMesh m = make_grid_box(6);
  WrapOptions coarse, fine;
  coarse.relative_alpha = 0.08;
  fine.relative_alpha = 0.03;
  EXPECT_LT(wrap_mesh(m, coarse).mesh.num_faces(), wrap_mesh(m, fine).mesh.num_faces());
}

TEST(WrapMesh, EmptyInputIsAnError) { EXPECT_ANY_THROW(wrap_mesh(TriangleMesh{})); }

}  // namespace
}  // namespace foldkit
