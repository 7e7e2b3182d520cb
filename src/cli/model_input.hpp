// Shared CLI plumbing for commands that take a model file: --unit, loading, repair, and the
// closed-mesh requirement.
#pragma once

#include <string>

#include "foldkit/mesh/triangle_mesh.hpp"

namespace foldkit::cli {

// Loads MODEL scaled by `unit` ("mm", "cm", "m", "in"), repairs it and requires a closed
// oriented 2-manifold (throws InputError naming the file otherwise).
TriangleMesh load_closed_model(const std::string& path, const std::string& unit);

// The model name used in titles: the file stem.
std::string model_name(const std::string& path);

}  // namespace foldkit::cli
