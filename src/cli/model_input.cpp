#include "model_input.hpp"

#include <filesystem>

#include "foldkit/mesh/load_mesh.hpp"
#include "foldkit/mesh/prepare_mesh.hpp"

namespace foldkit::cli {

TriangleMesh load_closed_model(const std::string& path, const std::string& unit) {
  LoadOptions lo;
  lo.unit_mm = unit_to_mm(unit);
  TriangleMesh mesh = prepare_closed_mesh(load_mesh(path, lo), path);
  mesh.name = model_name(path);
  return mesh;
}

std::string model_name(const std::string& path) { return std::filesystem::path(path).stem().string(); }

}  // namespace foldkit::cli
