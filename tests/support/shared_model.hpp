// A model of ../shared/models simplified for a test: the organs the search tests run on.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "foldkit/mesh/load_mesh.hpp"
#include "foldkit/mesh/prepare_mesh.hpp"
#include "foldkit/mesh/simplify_mesh.hpp"

namespace foldkit::test {

// `relative` under FOLDKIT_SHARED_MODELS (e.g. "organs/kidney_left.obj"), welded and closed as
// the CLI prepares it and simplified to `faces`; nullopt when the file is not there (the test
// then skips: GTEST_SKIP must be called from the test itself).
inline std::optional<TriangleMesh> simplified_shared_model(const std::string& relative, int faces) {
  const std::string path = std::string(FOLDKIT_SHARED_MODELS) + "/" + relative;
  if (!std::filesystem::exists(path)) return std::nullopt;
  SimplifyOptions so;
  so.target_faces = faces;
  return simplify_mesh(prepare_closed_mesh(load_mesh(path), path), so).mesh;
}

}  // namespace foldkit::test
