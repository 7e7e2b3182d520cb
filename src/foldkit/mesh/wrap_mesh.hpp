// Repair by wrapping: CGAL's 3D Alpha Wrapping (CGAL::alpha_wrap_3) shrink-wraps any triangle
// soup — several parts, open borders, non-manifold edges, self-intersections — into a closed,
// 2-manifold, intersection-free surface that lies between `offset` and about `offset` + alpha
// outside the input. Parts inside the outer surface vanish; holes narrower than about alpha
// close; the colours, named parts and textures of the nearest input face carry over.
#pragma once

#include "foldkit/mesh/triangle_mesh.hpp"
#include "foldkit/progress.hpp"

namespace foldkit {

struct WrapOptions {
  // alpha (the carving ball's size) as a fraction of the bounding-box diagonal; 0 = automatic:
  // 3 % for a 200-face target, scaled by sqrt(200 / target_faces) (the wrap then has ~20x the
  // faces the simplification keeps), clamped to 0.6 %..10 %, and raised to seal the widest open
  // border (its loop's extent x 1.2, at most 5 %: wider openings are lined rather than sealed, since
  // sealing them would blur the whole shape) so that a cut-open organ is closed, not lined.
  double relative_alpha = 0;
  // offset as a fraction of the diagonal; 0 = automatic: alpha / 20.
  double relative_offset = 0;
  int target_faces = 200;  // the face count the wrap is simplified to afterwards (sets alpha)
};

struct WrapResult {
  TriangleMesh mesh;  // closed, 2-manifold, no self-intersection; attributes carried over
  double alpha_mm = 0, offset_mm = 0;
  double widest_border_mm = 0;  // extent of the widest open border loop of the input (0: none)
  int textured_faces = 0, texture_dropped_faces = 0;
};

// `mesh` in mm (any triangle soup; repair_mesh first is not needed but makes borders findable).
// Throws InputError when the input has no faces or the wrap comes out empty.
WrapResult wrap_mesh(const TriangleMesh& mesh, const WrapOptions& options = {}, const ProgressCallback& progress = {});

}  // namespace foldkit
