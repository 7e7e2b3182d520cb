// `foldkit simplify MODEL --faces N -o OUT`: decimate to a papercraft-sized face count and
// write the result (OBJ, OFF, PLY or STL by extension) atomically.
// OpenMesh's colour properties value-initialise VectorT<unsigned char, 3>, whose default
// constructor leaves it uninitialised; GCC 12 reports that (-Wmaybe-uninitialized) from inside
// the library's headers. Harmless here: every colour is written before it is read.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#pragma GCC diagnostic pop

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>

#include "command_registry.hpp"
#include "foldkit/error.hpp"
#include "foldkit/io/atomic_file.hpp"
#include "foldkit/mesh/load_mesh.hpp"
#include "foldkit/mesh/prepare_mesh.hpp"
#include "foldkit/mesh/simplify_mesh.hpp"
#include "foldkit/mesh/prepare_model.hpp"
#include "foldkit/render/draw_mesh_view.hpp"
#include "model_input.hpp"
#include <nlohmann/json.hpp>

namespace foldkit::cli {

namespace {

struct SimplifyArgs {
  std::string model, output;
  std::string unit = "auto";
  int faces = 0;
  double min_angle = SimplifyOptions{}.min_angle_deg;  // the library's default
  bool json = false;
  std::string preview;
  ModelPrepArgs prep;
};

struct WriteTraits : public OpenMesh::DefaultTraits {
  typedef OpenMesh::Vec3d Point;
  FaceAttributes(OpenMesh::Attributes::Color);
};
using WriteMesh = OpenMesh::TriMesh_ArrayKernelT<WriteTraits>;

void write_mesh_file(const TriangleMesh& mesh, const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext != ".obj" && ext != ".off" && ext != ".ply" && ext != ".stl")
    throw UsageError("output " + path + ": extension must be .obj, .off, .ply or .stl");
  WriteMesh m;
  std::vector<WriteMesh::VertexHandle> vh;
  for (const Vec3& p : mesh.vertices) vh.push_back(m.add_vertex(WriteMesh::Point(p.x, p.y, p.z)));
  for (const Face& f : mesh.faces) m.add_face(vh[f[0]], vh[f[1]], vh[f[2]]);
  OpenMesh::IO::Options opt;
  // Face colours go into PLY only: OpenMesh 9 writes OFF face colours under a "COFF" header
  // (which means vertex colours) and its OFF reader misaligns on them either way, so a coloured
  // OFF would not read back.
  const bool colors = mesh.face_colors.size() == mesh.faces.size() && ext == ".ply";
  if (colors) {
    opt += OpenMesh::IO::Options::FaceColor;
    int i = 0;
    for (auto f : m.faces()) {
      const Color& c = mesh.face_colors[i++];
      auto to8 = [](float v) { return static_cast<unsigned char>(std::clamp(v, 0.f, 1.f) * 255.f + 0.5f); };
      m.set_color(f, WriteMesh::Color(to8(c.r), to8(c.g), to8(c.b)));
    }
  }
  if (ext == ".stl") opt += OpenMesh::IO::Options::Binary;
  // Into memory first: OpenMesh's file writer reports success even when the disk is full, so
  // the bytes go to disk through write_file_atomic, which checks every write.
  std::ostringstream bytes(std::ios::out | std::ios::binary);
  if (!OpenMesh::IO::write_mesh(m, bytes, ext, opt, 10)) throw OutputError(path, "OpenMesh could not write the mesh");
  write_file_atomic(path, bytes.str());
}

void run_simplify(const SimplifyArgs& args, const CommandContext& ctx) {
  if (args.faces < 4) throw UsageError("--faces must be at least 4");
  LoadOptions load;
  load.unit_mm = unit_to_mm(args.unit);
  const auto t0 = std::chrono::steady_clock::now();
  TriangleMesh raw = load_mesh(args.model, load);
  raw.name = model_name(args.model);
  PrepareOptions po = prepare_options(args.prep, args.faces);
  po.simplify.min_angle_deg = args.min_angle;
  const PreparedModel res = prepare_model(raw, args.model, po, args.json ? ProgressCallback{} : stderr_progress(ctx));
  const auto t1 = std::chrono::steady_clock::now();
  write_mesh_file(res.mesh, args.output);
  if (!args.preview.empty()) {
    // The model as the file has it beside the mesh that will be folded, at one scale.
    const TriangleMesh input = repair_mesh(raw);
    char before[160], after[160];
    std::snprintf(before, sizeof before, "input: %d faces, %d part%s", raw.num_faces(), res.part_count,
                  res.part_count == 1 ? "" : "s");
    std::snprintf(after, sizeof after, "%s%d faces, Hausdorff %.1f %%", res.wrapped ? "wrapped, " : "",
                  res.mesh.num_faces(), 100 * res.shape_error.symmetric);
    MeshViewOptions dense, sparse;
    dense.edges = input.num_faces() <= 3000;
    write_mesh_views_png(args.preview, {&input, &res.mesh}, {before, after}, {dense, sparse});
  }
  const MeshReport r = analyze_mesh(res.mesh);
  const double ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  if (args.json) {
    const nlohmann::json j = {{"model", args.model},
                              {"output", args.output},
                              {"input_faces", raw.num_faces()},
                              {"faces_after_repair", res.input.faces},
                              {"parts_in_file", res.part_count},
                              {"parts_folded", res.parts},
                              {"repair", args.prep.repair},
                              {"wrapped", res.wrapped},
                              {"wrap_alpha_mm", res.wrap.alpha_mm},
                              {"wrap_offset_mm", res.wrap.offset_mm},
                              {"faces", res.mesh.num_faces()},
                              {"vertices", res.mesh.num_vertices()},
                              {"target_faces", args.faces},
                              {"reached_target", res.reached_target},
                              {"closed_manifold", r.closed_manifold},
                              {"genus", r.genus},
                              {"components", r.components},
                              {"self_intersections", 0},  // prepare_model refuses a result with any
                              {"min_angle_deg", res.min_angle_deg},
                              {"hausdorff",
                               {{"to_input", res.shape_error.to_reference},
                                {"from_input", res.shape_error.from_reference},
                                {"symmetric", res.shape_error.symmetric},
                                {"diagonal_mm", res.shape_error.diagonal_mm}}},
                              {"notes", res.notes},
                              {"milliseconds", ms}};
    std::printf("%s\n", j.dump(2).c_str());
    return;
  }
  for (const std::string& note : res.notes) std::printf("note:      %s\n", note.c_str());
  std::printf("input:     %d faces (%d after repair)\n", raw.num_faces(), res.input.faces);
  std::printf("output:    %d faces, %d vertices -> %s\n", res.mesh.num_faces(), res.mesh.num_vertices(),
              args.output.c_str());
  std::printf("closed:    %s, genus %d, %d components, no self-intersection\n", r.closed_manifold ? "yes" : "no",
              r.genus, r.components);
  std::printf("min angle: %.2f deg\n", res.min_angle_deg);
  std::printf(
      "shape:     Hausdorff distance %.3f %% of the diagonal (%.3f %% to the input, %.3f %% from it; "
      "diagonal %.1f mm)\n",
      100 * res.shape_error.symmetric, 100 * res.shape_error.to_reference, 100 * res.shape_error.from_reference,
      res.shape_error.diagonal_mm);
  std::printf("time:      %.1f ms\n", ms);
}

const CommandRegistrar registrar(20, [](CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<SimplifyArgs>();
  CLI::App* cmd = app.add_subcommand("simplify",
                                     "Decimate a model to a target face count (closed, 2-manifold, never "
                                     "self-intersecting; wraps broken models first)");
  cmd->add_option("MODEL", args->model, "mesh file (.obj .off .ply .stl .gltf .glb)")->required();
  cmd->add_option("--faces", args->faces, "target number of triangles")->required();
  cmd->add_option("-o,--output", args->output, "output mesh (.obj .off .ply .stl)")->required();
  cmd->add_option("--unit", args->unit,
                  "model unit: auto, mm, cm, m or in (default auto: m for glTF/GLB, mm otherwise)")
      ->check(CLI::IsMember({"auto", "mm", "cm", "m", "in"}));
  cmd->add_option("--min-angle", args->min_angle, "avoid triangle angles below this, in degrees (default 10)")
      ->check(CLI::Range(0.0, 59.0));
  cmd->add_flag("--json", args->json, "print the result as JSON");
  cmd->add_option("--preview", args->preview, "also draw the input beside the result into this PNG");
  add_model_prep_options(cmd, args->prep);
  CommandContext* c = &ctx;
  cmd->callback([args, c] { run_simplify(*args, *c); });
});

}  // namespace

}  // namespace foldkit::cli
