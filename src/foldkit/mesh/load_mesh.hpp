// Reading models: OBJ, OFF, PLY, STL through OpenMesh; glTF 2.0 (.gltf, .glb) through tinygltf.
#pragma once

#include <cstddef>
#include <string>

#include "foldkit/mesh/decode_image.hpp"
#include "foldkit/mesh/triangle_mesh.hpp"

namespace foldkit {

struct LoadOptions {
  // Millimetres per model unit (--unit mm=1, cm=10, m=1000, in=25.4); 0 = "auto": the format's
  // own unit, metres for glTF/GLB (the glTF specification's unit), millimetres for the others.
  double unit_mm = 0;
  std::size_t max_file_bytes = std::size_t(512) << 20;  // refuse larger files
  int max_faces = 5'000'000;                            // refuse absurd counts
  int max_vertices = 15'000'000;                        // refuse absurd counts
  int max_node_depth = 64;                              // glTF: deepest node nesting accepted
  int max_node_instances = 100'000;                     // glTF: most node visits (a DAG can repeat subtrees)
  // glTF base-colour textures: decoded unless false; an image over these limits, corrupt or
  // missing leaves its faces in the material colour with a warning in TriangleMesh::warnings.
  bool load_textures = true;
  ImageLimits texture_limits;               // per image: 8192 a side, 64 Mpx
  double max_texture_pixels_total = 128e6;  // all images of a model together (4 bytes each)
};

// Loads every triangle of the model (polygons triangulated, glTF node transforms applied),
// scaled to mm, as a raw triangle soup or indexed mesh exactly as the file has it (no welding).
// Throws InputError naming the file and the problem.
TriangleMesh load_mesh(const std::string& path, const LoadOptions& options = {});

// The same from bytes already in memory (fuzz targets, tests). `format` is the lower-case
// extension without dot ("obj", "off", "ply", "stl", "gltf", "glb"); `where` names the input in
// messages; external glTF files are looked up in `base_dir` only (empty: refused).
TriangleMesh load_mesh_from_memory(const std::string& bytes, const std::string& format, const std::string& where,
                                   const LoadOptions& options = {}, const std::string& base_dir = "");

// Millimetres per unit for "mm", "cm", "m", "in", and 0 for "auto" (LoadOptions::unit_mm's
// "by format"); throws UsageError otherwise.
double unit_to_mm(const std::string& unit);

// The scale load_mesh applies for `unit_mm` (0: auto) to a file named `path` (or a bare format
// such as "glb"): `unit_mm` itself, or for auto 1000 for .gltf/.glb and 1 for every other format.
double resolve_unit_mm(double unit_mm, const std::string& path_or_format);

// "mm", "cm", "m", "in" for those scales, else the number of millimetres (for messages).
std::string unit_name(double unit_mm);

}  // namespace foldkit
