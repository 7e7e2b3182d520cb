// Local overlaps at hyperbolic vertices (the δ1 term of the genetic unfolder's fitness, Xi et
// al. 2016): a mesh vertex whose angle sum exceeds 2π cannot be flattened with only one cut
// edge around it — its uncut fan would have to cover more than a full turn in the plane.
#pragma once

#include <vector>

#include "foldkit/mesh/mesh_topology.hpp"

namespace foldkit {

struct HyperbolicVertices {
  std::vector<int> vertices;            // mesh vertices with angle sum > 2π (+ tolerance)
  std::vector<std::vector<int>> edges;  // for each of them, its incident mesh edges
};

// Angle sums above 2π + `tolerance_rad` count as hyperbolic.
HyperbolicVertices find_hyperbolic_vertices(const TriangleMesh& mesh, const MeshTopology& topo,
                                            double tolerance_rad = 1e-9);

// Number of hyperbolic vertices with fewer than two cut edges; `is_crease[e]` marks the creases
// (every other edge is cut).
int count_local_overlaps(const HyperbolicVertices& hv, const std::vector<char>& is_crease);

}  // namespace foldkit
