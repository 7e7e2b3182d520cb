// The geometry kit: the five platonic solids (triangulated), the founding paper's L-shape
// (three cubes in an L, 28 triangles), its star (a stellated octahedron, 24 triangles) and
// stand-ins for its moneybox (a 48-face box with a coin slot) and fish (96 faces).
#pragma once

#include <string>
#include <vector>

#include "foldkit/mesh/triangle_mesh.hpp"

namespace foldkit::examples {

struct NamedMesh {
  std::string name;   // file stem
  TriangleMesh mesh;  // closed, CCW from outside, mm
};

std::vector<NamedMesh> geometry_solids();

}  // namespace foldkit::examples
