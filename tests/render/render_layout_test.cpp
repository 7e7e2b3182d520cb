// Rendering real layouts: PDF with the DejaVu font embedded, SVG in millimetres, PNG at a dpi.
#include "foldkit/render/render_layout.hpp"

#include <cairo.h>
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "foldkit/error.hpp"
#include "foldkit/layout/layout_net.hpp"
#include "test_nets.hpp"

namespace foldkit {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("foldkit-render-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string run(const std::string& cmd) {
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  if (!pipe) return out;
  std::array<char, 512> buf;
  while (fgets(buf.data(), buf.size(), pipe.get())) out += buf.data();
  return out;
}

LayoutResult octahedron_layout() { return layout_net(test::bfs_net("classic/octahedron.off")); }

LayoutResult split_layout() {
  const Net net = test::bfs_net("classic/sphere.off");
  LayoutOptions o;
  o.size = LayoutOptions::Size::Height;
  o.size_value = 150;
  return layout_net(net, o);
}

TEST(RenderLayout, PdfEmbedsDejaVuAndHasEveryPage) {
  TempDir dir;
  const LayoutResult L = split_layout();
  ASSERT_GT(L.pages.size(), 1u);
  const std::string pdf = (dir.path / "sheets.pdf").string();
  const auto files = render_layout(L, {}, pdf);
  ASSERT_EQ(files.size(), 1u);
  const std::string bytes = slurp(pdf);
  ASSERT_GT(bytes.size(), 1000u);
  EXPECT_EQ(bytes.rfind("%PDF", 0), 0u);
  if (std::system("command -v pdffonts >/dev/null 2>&1") != 0) GTEST_SKIP() << "pdffonts (poppler-utils) missing";
  const std::string fonts = run("pdffonts '" + pdf + "'");
  EXPECT_NE(fonts.find("DejaVuSans"), std::string::npos) << fonts;
  // Every listed font is embedded ("emb" column yes).
  std::istringstream lines(fonts);
  std::string line;
  int listed = 0;
  while (std::getline(lines, line)) {
    if (line.find("DejaVu") == std::string::npos) continue;
    ++listed;
    EXPECT_NE(line.find(" yes "), std::string::npos) << line;
  }
  EXPECT_GT(listed, 0);
  const std::string info = run("pdfinfo '" + pdf + "'");
  const auto at = info.find("Pages:");
  ASSERT_NE(at, std::string::npos) << info;
  EXPECT_EQ(std::stoul(info.substr(at + 6)), L.pages.size()) << info;
  EXPECT_NE(info.find("595.276 x 841.89 pts (A4)"), std::string::npos) << info;
  // Nothing left behind by the atomic write.
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir.path)) entries += e.is_regular_file();
  EXPECT_EQ(entries, 1);
}

TEST(RenderLayout, SvgPagesInMillimetres) {
  TempDir dir;
  const LayoutResult L = split_layout();
  const std::string svg = (dir.path / "sheets.svg").string();
  const auto files = render_layout(L, {}, svg);
  ASSERT_EQ(files.size(), L.pages.size());
  EXPECT_EQ(files[0], svg);
  EXPECT_EQ(files[1], (dir.path / "sheets-2.svg").string());
  for (const auto& f : files) {
    const std::string text = slurp(f);
    EXPECT_NE(text.find("<svg"), std::string::npos);
    EXPECT_NE(text.find("width=\"210mm\" height=\"297mm\" viewBox=\"0 0 210 297\""), std::string::npos);
  }
}

TEST(RenderLayout, PngAtTheAskedDpi) {
  TempDir dir;
  const LayoutResult L = octahedron_layout();
  const std::string png = (dir.path / "sheet.png").string();
  RenderOptions o;
  o.dpi = 100;
  render_layout(L, o, png);
  const std::string bytes = slurp(png);
  ASSERT_GT(bytes.size(), 24u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(bytes[at]) << 24) | (static_cast<unsigned char>(bytes[at + 1]) << 16) |
           (static_cast<unsigned char>(bytes[at + 2]) << 8) | static_cast<unsigned char>(bytes[at + 3]);
  };
  EXPECT_EQ(be32(16), 827u);   // ceil(210 mm / 25.4 * 100)
  EXPECT_EQ(be32(20), 1170u);  // ceil(297 mm / 25.4 * 100)
}

TEST(RenderLayout, RejectsUnknownExtensionsAndUnwritablePaths) {
  const LayoutResult L = octahedron_layout();
  EXPECT_THROW(render_layout(L, {}, "/tmp/sheet.docx"), UsageError);
  EXPECT_THROW(render_layout(L, {}, "/nonexistent-dir/sheet.pdf"), std::exception);
}

TEST(RenderLayout, ColorFillsFacesWithTheirColour) {
  TempDir dir;
  Net net = test::bfs_net("classic/octahedron.off");
  net.mesh.face_colors.assign(net.num_faces(), Color{1, 0, 0, 1});
  const LayoutResult L = layout_net(net);
  const std::string png = (dir.path / "c.png").string();
  RenderOptions o;
  o.dpi = 50;
  for (bool color : {false, true}) {
    o.color_faces = color;
    render_layout(L, o, png);
    cairo_surface_t* s = cairo_image_surface_create_from_png(png.c_str());
    ASSERT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
    cairo_surface_flush(s);
    // Sample the centroid of face 0, away from lines and labels near the edges.
    const auto& t = L.face_points[0];
    const double px = (t[0].x + t[1].x + t[2].x) / 3 * 50 / 25.4, py = (t[0].y + t[1].y + t[2].y) / 3 * 50 / 25.4;
    const unsigned char* data = cairo_image_surface_get_data(s);
    const int stride = cairo_image_surface_get_stride(s);
    const auto* pixel = reinterpret_cast<const uint32_t*>(data + static_cast<int>(py) * stride) + static_cast<int>(px);
    const uint32_t rgb = *pixel & 0xFFFFFF;
    EXPECT_EQ(rgb, color ? 0xFF0000u : 0xFFFFFFu) << std::hex << rgb;
    cairo_surface_destroy(s);
  }
}

TEST(PageFilePath, NumbersLaterPages) {
  EXPECT_EQ(page_file_path("out/a.svg", 0), "out/a.svg");
  EXPECT_EQ(page_file_path("out/a.svg", 2), "out/a-3.svg");
}

}  // namespace
}  // namespace foldkit
