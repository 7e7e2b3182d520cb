// Small meshes for the learn tests: a regular tetrahedron built in code, and shared models.
#pragma once

#include <cmath>
#include <string>

#include "foldkit/mesh/load_mesh.hpp"
#include "foldkit/mesh/prepare_mesh.hpp"
#include "foldkit/mesh/triangle_mesh.hpp"

namespace foldkit::testing_models {

// Regular tetrahedron with edge length 2*sqrt(2) (corners of a cube of side 2), outward CCW.
inline TriangleMesh tetrahedron() {
  TriangleMesh m;
  m.vertices = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  m.faces = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  m.name = "tetrahedron";
  return m;
}

inline TriangleMesh shared_model(const std::string& rel) {
  const std::string path = std::string(FOLDKIT_SHARED_MODELS) + "/" + rel;
  return prepare_closed_mesh(load_mesh(path), path);
}

}  // namespace foldkit::testing_models
