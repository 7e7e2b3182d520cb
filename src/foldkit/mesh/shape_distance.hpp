// How far a remeshed surface (simplified or wrapped) strays from the one it replaces: one-sided
// and symmetric Hausdorff distances, estimated by CGAL's approximate_Hausdorff_distance (points
// sampled on one surface, exact closest points on the other through an AABB tree), as fractions
// of the reference's bounding-box diagonal.
#pragma once

#include <cstdint>

#include "foldkit/mesh/triangle_mesh.hpp"

namespace foldkit {

struct ShapeDistanceOptions {
  int samples = 4000;      // points sampled on each surface (spread by area)
  std::uint32_t seed = 1;  // CGAL's sampler is random: fixed seed, same figures every run
};

struct ShapeDistance {
  double to_reference = 0;    // max over the result's points of the distance to the reference
  double from_reference = 0;  // max over the reference's points of the distance to the result
  double symmetric = 0;       // the larger of the two
  double diagonal_mm = 0;     // the reference's bounding-box diagonal the fractions are of
};

// Both meshes in mm; `reference` is the input, `result` what replaced it. Any triangle meshes
// (the reference may be open or non-manifold); empty meshes give zeros.
ShapeDistance shape_distance(const TriangleMesh& result, const TriangleMesh& reference,
                             const ShapeDistanceOptions& options = {});

}  // namespace foldkit
