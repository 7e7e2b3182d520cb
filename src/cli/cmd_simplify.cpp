// `foldkit simplify MODEL --faces N -o OUT`: decimate to a papercraft-sized face count and
// write the result (OBJ, OFF, PLY or STL by extension) atomically.
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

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

namespace foldkit::cli {

namespace {

struct SimplifyArgs {
  std::string model, output;
  std::string unit = "auto";
  int faces = 0;
  double min_angle = 10.0;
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
  const bool colors = mesh.face_colors.size() == mesh.faces.size() && (ext == ".off" || ext == ".ply");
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
  const TriangleMesh raw = load_mesh(args.model, load);
  const TriangleMesh closed = prepare_closed_mesh(raw, args.model);
  const auto t1 = std::chrono::steady_clock::now();
  SimplifyOptions opt;
  opt.target_faces = args.faces;
  opt.min_angle_deg = args.min_angle;
  const SimplifyResult res = simplify_mesh(closed, opt, stderr_progress(ctx));
  const auto t2 = std::chrono::steady_clock::now();
  write_mesh_file(res.mesh, args.output);
  const MeshReport r = analyze_mesh(res.mesh);
  std::printf("input:     %d faces (%d after repair)\n", raw.num_faces(), closed.num_faces());
  std::printf("output:    %d faces, %d vertices -> %s\n", res.mesh.num_faces(), res.mesh.num_vertices(),
              args.output.c_str());
  std::printf("closed:    %s, genus %d, %d components\n", r.closed_manifold ? "yes" : "no", r.genus,
              r.components);
  std::printf("min angle: %.2f deg\n", res.min_angle_deg);
  if (!res.reached_target)
    std::printf("note:      no further collapse kept the mesh valid; stopped above %d faces\n", args.faces);
  std::printf("time:      load+repair %.1f ms, simplify %.1f ms\n",
              std::chrono::duration<double, std::milli>(t1 - t0).count(),
              std::chrono::duration<double, std::milli>(t2 - t1).count());
}

const CommandRegistrar registrar(20, [](CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<SimplifyArgs>();
  CLI::App* cmd = app.add_subcommand("simplify", "Decimate a closed mesh to a target face count");
  cmd->add_option("MODEL", args->model, "mesh file (.obj .off .ply .stl .gltf .glb)")->required();
  cmd->add_option("--faces", args->faces, "target number of triangles")->required();
  cmd->add_option("-o,--output", args->output, "output mesh (.obj .off .ply .stl)")->required();
  cmd->add_option("--unit", args->unit, "model unit: auto, mm, cm, m or in (default auto: m for glTF/GLB, mm otherwise)")
      ->check(CLI::IsMember({"auto", "mm", "cm", "m", "in"}));
  cmd->add_option("--min-angle", args->min_angle, "avoid triangle angles below this, in degrees (default 10)")
      ->check(CLI::Range(0.0, 59.0));
  CommandContext* c = &ctx;
  cmd->callback([args, c] { run_simplify(*args, *c); });
});

}  // namespace

}  // namespace foldkit::cli
