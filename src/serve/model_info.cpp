#include "serve/model_info.hpp"

#include <algorithm>

#include "foldkit/mesh/describe_model.hpp"

namespace foldkit::serve {

// The same analysis and fields as `foldkit info --json` (describe_model), plus the sentence on
// its "folding:" line.
nlohmann::json model_info_json(const std::string& path, const std::string& display_name) {
  const ModelDescription d = describe_model(path);  // unit auto: the upload keeps its extension
  nlohmann::json j = description_json(d, display_name);
  j["folding"] = folding_sentence(d, "repair");
  return j;
}

nlohmann::json model_mesh_json(const std::string& path, int max_faces) {
  const TriangleMesh mesh = repair_mesh(load_mesh(path, LoadOptions{}));
  const int faces = std::min<int>(mesh.num_faces(), max_faces);
  std::vector<float> positions;
  positions.reserve(mesh.vertices.size() * 3);
  for (const Vec3& v : mesh.vertices) {
    positions.push_back(static_cast<float>(v.x));
    positions.push_back(static_cast<float>(v.y));
    positions.push_back(static_cast<float>(v.z));
  }
  std::vector<int> indices;
  indices.reserve(static_cast<std::size_t>(faces) * 3);
  for (int f = 0; f < faces; ++f)
    for (int k = 0; k < 3; ++k) indices.push_back(mesh.faces[f][k]);
  nlohmann::json j = {{"positions", positions}, {"indices", indices}, {"truncated", faces < mesh.num_faces()}};
  if (mesh.face_colors.size() == mesh.faces.size()) {
    std::vector<float> colors;
    for (int f = 0; f < faces; ++f) {
      colors.push_back(mesh.face_colors[f].r);
      colors.push_back(mesh.face_colors[f].g);
      colors.push_back(mesh.face_colors[f].b);
    }
    j["colors"] = colors;
  }
  return j;
}

}  // namespace foldkit::serve
