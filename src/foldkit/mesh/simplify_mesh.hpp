// Simplification to a target face count by quadric edge-collapse decimation, keeping the mesh
// closed and 2-manifold, avoiding slivers and flipped faces.
#pragma once

#include <vector>

#include "foldkit/mesh/triangle_mesh.hpp"
#include "foldkit/progress.hpp"

namespace foldkit {

struct SimplifyOptions {
  int target_faces = 200;          // stop at or just below this many faces
  double min_angle_deg = 10.0;     // refuse collapses that create smaller triangle angles, where possible
};

struct SimplifyResult {
  TriangleMesh mesh;               // closed 2-manifold; source_face maps to the input's faces
  int input_faces = 0;
  double min_angle_deg = 0;        // smallest triangle angle of the result
  bool reached_target = false;     // false when no further collapse kept the mesh valid
  // Textured input: faces of the result that kept a texture, and those that could not (they
  // straddle a texture seam) and show their average texture colour instead (also a warning).
  int textured_faces = 0, texture_dropped_faces = 0;
};

// `mesh` must be a closed 2-manifold (prepare_closed_mesh). Meshes at or below the target are
// returned unchanged.
SimplifyResult simplify_mesh(const TriangleMesh& mesh, const SimplifyOptions& options = {},
                             const ProgressCallback& progress = {});

}  // namespace foldkit
