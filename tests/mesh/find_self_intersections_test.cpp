#include "foldkit/mesh/find_self_intersections.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "foldkit/mesh/faces_intersect.hpp"
#include "foldkit/mesh/shape_generators.hpp"

namespace foldkit {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<K::Point_3>;

// CGAL's own self-intersection test: the oracle (it needs a mesh CGAL's halfedge structure takes).
std::set<std::pair<int, int>> cgal_pairs(const TriangleMesh& m) {
  SurfaceMesh s;
  std::vector<SurfaceMesh::Vertex_index> vh;
  for (const Vec3& p : m.vertices) vh.push_back(s.add_vertex(K::Point_3(p.x, p.y, p.z)));
  for (const Face& f : m.faces) EXPECT_NE(s.add_face(vh[f[0]], vh[f[1]], vh[f[2]]), SurfaceMesh::null_face());
  std::vector<std::pair<SurfaceMesh::Face_index, SurfaceMesh::Face_index>> out;
  CGAL::Polygon_mesh_processing::self_intersections(s, std::back_inserter(out));
  std::set<std::pair<int, int>> pairs;
  for (auto [a, b] : out) pairs.insert({std::min<int>(a, b), std::max<int>(a, b)});
  return pairs;
}

TEST(FindSelfIntersections, CleanSphereHasNone) {
  const TriangleMesh sphere = make_icosphere(3, 50.0);
  EXPECT_EQ(find_self_intersections(sphere).pairs, 0);
}

// Random vertex jitter of growing strength folds faces through each other; the count must be
// exactly CGAL's every time (both use exact predicates and the same case split).
TEST(FindSelfIntersections, AgreesWithCgalOnJitteredSpheres) {
  std::mt19937 rng(7);
  int meshes_with_crossings = 0;
  for (int trial = 0; trial < 40; ++trial) {
    TriangleMesh m = make_icosphere(2, 10.0);
    std::normal_distribution<double> n(0, 0.1 + 0.15 * trial);
    for (Vec3& p : m.vertices) p = p + Vec3{n(rng), n(rng), n(rng)};
    const auto expected = cgal_pairs(m);
    SelfIntersectionOptions o;
    o.examples = 1 << 20;
    const SelfIntersections got = find_self_intersections(m, o);
    EXPECT_EQ(got.pairs, static_cast<long long>(expected.size())) << "trial " << trial;
    std::set<std::pair<int, int>> mine;
    for (auto [a, b] : got.first) mine.insert({a, b});
    EXPECT_EQ(mine, expected) << "trial " << trial;
    meshes_with_crossings += !expected.empty();
  }
  EXPECT_GT(meshes_with_crossings, 20);  // the test really exercises crossings
}

TEST(FacesIntersect, SharedEdgeFoldedFlatOntoItselfIntersects) {
  // Two triangles on edge (0,1): folded open they do not intersect; folded flat onto the same
  // side they overlap.
  const IndexedTriangle a{{0, 1, 2}, {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0.5, 1, 0}}};
  const IndexedTriangle open{{1, 0, 3}, {Vec3{1, 0, 0}, Vec3{0, 0, 0}, Vec3{0.5, -1, 0}}};
  const IndexedTriangle flat{{1, 0, 3}, {Vec3{1, 0, 0}, Vec3{0, 0, 0}, Vec3{0.5, 0.5, 0}}};
  const IndexedTriangle bent{{1, 0, 3}, {Vec3{1, 0, 0}, Vec3{0, 0, 0}, Vec3{0.5, 0.5, 0.01}}};
  EXPECT_FALSE(faces_intersect(a, open));
  EXPECT_TRUE(faces_intersect(a, flat));
  EXPECT_FALSE(faces_intersect(a, bent));
}

TEST(FacesIntersect, SharedVertexAndDisjoint) {
  const IndexedTriangle a{{0, 1, 2}, {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}}};
  // Shares vertex 0 and pierces a.
  const IndexedTriangle pierce{{0, 3, 4}, {Vec3{0, 0, 0}, Vec3{0.3, 0.3, -1}, Vec3{0.3, 0.3, 1}}};
  // Shares vertex 0, leaves upward.
  const IndexedTriangle fan{{0, 3, 4}, {Vec3{0, 0, 0}, Vec3{-1, 0, 1}, Vec3{0, -1, 1}}};
  const IndexedTriangle far{{5, 6, 7}, {Vec3{5, 5, 5}, Vec3{6, 5, 5}, Vec3{5, 6, 5}}};
  const IndexedTriangle cross{{5, 6, 7}, {Vec3{0.2, 0.2, -1}, Vec3{0.2, 0.2, 1}, Vec3{2, 2, 0}}};
  EXPECT_TRUE(faces_intersect(a, pierce));
  EXPECT_FALSE(faces_intersect(a, fan));
  EXPECT_FALSE(faces_intersect(a, far));
  EXPECT_TRUE(faces_intersect(a, cross));
}

TEST(FindSelfIntersections, DescribesPairs) {
  SelfIntersections s;
  s.pairs = 3;
  s.first = {{1, 2}, {3, 4}};
  EXPECT_EQ(describe_self_intersections(s), "3 pairs of faces cross (faces 1 and 2, 3 and 4, ...)");
}

}  // namespace
}  // namespace foldkit
