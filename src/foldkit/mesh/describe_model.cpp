#include "foldkit/mesh/describe_model.hpp"

#include <chrono>

#include "foldkit/mesh/prepare_model.hpp"

namespace foldkit {

ModelDescription describe_model(const std::string& path, const LoadOptions& load) {
  ModelDescription d;
  const auto t0 = std::chrono::steady_clock::now();
  const TriangleMesh raw = load_mesh(path, load);
  const auto t1 = std::chrono::steady_clock::now();
  const TriangleMesh repaired = repair_mesh(raw, RepairOptions{}, &d.report);
  const auto t2 = std::chrono::steady_clock::now();
  d.unit_mm = resolve_unit_mm(load.unit_mm, path);
  d.unit_auto = load.unit_mm == 0;
  d.file_vertices = raw.num_vertices();
  d.file_faces = raw.num_faces();
  d.has_colors = !raw.face_colors.empty();
  d.parts = list_parts(repaired);
  // Crossing faces (exact; any mesh), and what the folding commands' repair auto will do.
  d.crossings = find_self_intersections(repaired);
  const PartSelection part =
      repaired.faces.empty() ? PartSelection{} : select_part(repaired, resolve_part_selector(repaired, d.parts, ""));
  d.default_part = part.chosen;
  d.whole_model = part.chosen.size() == d.parts.size();
  const MeshReport part_report = analyze_mesh(part.mesh);
  const long long part_crossings = d.whole_model ? d.crossings.pairs : find_self_intersections(part.mesh).pairs;
  d.keeps = part_report.closed_manifold && part_report.components == 1 && part_crossings == 0;
  d.load_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  d.repair_ms = std::chrono::duration<double, std::milli>(t2 - t1).count();
  return d;
}

std::string folding_sentence(const ModelDescription& d, const std::string& repair_option) {
  std::string folding =
      d.keeps ? "kept as it is (one closed, intersection-free 2-manifold)"
              : "wrapped into one closed shell (" + repair_option + " auto; " + repair_option + " none refuses it)";
  if (!d.whole_model) folding = "the largest part (it encloses the others) " + folding;
  else if (d.parts.size() > 1) folding = "all parts together " + folding;
  return folding;
}

nlohmann::json description_json(const ModelDescription& d, const std::string& file) {
  const MeshReport& r = d.report;
  const Vec3 size = r.bbox_max - r.bbox_min;
  nlohmann::json j;
  j["file"] = file;
  j["unit"] = unit_name(d.unit_mm);
  j["unit_mm"] = d.unit_mm;
  j["unit_auto"] = d.unit_auto;
  j["file_vertices"] = d.file_vertices;
  j["file_faces"] = d.file_faces;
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
  j["self_intersections"] = d.crossings.pairs;
  j["self_intersections_capped"] = d.crossings.count_capped;
  j["first_self_intersections"] = d.crossings.first;
  j["repair_auto"] = d.keeps ? "keep" : "wrap";
  j["default_part"] = d.default_part;
  j["bbox_size_mm"] = {size.x, size.y, size.z};
  j["area_mm2"] = r.area_mm2;
  j["volume_mm3"] = r.volume_mm3;
  j["has_colors"] = d.has_colors;
  j["parts"] = nlohmann::json::array();
  for (const PartInfo& p : d.parts)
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
  j["load_ms"] = d.load_ms;
  j["repair_ms"] = d.repair_ms;
  return j;
}

}  // namespace foldkit
