// From what a file holds to the mesh a net is folded from, for every command that folds: weld
// and orient (repair_mesh), choose the part (select_part), wrap what is not a closed,
// intersection-free 2-manifold (wrap_mesh, per RepairMode), simplify to the target face count
// without self-intersections (simplify_mesh), and check the result: closed, oriented,
// 2-manifold, no crossing faces. The stage every other stage trusts its input to have passed.
//
//   raw TriangleMesh --repair_mesh--> welded --select_part--> part
//     --(closed, 1 shell, no crossings ? keep : wrap_mesh)--> shell
//     --simplify_mesh(target_faces)--> mesh   (+ notes, shape error, verdicts)
#pragma once

#include <string>
#include <vector>

#include "foldkit/mesh/find_self_intersections.hpp"
#include "foldkit/mesh/prepare_mesh.hpp"
#include "foldkit/mesh/select_part.hpp"
#include "foldkit/mesh/shape_distance.hpp"
#include "foldkit/mesh/simplify_mesh.hpp"
#include "foldkit/mesh/triangle_mesh.hpp"
#include "foldkit/mesh/wrap_mesh.hpp"
#include "foldkit/progress.hpp"

namespace foldkit {

// --repair: what to do with a mesh that is not one closed, intersection-free 2-manifold.
enum class RepairMode {
  Auto,  // keep a closed, intersection-free 2-manifold of one shell as it is; wrap anything else
  Wrap,  // always wrap
  None,  // refuse anything else, naming the defect
};
RepairMode repair_mode_from_string(const std::string& s);  // "auto" | "wrap" | "none"; UsageError otherwise
std::string to_string(RepairMode mode);

struct PrepareOptions {
  RepairMode repair = RepairMode::Auto;
  std::string
      part;  // select_part's selector: "" (default, see resolve_part_selector), all, largest, an index or a name
  int target_faces = 0;  // simplify to this many faces when there are more; 0 = keep the count
  RepairOptions weld;
  WrapOptions wrap;          // wrap.target_faces is taken from target_faces when that is set
  SimplifyOptions simplify;  // simplify.target_faces is taken from target_faces
};

struct PreparedModel {
  TriangleMesh mesh;                      // closed, oriented, 2-manifold, no self-intersection
  MeshReport input;                       // the whole file after welding (what `info` reports)
  std::vector<int> parts;                 // the parts chosen (1-based, as `info` lists them)
  int part_count = 0;                     // parts in the file
  MeshReport part;                        // the chosen part(s) before wrapping
  long long part_self_intersections = 0;  // crossing face pairs of the chosen part(s)
  bool wrapped = false;
  WrapResult wrap;  // alpha, offset, border width (mesh moved into `mesh`)
  bool simplified = false;
  bool reached_target = true;      // false: the simplification stopped above target_faces
  double min_angle_deg = 0;        // of `mesh`
  ShapeDistance shape_error;       // `mesh` against the chosen part(s); zero when nothing changed
  std::vector<std::string> notes;  // one line each: what was chosen / done, for the user
};

// Throws InputError naming `where` when the mesh cannot be prepared (RepairMode::None and a
// defect, with today's messages; a self-intersecting result is refused with "no net can fold
// into a mesh that intersects itself"), UsageError for a bad part selector.
PreparedModel prepare_model(const TriangleMesh& raw, const std::string& where, const PrepareOptions& options = {},
                            const ProgressCallback& progress = {});

// The selector `prepare_model` uses for `selector` ("" or "default" resolved: "all" for one
// part; "largest" when the largest part is closed and hides the others inside its volume (an
// outer surface around inner parts: its bounding box holds theirs within 5 % of the diagonal,
// and their vertices have winding number 1 in it); otherwise "all", which a wrap then sees
// only from outside), with the note saying so.
// `parts` = list_parts(welded).
std::string resolve_part_selector(const TriangleMesh& welded, const std::vector<PartInfo>& parts,
                                  const std::string& selector, std::string* note = nullptr);

// The refusal every folding stage applies to a mesh it is handed (net files made elsewhere,
// meshes from the library): throws InputError naming `where` when `mesh` intersects itself.
void require_no_self_intersections(const TriangleMesh& mesh, const std::string& where);

}  // namespace foldkit
