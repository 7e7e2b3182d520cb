// Draco (KHR_draco_mesh_compression) and meshopt (EXT_/KHR_meshopt_compression) decoding: models
// compressed in the test with the libraries' own encoders must load as the same mesh as the
// uncompressed file (within the quantization), and broken compressed data must be an InputError
// naming the file and the primitive or bufferView, never a crash.
#include <gtest/gtest.h>

#include <random>

#include "../fuzz/compressed_gltf.hpp"
#include "foldkit/error.hpp"
#include "foldkit/mesh/load_mesh.hpp"
#include "foldkit/mesh/prepare_mesh.hpp"
#include "mesh_test_support.hpp"
#include "textured_gltf.hpp"

namespace foldkit {
namespace {

using test::VertexMesh;

TriangleMesh load_glb(const std::string& bytes, const std::string& where = "model.glb", LoadOptions opt = {}) {
  return load_mesh_from_memory(bytes, "glb", where, opt);
}

std::string load_error(const std::string& bytes, const std::string& format = "glb", LoadOptions opt = {}) {
  try {
    load_mesh_from_memory(bytes, format, "bad." + format, opt);
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("not an InputError: ") + e.what();
  }
  return "loaded";
}

Vec3 centroid(const TriangleMesh& m, int f) {
  return (1.0 / 3.0) * (m.vertices[m.faces[f][0]] + m.vertices[m.faces[f][1]] + m.vertices[m.faces[f][2]]);
}

// Every face of `a` has a face of `b` with the same corners in the same cyclic order (the
// encoders may rotate a triangle's corners and reorder faces, never flip them), each used once;
// colours and texture coordinates of matched corners agree too.
void expect_same_mesh(const TriangleMesh& a, const TriangleMesh& b, double tol_mm, double tol_color = 0,
                      double tol_uv = 0) {
  ASSERT_EQ(a.num_faces(), b.num_faces());
  ASSERT_EQ(a.face_colors.size(), b.face_colors.size());
  ASSERT_EQ(a.has_texture(), b.has_texture());
  std::vector<bool> used(b.faces.size(), false);
  int mismatched = 0;
  for (int f = 0; f < a.num_faces(); ++f) {
    const Vec3 c = centroid(a, f);
    int best = -1;
    double best_d = 1e300;
    for (int g = 0; g < b.num_faces(); ++g) {
      const double d = squared_norm(centroid(b, g) - c);
      if (!used[g] && d < best_d) best = g, best_d = d;
    }
    ASSERT_GE(best, 0);
    used[best] = true;
    int shift = -1;
    for (int s = 0; s < 3 && shift < 0; ++s) {
      bool same = true;
      for (int k = 0; k < 3; ++k)
        same = same && norm(a.vertices[a.faces[f][k]] - b.vertices[b.faces[best][(k + s) % 3]]) <= tol_mm;
      if (same) shift = s;
    }
    if (shift < 0) {
      if (++mismatched <= 3) ADD_FAILURE() << "face " << f << " has no match (nearest " << best << ")";
      continue;
    }
    if (!a.face_colors.empty()) {
      const Color& x = a.face_colors[f];
      const Color& y = b.face_colors[best];
      EXPECT_NEAR(x.r, y.r, tol_color);
      EXPECT_NEAR(x.g, y.g, tol_color);
      EXPECT_NEAR(x.b, y.b, tol_color);
      EXPECT_NEAR(x.a, y.a, tol_color);
    }
    if (a.has_texture()) {
      EXPECT_EQ(a.face_texture[f], b.face_texture[best]);
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(a.face_uvs[f][k].x, b.face_uvs[best][(k + shift) % 3].x, tol_uv);
        EXPECT_NEAR(a.face_uvs[f][k].y, b.face_uvs[best][(k + shift) % 3].y, tol_uv);
      }
    }
  }
  EXPECT_EQ(mismatched, 0);
}

test::ModelExtras textured(const nlohmann::json& node = {{"name", "ball"}}) {
  test::ModelExtras x;
  x.png = test::encode_png(8, 8, test::checker_rgba(4, test::checker_colours()));
  x.node = node;
  return x;
}

// ---- Draco ----------------------------------------------------------------------------

TEST(DracoGltf, DecodesToTheUncompressedMesh) {
  const VertexMesh m = test::sphere_mesh(3);  // 1280 faces, colours, UVs
  const test::DracoEncoded d = test::draco_encode(m, 16);
  ASSERT_FALSE(d.bytes.empty());
  ASSERT_GE(d.color_id, 0);
  ASSERT_GE(d.uv_id, 0);
  const nlohmann::json node = {{"name", "ball"}, {"translation", {0.5, 0, 0}}, {"scale", {2, 1, -1}}};
  const TriangleMesh plain = load_glb(test::plain_glb(m, textured(node)), "plain.glb");
  const TriangleMesh draco =
      load_glb(test::draco_glb(m, d.bytes, d.position_id, d.color_id, d.uv_id, textured(node)), "draco.glb");
  const std::size_t raw =
      test::bytes_of(m.positions).size() + m.colors.size() + 4 * m.uvs.size() + 4 * m.indices.size();
  EXPECT_LT(d.bytes.size() * 3 / 2, raw) << "the encoder compressed something";
  EXPECT_EQ(draco.num_faces(), 1280);
  ASSERT_TRUE(draco.has_texture());
  ASSERT_EQ(draco.textures.size(), 1u);
  // 16-bit positions over a 2 m box: 0.03 mm steps, here scaled by up to 2 (metres by default).
  expect_same_mesh(plain, draco, 0.1, 0.03, 2e-4);
  EXPECT_TRUE(draco.warnings.empty()) << draco.warnings.front();
  // The mirroring node (scale z -1) was undone in both: closed, outward.
  MeshReport r;
  repair_mesh(draco, {}, &r);
  EXPECT_TRUE(r.closed_manifold) << r.first_problem;
  EXPECT_GT(r.volume_mm3, 0);
  EXPECT_NEAR(r.volume_mm3, analyze_mesh(repair_mesh(plain)).volume_mm3, 1e-3 * r.volume_mm3);
  ASSERT_EQ(draco.group_names.size(), 1u);
  EXPECT_EQ(draco.group_names[0], "ball");
}

TEST(DracoGltf, VertexColoursWithoutTexture) {
  VertexMesh m = test::sphere_mesh(2, true, false);
  const test::DracoEncoded d = test::draco_encode(m, 14, 0);  // slowest, best compression
  const TriangleMesh plain = load_glb(test::plain_glb(m));
  const TriangleMesh draco = load_glb(test::draco_glb(m, d.bytes, d.position_id, d.color_id, -1));
  ASSERT_EQ(draco.face_colors.size(), 320u);
  expect_same_mesh(plain, draco, 2.0 / 16383 * 1000, 1e-6);
}

TEST(DracoGltf, CorruptBuffersAreInputErrorsNamingThePrimitive) {
  const VertexMesh m = test::sphere_mesh(2);
  const test::DracoEncoded d = test::draco_encode(m);
  std::mt19937 rng(7);
  std::string garbage(d.bytes.size(), '\0');
  for (char& c : garbage) c = static_cast<char>(rng());
  std::string flipped = d.bytes;
  for (std::size_t i = 12; i < flipped.size(); i += 7) flipped[i] = static_cast<char>(flipped[i] ^ 0x5a);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"truncated to half", d.bytes.substr(0, d.bytes.size() / 2)},
      {"truncated to 8 bytes", d.bytes.substr(0, 8)},
      {"one byte", d.bytes.substr(0, 1)},
      {"empty", ""},
      {"random bytes", garbage},
      {"not Draco", std::string("DRAC") + std::string(64, 'x')},
  };
  for (const auto& [what, bytes] : cases) {
    // (textured: the BIN chunk holds the image too, so an empty Draco view is still a valid GLB)
    const std::string e = load_error(test::draco_glb(m, bytes, d.position_id, d.color_id, d.uv_id, textured()));
    EXPECT_EQ(e.rfind("bad.glb: primitive 0 of mesh 0: Draco buffer could not be decoded: ", 0), 0u)
        << what << ": " << e;
  }
  // Bytes changed inside the stream: refused or decoded into some mesh, never a crash.
  const std::string e = load_error(test::draco_glb(m, flipped, d.position_id, d.color_id, d.uv_id));
  EXPECT_EQ(e.find("not an InputError"), std::string::npos) << e;
}

TEST(DracoGltf, BadAttributeIds) {
  const VertexMesh m = test::sphere_mesh(1);
  const test::DracoEncoded d = test::draco_encode(m);
  EXPECT_NE(load_error(test::draco_glb(m, d.bytes, 57, -1, -1))
                .find("primitive 0 of mesh 0 POSITION: Draco attribute id 57 is not in the compressed data"),
            std::string::npos)
      << load_error(test::draco_glb(m, d.bytes, 57, -1, -1));
  // COLOR_0 pointing at the positions: 3 components for a VEC4 accessor.
  const std::string e = load_error(test::draco_glb(m, d.bytes, d.position_id, d.position_id, -1));
  EXPECT_NE(e.find("COLOR_0: Draco attribute " + std::to_string(d.position_id) + " has 3 components, the accessor 4"),
            std::string::npos)
      << e;
  // A broken TEXCOORD_0 only costs the texture (as for uncompressed files).
  const TriangleMesh t = load_glb(test::draco_glb(m, d.bytes, d.position_id, -1, 99, textured()));
  EXPECT_FALSE(t.has_texture());
  ASSERT_FALSE(t.warnings.empty());
  EXPECT_NE(t.warnings[0].find("Draco attribute id 99"), std::string::npos) << t.warnings[0];
}

TEST(DracoGltf, DecodedCountsAreLimited) {
  const VertexMesh m = test::sphere_mesh(3);
  const test::DracoEncoded d = test::draco_encode(m);
  LoadOptions opt;
  opt.max_faces = 1000;
  EXPECT_NE(load_error(test::draco_glb(m, d.bytes, d.position_id, -1, -1), "glb", opt).find("above the limit"),
            std::string::npos);
  opt = {};
  opt.max_vertices = 100;
  EXPECT_NE(load_error(test::draco_glb(m, d.bytes, d.position_id, -1, -1), "glb", opt).find("above the limit"),
            std::string::npos);
}

TEST(DracoGltf, SampleModelsLoadLikeTheirUncompressedVersions) {
  for (const char* name : {"Box", "Duck"}) {
    const std::string base = std::string("gltf/") + name;
    const TriangleMesh plain = load_mesh(test::model(base + "/glTF/" + name + ".gltf"));
    const TriangleMesh draco = load_mesh(test::model(base + "/glTF-Draco/" + name + ".gltf"));
    EXPECT_EQ(draco.num_faces(), plain.num_faces()) << name;
    const MeshReport a = analyze_mesh(repair_mesh(plain)), b = analyze_mesh(repair_mesh(draco));
    EXPECT_NEAR(b.area_mm2, a.area_mm2, 2e-3 * a.area_mm2) << name;
    EXPECT_NEAR(b.volume_mm3, a.volume_mm3, 5e-3 * std::abs(a.volume_mm3)) << name;
    EXPECT_EQ(b.closed_manifold, a.closed_manifold) << name;
    EXPECT_LT(norm(b.bbox_min - a.bbox_min), 1e-3 * norm(a.bbox_max - a.bbox_min)) << name;
    EXPECT_LT(norm(b.bbox_max - a.bbox_max), 1e-3 * norm(a.bbox_max - a.bbox_min)) << name;
    EXPECT_EQ(draco.has_texture(), plain.has_texture()) << name;
  }
}

// ---- meshopt ----------------------------------------------------------------------------

TEST(MeshoptGltf, DecodesExactlyInEveryIndexMode) {
  const VertexMesh m = test::sphere_mesh(3);
  const TriangleMesh plain = load_glb(test::plain_glb(m, textured()));
  for (const char* mode : {"TRIANGLES", "INDICES"})
    for (int stride : {2, 4})
      for (const char* ext : {"EXT_meshopt_compression", "KHR_meshopt_compression"}) {
        test::MeshoptOptions o;
        o.index_mode = mode;
        o.index_stride = stride;
        o.extension = ext;
        const std::string glb = test::meshopt_glb(m, o, textured());
        SCOPED_TRACE(std::string(mode) + " " + std::to_string(stride) + " " + ext);
        EXPECT_LT(glb.size(), test::plain_glb(m, textured()).size());
        const TriangleMesh t = load_glb(glb);
        // The meshopt codecs are lossless; the index codec may rotate a triangle's corners, which
        // moves the texture sample points of its flat colour a little.
        expect_same_mesh(plain, t, 0.0, 0.02, 0.0);
        EXPECT_TRUE(t.warnings.empty());
      }
}

TEST(MeshoptGltf, Filters) {
  const VertexMesh m = test::sphere_mesh(2, true, false);
  const TriangleMesh plain = load_glb(test::plain_glb(m));
  test::MeshoptOptions o;
  o.position_filter = "EXPONENTIAL";  // 24-bit mantissas: float precision, about 1e-7 relative
  expect_same_mesh(plain, load_glb(test::meshopt_glb(m, o)), 1e-3);
  o.position_filter = "OCTAHEDRAL";  // unit vectors in 16 bits, then normalized i16: ~1e-4 of 1 m
  expect_same_mesh(plain, load_glb(test::meshopt_glb(m, o)), 0.5);
}

TEST(MeshoptGltf, FallbackBufferInTextGltfAndOnlyUsed) {
  const VertexMesh m = test::sphere_mesh(2);
  const TriangleMesh plain = load_glb(test::plain_glb(m));
  test::MeshoptOptions o;
  const std::string text = test::meshopt_document(m, o).gltf_text();
  expect_same_mesh(plain, load_mesh_from_memory(text, "gltf", "m.gltf"), 0.0, 0.0);
  o.required = false;  // extensionsUsed only: still decoded (the fallback buffer has no data)
  expect_same_mesh(plain, load_glb(test::meshopt_glb(m, o)), 0.0, 0.0);
}

TEST(MeshoptGltf, BrokenStreamsAndParametersAreRefused) {
  const VertexMesh m = test::sphere_mesh(2);
  using json = nlohmann::json;
  const auto broken = [&](const std::function<void(test::GltfBuilder&)>& change) {
    test::GltfBuilder b = test::meshopt_document(m);
    change(b);
    return load_error(b.glb());
  };
  auto ext = [](test::GltfBuilder& b, int view) -> json& {
    return b.doc["bufferViews"][view]["extensions"]["EXT_meshopt_compression"];
  };
  // view 0: positions, 1: colours, 2: UVs (never read: no texture), 3: indices.
  const std::vector<std::tuple<std::string, std::function<void(test::GltfBuilder&)>, std::string>> cases = {
      {"truncated vertex stream",
       [&](test::GltfBuilder& b) { ext(b, 0)["byteLength"] = ext(b, 0)["byteLength"].get<int>() / 2; },
       "bad.glb: primitive 0 of mesh 0 POSITION accessor 0: bufferView 0 (EXT_meshopt_compression): compressed data "
       "could not be decoded (meshoptimizer error"},
      {"truncated index stream", [&](test::GltfBuilder& b) { ext(b, 3)["byteLength"] = 5; },
       "bufferView 3 (EXT_meshopt_compression): compressed data could not be decoded"},
      {"empty stream", [&](test::GltfBuilder& b) { ext(b, 1)["byteLength"] = 0; },
       "could not be decoded (meshoptimizer error"},
      {"stream from the wrong place", [&](test::GltfBuilder& b) { ext(b, 3)["byteOffset"] = ext(b, 0)["byteOffset"]; },
       "could not be decoded"},
      {"stride not a multiple of 4", [&](test::GltfBuilder& b) { ext(b, 0)["byteStride"] = 6; },
       "byteStride 6 must be a multiple of 4 from 4 to 256 for ATTRIBUTES"},
      {"stride above 256", [&](test::GltfBuilder& b) { ext(b, 0)["byteStride"] = 260; },
       "must be a multiple of 4 from 4 to 256"},
      {"index stride 3", [&](test::GltfBuilder& b) { ext(b, 3)["byteStride"] = 3; },
       "byteStride 3 must be 2 or 4 for TRIANGLES"},
      {"triangles not a multiple of 3", [&](test::GltfBuilder& b) { ext(b, 3)["count"] = 5; },
       "count 5 is not a multiple of 3"},
      {"count zero", [&](test::GltfBuilder& b) { ext(b, 1)["count"] = 0; }, "count is 0"},
      {"absurd count", [&](test::GltfBuilder& b) { ext(b, 1)["count"] = 4000000000ll; }, "above the limit"},
      {"count x stride is not byteLength", [&](test::GltfBuilder& b) { ext(b, 1)["count"] = 100; },
       "byteLength 648 is not count x byteStride (100 x 4)"},
      {"source past its buffer", [&](test::GltfBuilder& b) { ext(b, 1)["byteOffset"] = 1u << 30; },
       "runs past buffer 0"},
      {"missing source buffer", [&](test::GltfBuilder& b) { ext(b, 1)["buffer"] = 7; }, "refers to missing buffer 7"},
      {"source is the fallback", [&](test::GltfBuilder& b) { ext(b, 1)["buffer"] = 1; },
       "a fallback buffer without data"},
      {"unknown filter", [&](test::GltfBuilder& b) { ext(b, 1)["filter"] = "COLOR"; }, "filter COLOR is not supported"},
      {"filter on indices", [&](test::GltfBuilder& b) { ext(b, 3)["filter"] = "EXPONENTIAL"; },
       "only allowed for ATTRIBUTES"},
      {"quaternion filter with stride 4", [&](test::GltfBuilder& b) { ext(b, 1)["filter"] = "QUATERNION"; },
       "QUATERNION filter needs byteStride 8"},
      {"octahedral filter with stride 12", [&](test::GltfBuilder& b) { ext(b, 0)["filter"] = "OCTAHEDRAL"; },
       "OCTAHEDRAL filter needs byteStride 4 or 8"},
      {"unknown mode", [&](test::GltfBuilder& b) { ext(b, 1)["mode"] = "POINTS"; },
       "JSON: $.bufferViews[1].extensions.EXT_meshopt_compression.mode must be \"ATTRIBUTES\""},
      {"mode missing", [&](test::GltfBuilder& b) { ext(b, 1).erase("mode"); },
       "EXT_meshopt_compression.mode is missing"},
      {"negative offset", [&](test::GltfBuilder& b) { ext(b, 1)["byteOffset"] = -4; },
       "must be a non-negative integer"},
      {"fallback not a boolean",
       [&](test::GltfBuilder& b) { b.doc["buffers"][1]["extensions"]["EXT_meshopt_compression"]["fallback"] = 1; },
       "fallback must be true or false"},
      {"plain view into the fallback", [&](test::GltfBuilder& b) { b.doc["bufferViews"][1].erase("extensions"); },
       "is not compressed but refers to buffer 1, a meshopt fallback buffer without data"},
  };
  for (const auto& [what, change, expected] : cases) {
    const std::string e = broken(change);
    EXPECT_NE(e.find(expected), std::string::npos) << what << ": " << e;
    EXPECT_EQ(e.rfind("bad.glb: ", 0), 0u) << what << ": " << e;
  }
}

TEST(MeshoptGltf, DecodedSizeIsLimited) {
  const VertexMesh m = test::sphere_mesh(3);
  LoadOptions opt;
  opt.max_file_bytes = 20000;  // the positions alone decode to 642 x 12 bytes; all streams to more
  const std::string e = load_error(test::meshopt_glb(m), "glb", opt);
  EXPECT_NE(e.find("decoded data would exceed the limit of 20000 bytes"), std::string::npos) << e;
}

}  // namespace
}  // namespace foldkit
