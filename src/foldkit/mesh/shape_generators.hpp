// Meshes made in code for benchmarks and tests: icospheres, subdivided boxes, a box with a coin
// slot (the paper's moneybox stand-in) and a fish-like lofted body with a tail fin.
#pragma once

#include "foldkit/mesh/triangle_mesh.hpp"

namespace foldkit {

// Icosahedron subdivided `levels` times and projected on a sphere: 20 * 4^levels faces.
TriangleMesh make_icosphere(int levels, double radius_mm = 50);

// Box of the given size, each side a grid of n x n squares split into 2 triangles
// (12 n^2 faces; n = 2 gives the 48-face box of the benchmarks).
TriangleMesh make_grid_box(int n, double sx = 60, double sy = 40, double sz = 30);

// A moneybox: a closed box sx x sy x sz with a coin slot — a rectangular well of
// slot_x x slot_y x slot_depth — sunk into the middle of its top. The side walls are split into
// `side_rows` rows of quads and the slot walls into `slot_rows`; bottom and slot floor are fans
// around their centre. 16 + 8 (side_rows + slot_rows) faces: the defaults give the 48-face box
// with a slot of the benchmarks (the paper's Moneybox-48 is not published; this has its size).
struct SlottedBoxOptions {
  double sx = 60, sy = 40, sz = 40;
  double slot_x = 36, slot_y = 8, slot_depth = 15;
  int side_rows = 3, slot_rows = 1;
};
TriangleMesh make_slotted_box(const SlottedBoxOptions& options = {});

// A fish: a body lofted through elliptical cross-sections along x (half-width, half-height per
// ring), closed by a point at the snout and one at the tail; the last rings are tall and thin
// so the tail end forms a caudal fin. 2 * segments * rings faces: the defaults (6 rings of 8)
// give 96, the size of the paper's Fish-96 (whose mesh is not published).
struct FishOptions {
  int segments = 8;        // vertices per ring
  double length_mm = 100;  // snout to tail tip
};
TriangleMesh make_fish(const FishOptions& options = {});

}  // namespace foldkit
