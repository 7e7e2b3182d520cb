#include "foldkit/mesh/prepare_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "foldkit/error.hpp"
#include "foldkit/mesh/load_mesh.hpp"
#include "foldkit/mesh/mesh_topology.hpp"
#include "mesh_test_support.hpp"

namespace foldkit {
namespace {

TriangleMesh cube(Vec3 offset = {}) {
  TriangleMesh m;
  const auto p = test::cube_positions();
  for (int i = 0; i < 8; ++i) m.vertices.push_back(offset + Vec3{p[3 * i], p[3 * i + 1], p[3 * i + 2]});
  const auto idx = test::cube_indices();
  for (std::size_t i = 0; i < idx.size(); i += 3) m.faces.push_back({idx[i], idx[i + 1], idx[i + 2]});
  return m;
}

// A torus as an n x m grid: genus 1.
TriangleMesh torus(int n, int m) {
  TriangleMesh t;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const double u = 2 * M_PI * i / n, v = 2 * M_PI * j / m;
      t.vertices.push_back({(3 + std::cos(v)) * std::cos(u), (3 + std::cos(v)) * std::sin(u), std::sin(v)});
    }
  auto id = [&](int i, int j) { return ((i + n) % n) * m + (j + m) % m; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      t.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      t.faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return t;
}

TEST(PrepareMesh, WeldsTheUnindexedStomachIntoOneClosedMesh) {
  const TriangleMesh soup = load_mesh(test::model("organs/stomach_unindexed.glb"));
  EXPECT_EQ(soup.num_vertices(), 3 * soup.num_faces()) << "the file really is unindexed";
  EXPECT_FALSE(analyze_mesh(soup).closed_manifold);
  MeshReport r;
  const TriangleMesh closed = repair_mesh(soup, {}, &r);
  EXPECT_TRUE(r.closed_manifold) << r.first_problem;
  EXPECT_EQ(r.components, 1);
  EXPECT_EQ(r.genus, 0);
  EXPECT_EQ(r.faces, 1810);
  EXPECT_GT(r.welded_vertices, 4000);
  EXPECT_EQ(closed.num_vertices(), r.vertices);
  EXPECT_NO_THROW(build_topology(closed, "stomach"));
  EXPECT_NO_THROW(prepare_closed_mesh(soup, "stomach"));
  ASSERT_EQ(closed.source_face.size(), closed.faces.size());
}

TEST(PrepareMesh, GenusPerComponent) {
  const MeshReport t = analyze_mesh(torus(12, 8));
  EXPECT_TRUE(t.closed_manifold) << t.first_problem;
  EXPECT_EQ(t.genus, 1);
  TriangleMesh two = torus(12, 8);
  const TriangleMesh c = cube({10, 0, 0});
  const int off = two.num_vertices();
  two.vertices.insert(two.vertices.end(), c.vertices.begin(), c.vertices.end());
  for (Face f : c.faces) two.faces.push_back({f[0] + off, f[1] + off, f[2] + off});
  const MeshReport r = analyze_mesh(two);
  EXPECT_EQ(r.components, 2);
  ASSERT_EQ(r.component_genus.size(), 2u);
  EXPECT_EQ(r.component_genus[0], 1);
  EXPECT_EQ(r.component_genus[1], 0);
  const auto parts = split_components(two);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].num_faces(), 12 * 8 * 2);
  EXPECT_EQ(parts[1].num_faces(), 12);
  EXPECT_EQ(parts[1].num_vertices(), 8);
  EXPECT_EQ(parts[1].source_face.front(), 12 * 8 * 2);
  EXPECT_NO_THROW(prepare_closed_mesh(two, "two"));
}

TEST(PrepareMesh, RefusesOpenAndNonManifoldWithCounts) {
  TriangleMesh open = cube();
  open.faces.pop_back();
  try {
    prepare_closed_mesh(open, "open.obj");
    ADD_FAILURE();
  } catch (const InputError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("open.obj"), std::string::npos) << w;
    EXPECT_NE(w.find("3 boundary edges"), std::string::npos) << w;
    EXPECT_NE(w.find("boundary edge"), std::string::npos) << w;
  }
  // Three faces on one edge: a fin glued onto the cube.
  TriangleMesh fin = cube();
  fin.vertices.push_back({0.5, -1, 0.5});
  fin.faces.push_back({0, 1, 8});
  const MeshReport r = analyze_mesh(fin);
  EXPECT_EQ(r.non_manifold_edges, 1);
  EXPECT_FALSE(r.closed_manifold);
  try {
    prepare_closed_mesh(fin, "fin.obj");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("1 non-manifold edges"), std::string::npos) << e.what();
  }
}

TEST(PrepareMesh, DropsDegenerateAndDuplicateFaces) {
  TriangleMesh m = cube();
  m.vertices.push_back({0.5, 0.5, 0});  // on edge? no: inside the bottom face plane
  m.faces.push_back({0, 1, 1});         // repeats a vertex
  m.faces.push_back(m.faces[0]);        // duplicate
  m.vertices.push_back({0, 0, 0});      // coincides with vertex 0
  m.faces.push_back({9, 0, 1});         // collapses after welding
  MeshReport r;
  const TriangleMesh out = repair_mesh(m, {}, &r);
  EXPECT_EQ(r.dropped_faces, 3);
  EXPECT_EQ(r.welded_vertices, 1);
  EXPECT_EQ(out.num_faces(), 12);
  EXPECT_TRUE(r.closed_manifold) << r.first_problem;
}

TEST(PrepareMesh, OrientsConsistentlyAndOutward) {
  TriangleMesh m = cube();
  std::swap(m.faces[3][1], m.faces[3][2]);  // one face flipped
  EXPECT_EQ(analyze_mesh(m).inconsistent_edges, 3);
  MeshReport r;
  TriangleMesh fixed = repair_mesh(m, {}, &r);
  EXPECT_EQ(r.reoriented_faces, 1);
  EXPECT_TRUE(r.closed_manifold);
  EXPECT_NEAR(test::signed_volume(fixed), 1.0, 1e-12);

  TriangleMesh inside_out = cube();
  for (Face& f : inside_out.faces) std::swap(f[1], f[2]);
  fixed = repair_mesh(inside_out, {}, &r);
  EXPECT_EQ(r.flipped_components, 1);
  EXPECT_NEAR(test::signed_volume(fixed), 1.0, 1e-12);
}

TEST(PrepareMesh, ReportsBowTieVertex) {
  // Two tetrahedra sharing one vertex only.
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
  m.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}, {0, 4, 5}, {0, 6, 4}, {0, 5, 6}, {4, 6, 5}};
  const MeshReport r = analyze_mesh(m);
  EXPECT_EQ(r.non_manifold_vertices, 1);
  EXPECT_FALSE(r.closed_manifold);
  EXPECT_NE(r.first_problem.find("vertex 0"), std::string::npos) << r.first_problem;
}

}  // namespace
}  // namespace foldkit
