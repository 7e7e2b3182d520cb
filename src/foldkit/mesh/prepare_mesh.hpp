// Repair and validation: weld coincident vertices, drop zero-area triangles, and check for a
// closed, oriented 2-manifold; split into connected components.
#pragma once

#include <string>
#include <vector>

#include "foldkit/mesh/triangle_mesh.hpp"

namespace foldkit {

struct RepairOptions {
  double weld_tolerance_relative = 1e-7;  // weld distance as a fraction of the bounding-box diagonal
  double min_area_relative = 1e-14;       // drop triangles with area below this x diagonal^2
};

// What `foldkit info` reports about any mesh it can read, open ones included.
struct MeshReport {
  int vertices = 0, faces = 0, edges = 0;
  int components = 0;
  int boundary_edges = 0;
  int non_manifold_edges = 0;        // edges in more than two faces
  int inconsistent_edges = 0;        // edges whose two faces wind the same way
  int non_manifold_vertices = 0;     // vertices where separate surface sheets touch (bow-ties)
  int degenerate_faces = 0;          // faces that repeat a vertex
  int genus = -1;                    // sum over components; -1 when not closed manifold
  std::vector<int> component_genus;  // per component (order of split_components); -1 if open
  std::vector<int> component_faces;  // faces per component
  bool closed_manifold = false;
  double area_mm2 = 0, volume_mm3 = 0;
  Vec3 bbox_min, bbox_max;
  int welded_vertices = 0, dropped_faces = 0;  // what repair did
  int reoriented_faces = 0;                    // faces flipped to agree with their neighbours
  int flipped_components = 0;                  // closed components turned inside out (negative volume)
  std::string first_problem;                   // e.g. "boundary edge 12-40 at face 7"; empty when fine
};

// Welds and drops degenerate faces (keeping face_colors/source_face in step), without failing.
TriangleMesh repair_mesh(const TriangleMesh& mesh, const RepairOptions& options = {}, MeshReport* report = nullptr);

MeshReport analyze_mesh(const TriangleMesh& mesh);

// The box around the vertices the faces use (unused vertices do not count); zeros when there
// are no faces.
void bounding_box(const TriangleMesh& mesh, Vec3& lo, Vec3& hi);

// repair_mesh + require a closed oriented 2-manifold: throws InputError naming `where`, the
// defect counts and the first offending vertex/edge otherwise.
TriangleMesh prepare_closed_mesh(const TriangleMesh& mesh, const std::string& where, const RepairOptions& options = {});

// The connected components as separate meshes (vertices re-indexed, colours/source map kept).
std::vector<TriangleMesh> split_components(const TriangleMesh& mesh);

}  // namespace foldkit
