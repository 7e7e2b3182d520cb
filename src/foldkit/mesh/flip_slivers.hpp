// Edge flips that raise a simplified mesh's smallest angles where the surface is nearly flat:
// a sliver next to a fat neighbour across a flat edge becomes two fair triangles. A flip keeps
// the vertices, so the shape moves by at most the quad's tiny fold; one that would make faces
// cross (tested exactly afterwards) is undone.
#pragma once

#include "foldkit/mesh/triangle_mesh.hpp"

namespace foldkit {

struct FlipOptions {
  double max_fold_deg = 12;  // only flip edges whose two faces meet at most this far from flat
  double min_gain_deg = 1;   // a flip must raise the pair's smallest angle by at least this
  int max_passes = 8;
};

// `mesh`: closed oriented 2-manifold without self-intersections; stays so. Per-face attributes
// are not kept (simplify_mesh carries them afterwards). Returns the number of flips kept.
int flip_slivers(TriangleMesh& mesh, const FlipOptions& options = {});

}  // namespace foldkit
