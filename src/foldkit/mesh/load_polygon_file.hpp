// OBJ, OFF, PLY and STL through OpenMesh's readers, collected as a raw polygon soup and
// triangulated. Internal to load_mesh.
#pragma once

#include <string>

#include "foldkit/mesh/load_mesh.hpp"

namespace foldkit {

// `format` is "obj", "off", "ply" or "stl". Units are not applied here.
TriangleMesh load_polygon_file(const std::string& bytes, const std::string& format, const std::string& where,
                               const LoadOptions& options);

}  // namespace foldkit
