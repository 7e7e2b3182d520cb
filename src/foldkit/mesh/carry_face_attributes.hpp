// Attributes of a remeshed surface (simplified or wrapped) taken from the input it replaces:
// each output face gets the source face, colour, named part and texture of the input surface
// nearest to it.
#pragma once

#include "foldkit/mesh/triangle_mesh.hpp"

namespace foldkit {

struct CarriedAttributes {
  // Textured input: faces of the output that kept a texture, and those that could not (they
  // straddle a texture seam) and show their average texture colour instead (also a warning).
  int textured_faces = 0, texture_dropped_faces = 0;
};

// Fills out.source_face (composed with the input's own map), face_colors, face_group /
// group_names and textures / face_texture / face_uvs from `in`, plus in.name and in.warnings.
// `out` must lie on or near the surface of `in` (its vertices on it or within a small offset).
CarriedAttributes carry_face_attributes(const TriangleMesh& in, TriangleMesh& out);

}  // namespace foldkit
