// Base-colour textures: TEXCOORD_0 and the image of the material read from glTF (PNG through
// libpng, JPEG through libjpeg-turbo), kept in step through repair and simplification, and a
// broken or oversized image falling back to the material colour with a warning.
#include <gtest/gtest.h>
#include <jpeglib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "foldkit/error.hpp"
#include "foldkit/mesh/decode_image.hpp"
#include "foldkit/mesh/load_mesh.hpp"
#include "foldkit/mesh/prepare_mesh.hpp"
#include "foldkit/mesh/prepare_model.hpp"
#include "foldkit/mesh/simplify_mesh.hpp"
#include "foldkit/mesh/texture.hpp"
#include "mesh_test_support.hpp"
#include "textured_gltf.hpp"

namespace foldkit {
namespace {

namespace fs = std::filesystem;

std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::uint32_t be32(const std::string& b, std::size_t at) {
  return std::uint32_t(static_cast<unsigned char>(b[at])) << 24 |
         std::uint32_t(static_cast<unsigned char>(b[at + 1])) << 16 |
         std::uint32_t(static_cast<unsigned char>(b[at + 2])) << 8 | static_cast<unsigned char>(b[at + 3]);
}

std::string checker_png() { return test::encode_png(16, 16, test::checker_rgba(8, test::checker_colours())); }

// The tetrahedron files are written in mm (glTF's own unit, the default, is the metre).
LoadOptions in_mm() {
  LoadOptions o;
  o.unit_mm = 1;
  return o;
}
TriangleMesh load_tetra(const std::string& gltf, const std::string& image_name, const std::string& image_bytes,
                        const LoadOptions& o = in_mm()) {
  const fs::path dir = test::temp_dir("texture");
  if (!image_name.empty()) test::write_text(dir / image_name, image_bytes);
  test::write_text(dir / "tetra.gltf", gltf);
  TriangleMesh m = load_mesh((dir / "tetra.gltf").string(), o);
  fs::remove_all(dir);
  return m;
}

TEST(Texture, DuckHasUvsAndItsPngTexture) {
  const std::string png = slurp(test::model("gltf/Duck/glTF/DuckCM.png"));
  ASSERT_EQ(png.substr(1, 3), "PNG");
  const int w = static_cast<int>(be32(png, 16)), h = static_cast<int>(be32(png, 20));  // IHDR
  const TriangleMesh duck = load_mesh(test::model("gltf/Duck/glTF/Duck.gltf"));
  ASSERT_TRUE(duck.has_texture()) << (duck.warnings.empty() ? "" : duck.warnings[0]);
  EXPECT_TRUE(duck.warnings.empty());
  ASSERT_EQ(duck.textures.size(), 1u);
  EXPECT_EQ(duck.textures[0]->width, w);
  EXPECT_EQ(duck.textures[0]->height, h);
  EXPECT_EQ(duck.textures[0]->mime, "image/png");
  EXPECT_EQ(duck.textures[0]->encoded, png);
  ASSERT_EQ(duck.face_uvs.size(), duck.faces.size());
  for (std::size_t f = 0; f < duck.faces.size(); ++f) {
    EXPECT_EQ(duck.face_texture[f], 0);
    for (const Vec2& t : duck.face_uvs[f]) EXPECT_TRUE(std::isfinite(t.x) && std::isfinite(t.y));
  }
  // The same texture and coordinates from the .glb (image in a bufferView) and the data-URI file.
  for (const char* variant : {"gltf/Duck/glTF-Binary/Duck.glb", "gltf/Duck/glTF-Embedded/Duck.gltf"}) {
    const TriangleMesh other = load_mesh(test::model(variant));
    ASSERT_TRUE(other.has_texture()) << variant;
    EXPECT_EQ(other.textures[0]->rgba, duck.textures[0]->rgba) << variant;
    ASSERT_EQ(other.face_uvs.size(), duck.face_uvs.size());
    double worst = 0;
    for (std::size_t f = 0; f < duck.faces.size(); ++f)
      for (int k = 0; k < 3; ++k) worst = std::max(worst, norm(other.face_uvs[f][k] - duck.face_uvs[f][k]));
    EXPECT_LT(worst, 1e-6) << variant;
  }
  // Flat colours follow the texture: a duck is not one colour.
  float lo = 1, hi = 0;
  for (const Color& c : duck.face_colors) lo = std::min(lo, c.b), hi = std::max(hi, c.b);
  EXPECT_GT(hi - lo, 0.05);
  // With textures off the duck is the material colour only.
  LoadOptions off;
  off.load_textures = false;
  EXPECT_FALSE(load_mesh(test::model("gltf/Duck/glTF/Duck.gltf"), off).has_texture());
}

TEST(Texture, CheckerTetraFromAFileBesideIt) {
  const TriangleMesh m = load_tetra(test::textured_tetra_gltf("checker.png"), "checker.png", checker_png());
  ASSERT_TRUE(m.has_texture());
  EXPECT_EQ(m.textures[0]->width, 16);
  EXPECT_EQ(m.textures[0]->wrap, Texture::Wrap::ClampToEdge);
  const auto uvs = test::tetra_uvs();
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) EXPECT_LT(norm(m.face_uvs[f][k] - uvs[f][k]), 1e-6);
  // Face 1 lies inside the yellow cell: its flat colour is the cell's colour.
  const Color y = sample_texture(*m.textures[0], {0.75, 0.75});
  EXPECT_NEAR(m.face_colors[1].r, y.r, 1e-3);
  EXPECT_NEAR(m.face_colors[1].b, y.b, 1e-3);
  EXPECT_NEAR(y.r, srgb_to_linear(230 / 255.0), 1e-3);
}

TEST(Texture, BrokenImagesFallBackToTheMaterialColourWithAWarning) {
  const std::string png = checker_png();
  struct Case {
    const char* name;
    std::string uri, file, bytes;
  } cases[] = {
      {"truncated png", "checker.png", "checker.png", png.substr(0, 60)},
      {"corrupt png", "checker.png", "checker.png", png.substr(0, 40) + std::string(200, 'x')},
      {"not an image", "checker.png", "checker.png", "hello, I am text"},
      {"corrupt jpeg", "checker.jpg", "checker.jpg", std::string("\xFF\xD8\xFF\xE0", 4) + std::string(100, '\x01')},
      {"missing file", "checker.png", "", ""},
      {"escaping path", "../checker.png", "", ""},
      {"bad data uri", "data:image/png;base64," + test::b64(png.substr(0, 30)), "", ""},
  };
  for (const Case& c : cases) {
    const TriangleMesh m = load_tetra(test::textured_tetra_gltf(c.uri, "", false, "[0.5,0.25,1,1]"), c.file, c.bytes);
    EXPECT_FALSE(m.has_texture()) << c.name;
    ASSERT_FALSE(m.warnings.empty()) << c.name;
    EXPECT_NE(m.warnings[0].find("material colour"), std::string::npos) << c.name << ": " << m.warnings[0];
    ASSERT_EQ(m.face_colors.size(), 4u) << c.name;
    EXPECT_FLOAT_EQ(m.face_colors[0].r, 0.5f) << c.name;
    EXPECT_FLOAT_EQ(m.face_colors[0].g, 0.25f) << c.name;
  }
}

TEST(Texture, OversizedImagesAreRefusedBeforeDecoding) {
  const std::string big = test::encode_png(64, 48, std::vector<std::uint8_t>(64 * 48 * 4, 200));
  LoadOptions o;
  o.texture_limits.max_side = 32;
  TriangleMesh m = load_tetra(test::textured_tetra_gltf("big.png"), "big.png", big, o);
  EXPECT_FALSE(m.has_texture());
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_NE(m.warnings[0].find("64x48"), std::string::npos) << m.warnings[0];
  o = {};
  o.max_texture_pixels_total = 1000;  // the image itself is within the per-image limits
  m = load_tetra(test::textured_tetra_gltf("big.png"), "big.png", big, o);
  EXPECT_FALSE(m.has_texture());
  ASSERT_EQ(m.warnings.size(), 1u);
  ImageLimits tiny;
  tiny.max_pixels = 64 * 48 - 1;
  EXPECT_THROW(decode_image(big, "big.png", tiny), InputError);
  EXPECT_EQ(decode_image(big, "big.png").width, 64);
}

std::string encode_jpeg(int w, int h, const std::vector<std::uint8_t>& rgba) {
  jpeg_compress_struct c;
  jpeg_error_mgr err;
  c.err = jpeg_std_error(&err);
  jpeg_create_compress(&c);
  unsigned char* buf = nullptr;
  unsigned long size = 0;
  jpeg_mem_dest(&c, &buf, &size);
  c.image_width = w;
  c.image_height = h;
  c.input_components = 4;
  c.in_color_space = JCS_EXT_RGBA;
  jpeg_set_defaults(&c);
  jpeg_set_quality(&c, 98, TRUE);
  jpeg_start_compress(&c, TRUE);
  while (c.next_scanline < c.image_height) {
    JSAMPROW row = const_cast<unsigned char*>(&rgba[static_cast<std::size_t>(c.next_scanline) * w * 4]);
    jpeg_write_scanlines(&c, &row, 1);
  }
  jpeg_finish_compress(&c);
  jpeg_destroy_compress(&c);
  std::string out(reinterpret_cast<char*>(buf), size);
  std::free(buf);
  return out;
}

TEST(Texture, JpegTexturesDecode) {
  const auto px = test::checker_rgba(8, test::checker_colours());
  const std::string jpg = encode_jpeg(16, 16, px);
  const DecodedImage d = decode_image(jpg, "checker.jpg");
  EXPECT_EQ(d.mime, "image/jpeg");
  ASSERT_EQ(d.width, 16);
  ASSERT_EQ(d.height, 16);
  // Cell centres keep their colour through JPEG (chroma subsampling blurs only the cell edges).
  for (int cy = 0; cy < 2; ++cy)
    for (int cx = 0; cx < 2; ++cx) {
      const std::size_t at = ((cy * 8 + 4) * 16 + cx * 8 + 4) * 4;
      for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(d.rgba[at + k], test::checker_colours()[cy * 2 + cx][k], 12) << cx << cy << k;
      EXPECT_EQ(d.rgba[at + 3], 255);
    }
  const TriangleMesh m = load_tetra(test::textured_tetra_gltf("checker.jpg"), "checker.jpg", jpg);
  ASSERT_TRUE(m.has_texture());
  EXPECT_EQ(m.textures[0]->mime, "image/jpeg");
  EXPECT_THROW(decode_image(jpg.substr(0, 20), "cut.jpg"), InputError);
}

// Each corner of every prepared face carries the coordinate the file gave that corner.
void expect_uvs_follow_corners(const TriangleMesh& m, bool mirrored, bool inside_out) {
  ASSERT_TRUE(m.has_texture());
  const auto faces = test::tetra_faces(30, inside_out);
  const auto uvs = test::tetra_uvs();
  for (int f = 0; f < m.num_faces(); ++f) {
    const int s = m.source_face[f];
    for (int k = 0; k < 3; ++k) {
      Vec3 p = m.vertices[m.faces[f][k]];
      if (mirrored) p.x = -p.x;
      int found = -1;
      for (int j = 0; j < 3; ++j)
        if (norm(p - faces[s][j]) < 1e-6) found = j;
      ASSERT_GE(found, 0);
      EXPECT_LT(norm(m.face_uvs[f][k] - uvs[s][found]), 1e-6) << "face " << f << " corner " << k;
    }
  }
}

TEST(Texture, UvsFollowTheirCornersThroughMirroringAndReorientation) {
  const std::string png = checker_png();
  const auto a = prepare_closed_mesh(load_tetra(test::textured_tetra_gltf("c.png"), "c.png", png), "tetra");
  expect_uvs_follow_corners(a, false, false);
  const auto b =
      prepare_closed_mesh(load_tetra(test::textured_tetra_gltf("c.png", "\"scale\":[-1,1,1]"), "c.png", png), "tetra");
  expect_uvs_follow_corners(b, true, false);
  MeshReport r;
  const auto c = repair_mesh(load_tetra(test::textured_tetra_gltf("c.png", "", true), "c.png", png), {}, &r);
  EXPECT_EQ(r.flipped_components, 1);
  expect_uvs_follow_corners(c, false, true);
  const auto parts = split_components(c);
  ASSERT_EQ(parts.size(), 1u);
  expect_uvs_follow_corners(parts[0], false, true);
}

// UV of the point of input face g nearest to p (barycentric, clamped to the face).
Vec2 uv_near(const TriangleMesh& m, int g, Vec3 p) {
  const Face& t = m.faces[g];
  const Vec3 a = m.vertices[t[0]], e1 = m.vertices[t[1]] - a, e2 = m.vertices[t[2]] - a, d = p - a;
  const double d11 = dot(e1, e1), d12 = dot(e1, e2), d22 = dot(e2, e2), den = d11 * d22 - d12 * d12;
  double v = (d22 * dot(d, e1) - d12 * dot(d, e2)) / den, w = (d11 * dot(d, e2) - d12 * dot(d, e1)) / den;
  v = std::clamp(v, 0.0, 1.0), w = std::clamp(w, 0.0, 1.0 - v);
  const FaceUv& uv = m.face_uvs[g];
  return uv[0] + v * (uv[1] - uv[0]) + w * (uv[2] - uv[0]);
}

// The Duck intersects itself (4 face pairs near its eye), so it is wrapped before it is
// simplified: the texture goes through both remeshings.
TEST(Texture, SimplifiedDuckKeepsItsTextureWhereItCan) {
  const TriangleMesh duck = prepare_closed_mesh(load_mesh(test::model("gltf/Duck/glTF/Duck.gltf")), "duck");
  PrepareOptions po;
  po.target_faces = 200;
  const PreparedModel p = prepare_model(duck, "duck", po);
  EXPECT_TRUE(p.wrapped);
  const TriangleMesh& m = p.mesh;
  ASSERT_TRUE(m.has_texture());
  struct {
    int textured_faces = 0, texture_dropped_faces = 0;
  } r;
  for (int t : m.face_texture) ++(t >= 0 ? r.textured_faces : r.texture_dropped_faces);
  // The duck's atlas has many small islands: a 200-face duck keeps its texture on about half
  // of its faces (109 of 200 when written); the rest straddle island borders.
  EXPECT_GT(r.textured_faces, m.num_faces() * 2 / 5);
  EXPECT_EQ(r.texture_dropped_faces > 0, !m.warnings.empty());
  // A kept face shows, at its centroid, the texel the original surface has nearest to it.
  int agree = 0, kept = 0;
  for (int f = 0; f < m.num_faces(); ++f) {
    if (m.face_texture[f] < 0) continue;
    ++kept;
    const Face& t = m.faces[f];
    const Vec3 c = (1.0 / 3) * (m.vertices[t[0]] + m.vertices[t[1]] + m.vertices[t[2]]);
    int best = 0;
    double bd = 1e300;
    for (int g = 0; g < duck.num_faces(); ++g) {
      const Face& s = duck.faces[g];
      const Vec3 gc = (1.0 / 3) * (duck.vertices[s[0]] + duck.vertices[s[1]] + duck.vertices[s[2]]);
      if (squared_norm(gc - c) < bd) bd = squared_norm(gc - c), best = g;
    }
    const Vec2 mine = (1.0 / 3) * (m.face_uvs[f][0] + m.face_uvs[f][1] + m.face_uvs[f][2]);
    const Color a = sample_texture(*m.textures[0], mine), b = sample_texture(*duck.textures[0], uv_near(duck, best, c));
    if (std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b) < 0.15) ++agree;
  }
  EXPECT_GT(agree, kept * 8 / 10) << agree << " of " << kept;
}

}  // namespace
}  // namespace foldkit
