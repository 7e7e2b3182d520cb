// `foldkit info MODEL`: what the mesh is (counts, components, genus, holes, size), the unit it
// was read in, its parts (components, named after the file's parts) and what repair did. Works
// on open and broken-topology meshes: it reports, it does not refuse.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>

#include "command_registry.hpp"
#include "foldkit/mesh/describe_model.hpp"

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
  const ModelDescription d = describe_model(args.model, load);
  if (args.json) {
    std::cout << description_json(d, args.model).dump(2) << "\n";
    return;
  }
  const MeshReport& r = d.report;
  const SelfIntersections& crossings = d.crossings;
  const double unit_mm = d.unit_mm;
  const Vec3 size = r.bbox_max - r.bbox_min;
  std::printf("file:        %s\n", args.model.c_str());
  if (d.unit_auto)
    std::printf("unit:        %s (the format's unit%s; --unit to change)\n", unit_name(unit_mm).c_str(),
                unit_mm == 1000 ? ": glTF is in metres" : "");
  else std::printf("unit:        %s (--unit)\n", unit_name(unit_mm).c_str());
  std::printf("read:        %d vertices, %d triangles%s\n", d.file_vertices, d.file_faces,
              d.has_colors ? " (with colours)" : "");
  std::printf(
      "repair:      welded %d vertices, dropped %d faces, reoriented %d faces, turned %d "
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
  std::printf("self-intersections:  %s\n",
              crossings.pairs == 0 ? "none" : describe_self_intersections(crossings).c_str());
  std::printf("size:        %.3f x %.3f x %.3f mm\n", size.x, size.y, size.z);
  std::printf("area:        %.3f mm^2\n", r.area_mm2);
  if (r.closed_manifold) std::printf("volume:      %.3f mm^3\n", r.volume_mm3);
  print_parts(d.parts);
  std::printf("folding:     %s\n", folding_sentence(d, "--repair").c_str());
  std::printf("time:        load %.1f ms, repair %.1f ms\n", d.load_ms, d.repair_ms);
}

const CommandRegistrar registrar(10, [](CLI::App& app, CommandContext&) {
  auto args = std::make_shared<InfoArgs>();
  CLI::App* cmd = app.add_subcommand(
      "info", "Describe a model: counts, parts, genus, holes, self-intersections, size, what repair will do");
  cmd->add_option("MODEL", args->model, "mesh file (.obj .off .ply .stl .gltf .glb)")->required();
  cmd->add_flag("--json", args->json, "print the report as JSON");
  cmd->add_option("--unit", args->unit,
                  "model unit: auto, mm, cm, m or in (default auto: m for glTF/GLB, mm otherwise)")
      ->check(CLI::IsMember({"auto", "mm", "cm", "m", "in"}));
  cmd->callback([args] { run_info(*args); });
});

}  // namespace

}  // namespace foldkit::cli
