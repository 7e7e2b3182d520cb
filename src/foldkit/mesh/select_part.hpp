// The parts of a model: its connected components (of the repaired, welded mesh), named after the
// file's own parts (glTF node/mesh names, OBJ o/g names), and the choice of which to fold
// (`foldkit info` lists them; commands with --part fold one or several).
#pragma once

#include <string>
#include <vector>

#include "foldkit/mesh/triangle_mesh.hpp"

namespace foldkit {

struct PartInfo {
  int index = 0;     // 1-based, as `foldkit info` prints it; file order (see list_parts)
  std::string name;  // "kidney capsule", "cortex #2", or "part 3" when the file names none
  int faces = 0;
  bool closed = false;  // a closed oriented 2-manifold on its own
  double area_mm2 = 0;
  int boundary_edges = 0;
  int non_manifold_edges = 0;
};

// One entry per connected component (faces joined by shared edges, as split_components and
// MeshReport::component_faces count them), in file order: part 1 holds the first face of the
// file, part 2 the first face not in part 1, and so on, so the indices match the component order
// of `analyze_mesh` and stay the same whatever the sizes. A part's name is the group name most
// of its faces carry (ties: the group that comes first in the file); a name that repeats is
// suffixed " #2", " #3" from its second part on; "part N" when the file has no names.
std::vector<PartInfo> list_parts(const TriangleMesh& repaired);

struct PartSelection {
  TriangleMesh mesh;        // the chosen parts' faces in file order, every per-face attribute kept
  std::vector<int> chosen;  // 1-based indices of the chosen parts, ascending
  std::string note;         // what a user should know about the choice; empty when nothing to say
};

// `selector`: "" or "default" ("all" when the mesh is one part, otherwise "largest" with a note
// saying so), "all", "largest" (by area; ties: the lower index), a 1-based index, or a name
// (case-insensitive): a part's full name ("cortex #2") picks that part, a group name ("cortex")
// every part of that group. Throws UsageError listing the parts for an unknown name or index.
PartSelection select_part(const TriangleMesh& repaired, const std::string& selector);

}  // namespace foldkit
