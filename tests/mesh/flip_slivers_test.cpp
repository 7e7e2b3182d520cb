#include "foldkit/mesh/flip_slivers.hpp"

#include <gtest/gtest.h>

#include "foldkit/mesh/find_self_intersections.hpp"
#include "foldkit/mesh/prepare_mesh.hpp"

namespace foldkit {
namespace {

// A thin tetrahedron-like closed mesh: a nearly flat rhombus (long diagonal as its edge, two
// slivers) capped by an apex far above, so only the rhombus diagonal is flat enough to flip.
TriangleMesh rhombus_pyramid(double lift) {
  TriangleMesh m;
  m.vertices = {{-10, 0, 0}, {10, 0, 0}, {0, 1.5, lift}, {0, -1.5, lift}, {0, 0, -8}};
  // Top: (0,1,2) and (1,0,3) share the long edge 0-1; the rest close the surface below.
  m.faces = {{0, 1, 2}, {1, 0, 3}, {0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}};
  return m;
}

TEST(FlipSlivers, FlatSliverPairIsFlippedAndStaysClosed) {
  TriangleMesh m = rhombus_pyramid(0.0);
  ASSERT_TRUE(analyze_mesh(m).closed_manifold);
  EXPECT_EQ(flip_slivers(m), 1);
  const MeshReport r = analyze_mesh(m);
  EXPECT_TRUE(r.closed_manifold) << r.first_problem;
  EXPECT_GT(r.volume_mm3, 0);
  EXPECT_EQ(find_self_intersections(m).pairs, 0);
  // The new edge is the short diagonal 2-3.
  bool has_23 = false;
  for (const Face& f : m.faces)
    for (int k = 0; k < 3; ++k) has_23 |= (f[k] == 2 && f[(k + 1) % 3] == 3) || (f[k] == 3 && f[(k + 1) % 3] == 2);
  EXPECT_TRUE(has_23);
}

TEST(FlipSlivers, FoldedEdgeIsLeftAlone) {
  TriangleMesh m = rhombus_pyramid(1.0);  // the two top faces meet at ~67 degrees from flat
  const auto before = m.faces;
  EXPECT_EQ(flip_slivers(m), 0);
  EXPECT_EQ(m.faces, before);
}

}  // namespace
}  // namespace foldkit
