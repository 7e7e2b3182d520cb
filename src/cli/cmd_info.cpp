// `foldkit info MODEL`: what the mesh is (counts, components, genus, holes, size), the unit it
// was read in, its parts (components, named after the file's parts) and what repair did. Works
// on open and broken-topology meshes: it reports, it does not refuse.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "command_registry.hpp"
#include "foldkit/mesh/load_mesh.hpp"
#include "foldkit/mesh/prepare_mesh.hpp"
#include "foldkit/mesh/find_self_intersections.hpp"
#include "foldkit/mesh/prepare_model.hpp"
#include "foldkit/mesh/select_part.hpp"

namespace foldkit::cli {

namespace {

struct InfoArgs {
  std::string model;
  std::string unit = "auto";
  bool json = false;
};

// One line per part: index, name, faces, closed or its defects (the first 40; --json has all).
void print_parts(const std::vector<PartInfo>& parts) {
  std::printf("parts:       %zu (connected components; --part NAME|INDEX of the folding commands)\n", parts.size());
  const std::size_t shown = std::min<std::size_t>(parts.size(), 40);
  for (std::size_t i = 0; i < shown; ++i) {
    const PartInfo& p = parts[i];
    std::string state;
    if (p.closed) {
      state = "closed";
    } else {
      state = "open";
      if (p.boundary_edges) state += ", " + std::to_string(p.boundary_edges) + " boundary edges";
      if (p.non_manifold_edges) state += ", " + std::to_string(p.non_manifold_edges) + " non-manifold edges";
      if (!p.boundary_edges && !p.non_manifold_edges) state += " (non-manifold vertex or inconsistent winding)";
    }
    std::printf("  %3d  %-36s %8d faces  %s\n", p.index, p.name.c_str(), p.faces, state.c_str());
  }
  if (parts.size() > shown) std::printf("  ... and %zu more (--json lists every part)\n", parts.size() - shown);
}

void run_info(const InfoArgs& args) {
  LoadOptions load;
  load.unit_mm = unit_to_mm(args.unit);
  const auto t0 = std::chrono::steady_clock::now();
  const TriangleMesh raw = load_mesh(args.model, load);
  const auto t1 = std::chrono::steady_clock::now();
  MeshReport r;
  const TriangleMesh repaired = repair_mesh(raw, RepairOptions{}, &r);
  const auto t2 = std::chrono::steady_clock::now();
  const std::vector<PartInfo> parts = list_parts(repaired);
  // Crossing faces (exact; any mesh), and what the folding commands' --repair auto will do.
  const SelfIntersections crossings = find_self_intersections(repaired);
  const PartSelection default_part =
      repaired.faces.empty() ? PartSelection{} : select_part(repaired, resolve_part_selector(repaired, parts, ""));
  const MeshReport part_report = analyze_mesh(default_part.mesh);
  const long long part_crossings = default_part.chosen.size() == parts.size() ? crossings.pairs
                                                                               : find_self_intersections(default_part.mesh).pairs;
  const bool keeps = part_report.closed_manifold && part_report.components == 1 && part_crossings == 0;
  std::string folding = keeps ? "kept as it is (one closed, intersection-free 2-manifold)"
                              : "wrapped into one closed shell (--repair auto; --repair none refuses it)";
  if (default_part.chosen.size() != parts.size()) folding = "the largest part (it encloses the others) " + folding;
  else if (parts.size() > 1) folding = "all parts together " + folding;
  const double unit_mm = resolve_unit_mm(load.unit_mm, args.model);
  const bool unit_auto = load.unit_mm == 0;
  const double load_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  const double repair_ms = std::chrono::duration<double, std::milli>(t2 - t1).count();
  const Vec3 size = r.bbox_max - r.bbox_min;

  if (args.json) {
    nlohmann::json j;
    j["file"] = args.model;
    j["unit"] = unit_name(unit_mm);
    j["unit_mm"] = unit_mm;
    j["unit_auto"] = unit_auto;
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
    j["load_ms"] = load_ms;
    j["repair_ms"] = repair_ms;
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::printf("file:        %s\n", args.model.c_str());
  if (unit_auto)
    std::printf("unit:        %s (the format's unit%s; --unit to change)\n", unit_name(unit_mm).c_str(),
                unit_mm == 1000 ? ": glTF is in metres" : "");
  else
    std::printf("unit:        %s (--unit)\n", unit_name(unit_mm).c_str());
  std::printf("read:        %d vertices, %d triangles%s\n", raw.num_vertices(), raw.num_faces(),
              raw.face_colors.empty() ? "" : " (with colours)");
  std::printf("repair:      welded %d vertices, dropped %d faces, reoriented %d faces, turned %d "
              "components outward\n",
              r.welded_vertices, r.dropped_faces, r.reoriented_faces, r.flipped_components);
  std::printf("mesh:        %d vertices, %d faces, %d edges\n", r.vertices, r.faces, r.edges);
  std::printf("components:  %d\n", r.components);
  std::printf("closed:      %s\n", r.closed_manifold ? "yes (oriented 2-manifold)" : "no");
  if (r.closed_manifold) {
    std::printf("genus:       %d", r.genus);
    if (r.components > 1) {
      std::printf(" (per component:");
      for (int g : r.component_genus) std::printf(" %d", g);
      std::printf(")");
    }
    std::printf("\n");
  }
  std::printf("boundary edges:      %d\n", r.boundary_edges);
  std::printf("non-manifold edges:  %d\n", r.non_manifold_edges);
  if (r.inconsistent_edges) std::printf("inconsistent edges:  %d\n", r.inconsistent_edges);
  if (r.non_manifold_vertices) std::printf("non-manifold vertices: %d\n", r.non_manifold_vertices);
  if (!r.first_problem.empty()) std::printf("first problem: %s\n", r.first_problem.c_str());
  std::printf("self-intersections:  %s\n", crossings.pairs == 0 ? "none" : describe_self_intersections(crossings).c_str());
  std::printf("size:        %.3f x %.3f x %.3f mm\n", size.x, size.y, size.z);
  std::printf("area:        %.3f mm^2\n", r.area_mm2);
  if (r.closed_manifold) std::printf("volume:      %.3f mm^3\n", r.volume_mm3);
  print_parts(parts);
  std::printf("folding:     %s\n", folding.c_str());
  std::printf("time:        load %.1f ms, repair %.1f ms\n", load_ms, repair_ms);
}

const CommandRegistrar registrar(10, [](CLI::App& app, CommandContext&) {
  auto args = std::make_shared<InfoArgs>();
  CLI::App* cmd = app.add_subcommand("info", "Describe a model: counts, parts, genus, holes, self-intersections, size, what repair will do");
  cmd->add_option("MODEL", args->model, "mesh file (.obj .off .ply .stl .gltf .glb)")->required();
  cmd->add_flag("--json", args->json, "print the report as JSON");
  cmd->add_option("--unit", args->unit, "model unit: auto, mm, cm, m or in (default auto: m for glTF/GLB, mm otherwise)")
      ->check(CLI::IsMember({"auto", "mm", "cm", "m", "in"}));
  cmd->callback([args] { run_info(*args); });
});

}  // namespace

}  // namespace foldkit::cli
