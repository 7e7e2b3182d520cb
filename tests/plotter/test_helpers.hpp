// Shared by the plotter tests: paths to test data and the presets in templates/.
#pragma once

#include <string>

#include "foldkit/io/atomic_file.hpp"
#include "foldkit/plotter/layout_document.hpp"
#include "foldkit/plotter/material.hpp"

namespace foldkit::plotter::test {

inline std::string data(const std::string& rel) { return std::string(FOLDKIT_TEST_DATA) + "/" + rel; }
inline std::string templates() { return std::string(FOLDKIT_SOURCE_DIR) + "/templates"; }
inline Material material(const std::string& name) { return load_material(templates(), name); }
inline LayoutDocument two_pieces() { return read_layout_file(data("layout/two-pieces.layout.json")); }

}  // namespace foldkit::plotter::test
