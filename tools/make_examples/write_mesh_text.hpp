// OBJ and OFF text for the example meshes. Written here rather than through a mesh library's
// writer because the files are committed and compared byte for byte: fixed 3-decimal (micron)
// coordinates and a provenance comment keep them stable and diffable.
#pragma once

#include <string>

#include "foldkit/mesh/triangle_mesh.hpp"

namespace foldkit::examples {

// `comment` lines are written as '#' comments at the top of an OBJ file (not OFF, see .cpp).
std::string obj_text(const TriangleMesh& mesh, const std::string& comment);
std::string off_text(const TriangleMesh& mesh, const std::string& comment);

}  // namespace foldkit::examples
