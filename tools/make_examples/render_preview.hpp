// A PNG contact sheet of meshes (front and side view each, orthographic, flat-shaded, edges
// drawn) so a person can judge at a glance whether the generated organs look like organs.
#pragma once

#include <string>
#include <vector>

#include "polyhedra.hpp"

namespace foldkit::examples {

// Writes the sheet to `png_path` (atomically). Throws OutputError on failure.
void render_preview(const std::vector<NamedMesh>& meshes, const std::string& png_path);

}  // namespace foldkit::examples
