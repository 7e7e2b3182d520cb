// The geometry kit: the five platonic solids (triangulated), the founding paper's L-shape
// (three cubes in an L, 28 triangles) and its star (a stellated octahedron, 24 triangles).
#pragma once

#include <string>
#include <vector>

#include "foldkit/mesh/triangle_mesh.hpp"

namespace foldkit::examples {

struct NamedMesh {
  std::string name;  // file stem
  TriangleMesh mesh; // closed, CCW from outside, mm
};

std::vector<NamedMesh> geometry_solids();

}  // namespace foldkit::examples
