// glTF 2.0 (.gltf with external or embedded buffers, .glb) through tinygltf: every triangle of
// the default scene with node transforms applied. Internal to load_mesh.
#pragma once

#include <string>

#include "foldkit/mesh/load_mesh.hpp"

namespace foldkit {

// `bytes` is the .gltf JSON or the .glb container; external URIs resolve inside `base_dir`
// only (empty: every external URI is refused). Units are not applied here.
TriangleMesh load_gltf(const std::string& bytes, const std::string& where, const std::string& base_dir,
                       const LoadOptions& options);

}  // namespace foldkit
