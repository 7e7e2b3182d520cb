// Simplification to a target face count by quadric edge-collapse decimation, keeping the mesh
// closed, 2-manifold and free of self-intersections, avoiding slivers and flipped faces.
#pragma once

#include <vector>

#include "foldkit/mesh/shape_distance.hpp"
#include "foldkit/mesh/triangle_mesh.hpp"
#include "foldkit/progress.hpp"

namespace foldkit {

struct SimplifyOptions {
  int target_faces = 200;           // stop at or just below this many faces
  double min_angle_deg = 10.0;      // refuse collapses that create smaller triangle angles, where possible
  bool measure_shape_error = true;  // fill SimplifyResult::shape_error (a fraction of a second)
  ShapeDistanceOptions shape_error_options;
};

struct SimplifyResult {
  TriangleMesh mesh;  // closed 2-manifold; source_face maps to the input's faces
  int input_faces = 0;
  double min_angle_deg = 0;     // smallest triangle angle of the result
  bool reached_target = false;  // false when no further collapse kept the mesh valid and
                                // free of self-intersections (the count it stopped at is mesh's)
  ShapeDistance shape_error;    // Hausdorff distances to the input (fractions of its diagonal)
  // Textured input: faces of the result that kept a texture, and those that could not (they
  // straddle a texture seam) and show their average texture colour instead (also a warning).
  int textured_faces = 0, texture_dropped_faces = 0;
};

// `mesh` must be a closed 2-manifold (prepare_closed_mesh) that does not intersect itself
// (InputError otherwise: wrap it first, see wrap_mesh.hpp). Every collapse that would make two
// faces cross is refused, and the result is checked again (closed, 2-manifold, no crossing face
// pair, exact predicates) before it is returned. Meshes at or below the target are returned
// unchanged.
SimplifyResult simplify_mesh(const TriangleMesh& mesh, const SimplifyOptions& options = {},
                             const ProgressCallback& progress = {});

}  // namespace foldkit
