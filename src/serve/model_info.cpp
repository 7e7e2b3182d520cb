#include "serve/model_info.hpp"

#include <algorithm>
#include <chrono>

#include "foldkit/mesh/find_self_intersections.hpp"
#include "foldkit/mesh/load_mesh.hpp"
#include "foldkit/mesh/prepare_mesh.hpp"
#include "foldkit/mesh/prepare_model.hpp"
#include "foldkit/mesh/select_part.hpp"

namespace foldkit::serve {

// The same analysis and field names as src/cli/cmd_info.cpp (its --json branch), so scripts can
// read either; the CLI prints, this returns.
nlohmann::json model_info_json(const std::string& path, const std::string& display_name) {
  LoadOptions load;  // unit auto: m for glTF/GLB, mm otherwise (the upload keeps its extension)
  const auto t0 = std::chrono::steady_clock::now();
  const TriangleMesh raw = load_mesh(path, load);
  const auto t1 = std::chrono::steady_clock::now();
  MeshReport r;
  const TriangleMesh repaired = repair_mesh(raw, RepairOptions{}, &r);
  const auto t2 = std::chrono::steady_clock::now();
  const std::vector<PartInfo> parts = list_parts(repaired);
  const SelfIntersections crossings = find_self_intersections(repaired);
  const PartSelection default_part =
      repaired.faces.empty() ? PartSelection{} : select_part(repaired, resolve_part_selector(repaired, parts, ""));
  const MeshReport part_report = analyze_mesh(default_part.mesh);
  const long long part_crossings = default_part.chosen.size() == parts.size()
                                       ? crossings.pairs
                                       : find_self_intersections(default_part.mesh).pairs;
  const bool keeps = part_report.closed_manifold && part_report.components == 1 && part_crossings == 0;
  std::string folding = keeps ? "kept as it is (one closed, intersection-free 2-manifold)"
                              : "wrapped into one closed shell (repair auto; repair none refuses it)";
  if (default_part.chosen.size() != parts.size()) folding = "the largest part (it encloses the others) " + folding;
  else if (parts.size() > 1) folding = "all parts together " + folding;
  const double unit_mm = resolve_unit_mm(load.unit_mm, path);
  const Vec3 size = r.bbox_max - r.bbox_min;

  nlohmann::json j;
  j["file"] = display_name;
  j["unit"] = unit_name(unit_mm);
  j["unit_mm"] = unit_mm;
  j["unit_auto"] = true;
  j["file_vertices"] = raw.num_vertices();
  j["file_faces"] = raw.num_faces();
  j["vertices"] = r.vertices;
  j["faces"] = r.faces;
  j["edges"] = r.edges;
  j["components"] = r.components;
  j["component_faces"] = r.component_faces;
  j["component_genus"] = r.component_genus;
  j["genus"] = r.genus;
  j["closed"] = r.closed_manifold;
  j["boundary_edges"] = r.boundary_edges;
  j["non_manifold_edges"] = r.non_manifold_edges;
  j["inconsistent_edges"] = r.inconsistent_edges;
  j["non_manifold_vertices"] = r.non_manifold_vertices;
  j["first_problem"] = r.first_problem;
  j["self_intersections"] = crossings.pairs;
  j["self_intersections_capped"] = crossings.count_capped;
  j["first_self_intersections"] = crossings.first;
  j["repair_auto"] = keeps ? "keep" : "wrap";
  j["folding"] = folding;  // the sentence `foldkit info` prints on its "folding:" line
  j["default_part"] = default_part.chosen;
  j["bbox_size_mm"] = {size.x, size.y, size.z};
  j["area_mm2"] = r.area_mm2;
  j["volume_mm3"] = r.volume_mm3;
  j["has_colors"] = !raw.face_colors.empty();
  j["parts"] = nlohmann::json::array();
  for (const PartInfo& p : parts)
    j["parts"].push_back({{"index", p.index},
                          {"name", p.name},
                          {"faces", p.faces},
                          {"closed", p.closed},
                          {"area_mm2", p.area_mm2},
                          {"boundary_edges", p.boundary_edges},
                          {"non_manifold_edges", p.non_manifold_edges}});
  j["repair"] = {{"welded_vertices", r.welded_vertices},
                 {"dropped_faces", r.dropped_faces},
                 {"reoriented_faces", r.reoriented_faces},
                 {"flipped_components", r.flipped_components}};
  j["load_ms"] = std::chrono::duration<double, std::milli>(t1 - t0).count();
  j["repair_ms"] = std::chrono::duration<double, std::milli>(t2 - t1).count();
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
