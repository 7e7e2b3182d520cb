// Textured faces on the sheets: a tetrahedron with a 2x2 checker texture (written by the test
// beside its glTF), through the net file and the layout, rendered to PNG; the pixel at a point
// of a face shows the checker cell its texture coordinate falls in. SVG embeds the image once.
#include <cairo.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "foldkit/layout/layout_net.hpp"
#include "foldkit/mesh/load_mesh.hpp"
#include "foldkit/mesh/mesh_topology.hpp"
#include "foldkit/mesh/prepare_mesh.hpp"
#include "foldkit/net/build_net.hpp"
#include "foldkit/net/net_file.hpp"
#include "foldkit/net/spanning_tree.hpp"
#include "foldkit/render/render_layout.hpp"
#include "textured_gltf.hpp"

namespace foldkit {
namespace {

namespace fs = std::filesystem;

struct Dir {
  fs::path path;
  Dir() {
    std::random_device rd;
    path = fs::temp_directory_path() / ("foldkit-texture-render-" + std::to_string(rd()));
    fs::create_directories(path);
  }
  ~Dir() { fs::remove_all(path); }
};

void write(const fs::path& p, const std::string& s) {
  std::ofstream out(p, std::ios::binary);
  out << s;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The checker tetrahedron's net (BFS tree), written to a net file and read back.
Net checker_net(const Dir& dir, std::uint64_t seed) {
  const std::string png = test::encode_png(16, 16, test::checker_rgba(8, test::checker_colours()));
  write(dir.path / "checker.png", png);
  write(dir.path / "tetra.gltf", test::textured_tetra_gltf("checker.png"));
  TriangleMesh mesh = prepare_closed_mesh(load_mesh((dir.path / "tetra.gltf").string()), "tetra");
  const MeshTopology topo = build_topology(mesh, "tetra");
  SpanningTreeOptions so;
  so.kind = TreeKind::Random;
  so.seed = seed;
  const Net net = build_net(mesh, topo, spanning_tree(mesh, topo, so));
  const fs::path file = dir.path / "tetra.net.json";
  write_net_file(file.string(), net);
  return read_net_file(file.string());
}

TEST(TextureRender, NetFileKeepsTexturesAndUvs) {
  Dir dir;
  const std::string png = test::encode_png(16, 16, test::checker_rgba(8, test::checker_colours()));
  write(dir.path / "checker.png", png);
  write(dir.path / "tetra.gltf", test::textured_tetra_gltf("checker.png", "", false, "[1,0.5,1,1]"));
  const TriangleMesh mesh = prepare_closed_mesh(load_mesh((dir.path / "tetra.gltf").string()), "tetra");
  const MeshTopology topo = build_topology(mesh, "tetra");
  const Net net = build_net(mesh, topo, spanning_tree(mesh, topo, {}));
  write_net_file((dir.path / "n.json").string(), net);
  const Net back = read_net_file((dir.path / "n.json").string());
  ASSERT_TRUE(back.mesh.has_texture());
  EXPECT_TRUE(back.mesh.warnings.empty());
  EXPECT_EQ(back.mesh.textures[0]->rgba, net.mesh.textures[0]->rgba);  // factor baked in again
  EXPECT_EQ(back.mesh.textures[0]->wrap, Texture::Wrap::ClampToEdge);
  EXPECT_EQ(back.mesh.face_texture, net.mesh.face_texture);
  for (int f = 0; f < net.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) EXPECT_LT(norm(back.mesh.face_uvs[f][k] - net.mesh.face_uvs[f][k]), 1e-9);

  // A net file without the fields still reads (older files), and a corrupt image only warns.
  std::string text = slurp(dir.path / "n.json");
  const auto at = text.find("\"data\": \"") + 9;
  text.replace(at, 8, "AAAAAAAA");
  write(dir.path / "bad.json", text);
  const Net bad = read_net_file((dir.path / "bad.json").string());
  EXPECT_FALSE(bad.mesh.has_texture());
  ASSERT_EQ(bad.mesh.warnings.size(), 1u);
  EXPECT_EQ(bad.mesh.face_colors.size(), 4u);
}

std::array<double, 3> pixel(cairo_surface_t* s, double x_mm, double y_mm, double dpi) {
  const int x = static_cast<int>(x_mm * dpi / 25.4), y = static_cast<int>(y_mm * dpi / 25.4);
  const unsigned char* d = cairo_image_surface_get_data(s);
  const auto v = *reinterpret_cast<const std::uint32_t*>(d + y * cairo_image_surface_get_stride(s) + 4 * x);
  return {double((v >> 16) & 255), double((v >> 8) & 255), double(v & 255)};
}

TEST(TextureRender, PngShowsTheCheckerCellsWhereTheUvsPutThem) {
  for (std::uint64_t seed : {1, 2, 3}) {
    Dir dir;
    const Net net = checker_net(dir, seed);
    ASSERT_TRUE(net.mesh.has_texture());
    const LayoutResult L = layout_net(net);
    ASSERT_EQ(L.face_texture.size(), 4u);
    RenderOptions ro;
    ro.color_faces = true;
    ro.dpi = 100;
    const std::string out = (dir.path / "sheet.png").string();
    render_layout(L, ro, out);
    cairo_surface_t* s = cairo_image_surface_create_from_png(out.c_str());
    ASSERT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
    int checked = 0;
    for (int f = 0; f < 4; ++f) {
      if (L.face_page[f] != 0) continue;
      for (int k = 0; k < 3; ++k) {
        // A point near corner k, clear of the edges (labels and lines sit along the edges).
        const double w[3] = {k == 0 ? 0.7 : 0.15, k == 1 ? 0.7 : 0.15, k == 2 ? 0.7 : 0.15};
        Vec2 p{0, 0}, uv{0, 0};
        for (int j = 0; j < 3; ++j) p = p + w[j] * L.face_points[f][j], uv = uv + w[j] * L.face_uvs[f][j];
        const int cell = (uv.y >= 0.5 ? 2 : 0) + (uv.x >= 0.5 ? 1 : 0);
        const auto got = pixel(s, p.x, p.y, ro.dpi);
        // Nearest of the four checker colours.
        int nearest = -1;
        double best = 1e9;
        for (int c = 0; c < 4; ++c) {
          double d = 0;
          for (int j = 0; j < 3; ++j) d += std::abs(got[j] - test::checker_colours()[c][j]);
          if (d < best) best = d, nearest = c;
        }
        EXPECT_EQ(nearest, cell) << "seed " << seed << " face " << f << " corner " << k << " uv " << uv.x << "," << uv.y
                                 << " pixel " << got[0] << "," << got[1] << "," << got[2];
        EXPECT_LT(best, 60) << "seed " << seed << " face " << f << " corner " << k;
        ++checked;
      }
    }
    cairo_surface_destroy(s);
    EXPECT_GE(checked, 6);
    // --no-color: line art only, no checker colour anywhere near the faces.
    ro.color_faces = false;
    render_layout(L, ro, out);
    s = cairo_image_surface_create_from_png(out.c_str());
    const Vec2 c = (1.0 / 3) * (L.face_points[1][0] + L.face_points[1][1] + L.face_points[1][2]);
    const auto white = pixel(s, c.x, c.y, ro.dpi);
    EXPECT_GT(white[0] + white[1] + white[2], 3 * 240.0);
    cairo_surface_destroy(s);
  }
}

TEST(TextureRender, SvgEmbedsTheImageOncePerPageAndPatternsPerFace) {
  Dir dir;
  const Net net = checker_net(dir, 1);
  const LayoutResult L = layout_net(net);
  RenderOptions ro;
  ro.color_faces = true;
  const std::string out = (dir.path / "sheet.svg").string();
  render_layout(L, ro, out);
  const std::string svg = slurp(out);
  auto count = [&](const std::string& needle) {
    int n = 0;
    for (auto at = svg.find(needle); at != std::string::npos; at = svg.find(needle, at + 1)) ++n;
    return n;
  };
  int on_page = 0;
  for (int f = 0; f < 4; ++f) on_page += L.face_page[f] == 0;
  EXPECT_EQ(count("<image "), 1);
  EXPECT_EQ(count("data:image/png;base64,"), 1);
  EXPECT_EQ(count("<pattern "), on_page);
  EXPECT_EQ(count("fill=\"url(#face-texture"), on_page);
  // Transforms only inside the patterns: none on any drawn path or group.
  EXPECT_EQ(count(" transform="), 0);
  EXPECT_EQ(count("patternTransform="), on_page);
}

}  // namespace
}  // namespace foldkit
