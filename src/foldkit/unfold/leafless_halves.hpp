// Two-piece nets whose cut edges have no leaf: the cut is one cycle through every vertex.
//
// On a smooth surface (a sphere, a finely tessellated organ) almost no vertex has the angular
// defect a leaf of the cut edges needs for a glue tab (slit_leaves.hpp), and a cut tree always
// has leaves. Cut edges with no leaf need a cycle, so at least two pieces; with two pieces they
// are exactly a Hamiltonian cycle of the mesh's edges, like the seam of a tennis ball. Every
// vertex then lies on the cycle, so each half is a triangulated disk with no inner vertex and
// its faces' adjacency is a tree: the two halves are a forest the search can take as it is.
// Splitting such a net into more pieces later (to fit the page) cuts creases whose ends already
// lie on the cycle, so it never makes a leaf either.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "foldkit/mesh/mesh_topology.hpp"
#include "foldkit/mesh/triangle_mesh.hpp"

namespace foldkit {

// Whether the mesh can have such a cut at all: a closed triangle mesh with no handle (2V - 4
// faces, as a sphere's triangulation has). A torus has none: its halves could not be disks.
bool can_cut_into_leafless_halves(const TriangleMesh& mesh);

// The faces `in_half` marks `side` as a breadth-first tree (into `parent`, the first such face
// its root); false unless it reaches all of them across exactly one edge each (a disk whose
// faces' adjacency is a tree, as each leafless half is). The other entries of `parent` stay.
bool link_half(const MeshTopology& topo, const std::vector<char>& in_half, char side, std::vector<int>& parent);

// A random such forest (parent per face, -1 at the two roots), grown as one half from a random
// face: each step glues on a face across the half's boundary whose third vertex is not yet in
// it, until the half holds every vertex; the other half is the rest. Tries up to `attempts`
// random growths (one can strand a vertex); empty when all fail or the mesh is not a sphere.
std::vector<int> leafless_halves(const TriangleMesh& mesh, const MeshTopology& topo, std::mt19937_64& rng,
                                 int attempts = 8);

}  // namespace foldkit
