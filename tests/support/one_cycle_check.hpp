// A hand check of leafless halves (leafless_halves.hpp), shared by their tests: two trees whose
// cut edges form one cycle through every vertex.
#pragma once

#include <gtest/gtest.h>

#include <vector>

#include "foldkit/mesh/mesh_topology.hpp"
#include "foldkit/mesh/triangle_mesh.hpp"

namespace foldkit::test {

// Checks `parent` by hand: a forest of two trees over the dual graph whose cut edges (the mesh
// edges no parent link crosses) meet every vertex exactly twice and form one connected cycle.
inline void expect_one_cycle_through_every_vertex(const TriangleMesh& mesh, const MeshTopology& topo,
                                                  const std::vector<int>& parent) {
  const int n = static_cast<int>(parent.size());
  ASSERT_EQ(n, static_cast<int>(mesh.faces.size()));
  int roots = 0;
  for (int f = 0; f < n; ++f) {
    roots += parent[f] < 0;
    int up = f, steps = 0;
    while (parent[up] >= 0 && steps <= n) up = parent[up], ++steps;
    ASSERT_LE(steps, n) << "a parent cycle through face " << f;
  }
  EXPECT_EQ(roots, 2);
  std::vector<int> cut_degree(mesh.vertices.size(), 0);
  std::vector<std::vector<int>> cut_neighbours(mesh.vertices.size());
  int cut_edges = 0;
  for (const MeshEdge& e : topo.edges) {
    if (parent[e.f0] == e.f1 || parent[e.f1] == e.f0) continue;  // a crease
    ++cut_edges;
    ++cut_degree[e.v0], ++cut_degree[e.v1];
    cut_neighbours[e.v0].push_back(e.v1);
    cut_neighbours[e.v1].push_back(e.v0);
  }
  for (std::size_t v = 0; v < cut_degree.size(); ++v) ASSERT_EQ(cut_degree[v], 2) << "vertex " << v;
  EXPECT_EQ(cut_edges, static_cast<int>(mesh.vertices.size()));
  // Walk the cycle from vertex 0: it must come back having visited every vertex.
  int previous = -1, at = 0, length = 0;
  do {
    const int next = cut_neighbours[at][0] != previous ? cut_neighbours[at][0] : cut_neighbours[at][1];
    previous = at, at = next, ++length;
  } while (at != 0 && length <= cut_edges);
  EXPECT_EQ(length, static_cast<int>(mesh.vertices.size()));
}

}  // namespace foldkit::test
