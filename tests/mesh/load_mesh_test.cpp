#include "foldkit/mesh/load_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "foldkit/error.hpp"
#include "foldkit/mesh/prepare_mesh.hpp"
#include "mesh_test_support.hpp"

namespace foldkit {
namespace {

using test::model;

MeshReport repaired_report(const TriangleMesh& m) {
  MeshReport r;
  repair_mesh(m, {}, &r);
  return r;
}

TEST(LoadMesh, ObjOrgansAreClosedGenusZero) {
  for (const char* name : {"organs/stomach.obj", "organs/kidney_left.obj", "organs/heart_left_ventricle.obj"}) {
    const TriangleMesh m = load_mesh(model(name));
    const MeshReport r = repaired_report(m);
    EXPECT_TRUE(r.closed_manifold) << name << ": " << r.first_problem;
    EXPECT_EQ(r.genus, 0) << name;
    EXPECT_EQ(r.components, 1) << name;
  }
  EXPECT_EQ(load_mesh(model("organs/stomach.obj")).num_faces(), 1810);
  EXPECT_EQ(load_mesh(model("organs/heart_left_ventricle.obj")).num_faces(), 9822);
}

TEST(LoadMesh, OffFiles) {
  const TriangleMesh cube = load_mesh(model("classic/cube.off"));
  EXPECT_EQ(cube.num_faces(), 12);
  EXPECT_EQ(load_mesh(model("classic/star.off")).num_faces(), 24);
  EXPECT_EQ(load_mesh(model("paper/bunny-128.off")).num_faces(), 128);
  EXPECT_GT(test::signed_volume(repair_mesh(cube)), 0);
}

TEST(LoadMesh, UnitScalesVertices) {
  LoadOptions cm;
  cm.unit_mm = unit_to_mm("cm");
  const TriangleMesh a = load_mesh(model("classic/cube.off"));
  const TriangleMesh b = load_mesh(model("classic/cube.off"), cm);
  ASSERT_EQ(a.num_vertices(), b.num_vertices());
  for (int i = 0; i < a.num_vertices(); ++i) EXPECT_DOUBLE_EQ(b.vertices[i].x, 10 * a.vertices[i].x);
  EXPECT_DOUBLE_EQ(unit_to_mm("in"), 25.4);
  EXPECT_DOUBLE_EQ(unit_to_mm("m"), 1000);
  EXPECT_THROW(unit_to_mm("furlong"), UsageError);
}

TEST(LoadMesh, UnitAutoIsMetresForGltfAndMillimetresOtherwise) {
  EXPECT_EQ(unit_to_mm("auto"), 0.0);
  EXPECT_EQ(LoadOptions{}.unit_mm, 0.0) << "auto is the default";
  EXPECT_EQ(resolve_unit_mm(0, "a/b/Model.GLB"), 1000.0);
  EXPECT_EQ(resolve_unit_mm(0, "x.gltf"), 1000.0);
  EXPECT_EQ(resolve_unit_mm(0, "gltf"), 1000.0);
  EXPECT_EQ(resolve_unit_mm(0, "x.obj"), 1.0);
  EXPECT_EQ(resolve_unit_mm(0, "x.stl"), 1.0);
  EXPECT_EQ(resolve_unit_mm(25.4, "x.glb"), 25.4);
  EXPECT_EQ(unit_name(1000), "m");
  EXPECT_EQ(unit_name(2), "2 mm");
  // The unit cube glTF is 1 m by default, 1 mm with --unit mm.
  const TriangleMesh metres = load_mesh_from_memory(test::cube_gltf(), "gltf", "cube.gltf");
  LoadOptions mm;
  mm.unit_mm = unit_to_mm("mm");
  const TriangleMesh millimetres = load_mesh_from_memory(test::cube_gltf(), "gltf", "cube.gltf", mm);
  const MeshReport a = analyze_mesh(metres), b = analyze_mesh(millimetres);
  EXPECT_DOUBLE_EQ(a.bbox_max.x - a.bbox_min.x, 1000);
  EXPECT_DOUBLE_EQ(b.bbox_max.x - b.bbox_min.x, 1);
  // OFF/OBJ/PLY/STL stay in millimetres.
  const MeshReport off = analyze_mesh(load_mesh(model("classic/cube.off")));
  LoadOptions one;
  one.unit_mm = 1;
  const MeshReport off_mm = analyze_mesh(load_mesh(model("classic/cube.off"), one));
  EXPECT_DOUBLE_EQ(off.bbox_max.x, off_mm.bbox_max.x);
  LoadOptions bad;
  bad.unit_mm = -1;
  EXPECT_THROW(load_mesh(model("classic/cube.off"), bad), UsageError);
}

TEST(LoadMesh, PolygonsAreTriangulatedWithSourceMap) {
  // A cube of quads, one of them concave-free; an L-shaped (concave) hexagon face checks ear clipping.
  const auto dir = test::temp_dir("quads");
  test::write_text(dir / "quads.obj",
                   "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                   "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n");
  const TriangleMesh m = load_mesh((dir / "quads.obj").string());
  EXPECT_EQ(m.num_faces(), 12);
  ASSERT_EQ(m.source_face.size(), 12u);
  EXPECT_EQ(m.source_face[0], 0);
  EXPECT_EQ(m.source_face[11], 5);
  EXPECT_TRUE(repaired_report(m).closed_manifold);

  test::write_text(dir / "l.obj", "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\nf 1 2 3 4 5 6\n");
  const TriangleMesh l = load_mesh((dir / "l.obj").string());
  ASSERT_EQ(l.num_faces(), 4);
  double area = 0;
  for (const Face& f : l.faces) {
    const Vec3 n = cross(l.vertices[f[1]] - l.vertices[f[0]], l.vertices[f[2]] - l.vertices[f[0]]);
    EXPECT_GT(n.z, 0) << "ear clipping must keep the polygon's winding";
    area += 0.5 * norm(n);
  }
  EXPECT_NEAR(area, 3.0, 1e-12);  // a fan from vertex 0 would overlap and not sum to 3
  std::filesystem::remove_all(dir);
}

TEST(LoadMesh, PlyAndStlInAsciiAndBinary) {
  const auto dir = test::temp_dir("plystl");
  const std::string tet_ply =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 4\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  test::write_text(dir / "tet.ply", tet_ply);
  const TriangleMesh ply = load_mesh((dir / "tet.ply").string());
  EXPECT_EQ(ply.num_faces(), 4);
  EXPECT_TRUE(repaired_report(ply).closed_manifold);

  // Binary little-endian PLY of the same tetrahedron.
  std::string bin =
      "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n";
  const float pts[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  bin.append(reinterpret_cast<const char*>(pts), sizeof pts);
  const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  for (const auto& f : faces) {
    bin += char(3);
    bin.append(reinterpret_cast<const char*>(f), sizeof f);
  }
  test::write_text(dir / "tetb.ply", bin);
  EXPECT_EQ(load_mesh((dir / "tetb.ply").string()).num_faces(), 4);

  std::string stl = "solid tet\n";
  for (const auto& f : faces) {
    stl += "facet normal 0 0 0\nouter loop\n";
    for (int v : f)
      stl += "vertex " + std::to_string(pts[3 * v]) + " " + std::to_string(pts[3 * v + 1]) + " " +
             std::to_string(pts[3 * v + 2]) + "\n";
    stl += "endloop\nendfacet\n";
  }
  stl += "endsolid tet\n";
  test::write_text(dir / "tet.stl", stl);
  const TriangleMesh sa = load_mesh((dir / "tet.stl").string());
  EXPECT_EQ(sa.num_faces(), 4);
  EXPECT_TRUE(repaired_report(sa).closed_manifold) << "STL soups weld into a closed mesh";

  std::string stlb(80, ' ');
  const std::uint32_t n = 4;
  stlb.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& f : faces) {
    const float normal[3] = {0, 0, 0};
    stlb.append(reinterpret_cast<const char*>(normal), 12);
    for (int v : f) stlb.append(reinterpret_cast<const char*>(&pts[3 * v]), 12);
    stlb.append(2, '\0');
  }
  test::write_text(dir / "tetb.stl", stlb);
  const TriangleMesh sb = load_mesh((dir / "tetb.stl").string());
  EXPECT_EQ(sb.num_faces(), 4);
  EXPECT_TRUE(repaired_report(sb).closed_manifold);
  // A binary STL whose count disagrees with its size is refused, not read past its end.
  test::write_text(dir / "short.stl", stlb.substr(0, stlb.size() - 10));
  EXPECT_THROW(load_mesh((dir / "short.stl").string()), InputError);
  std::filesystem::remove_all(dir);
}

TEST(LoadGltf, BoxInEveryStorageVariant) {
  for (const char* v : {"gltf/Box/glTF/Box.gltf", "gltf/Box/glTF-Binary/Box.glb", "gltf/Box/glTF-Embedded/Box.gltf",
                        "gltf/Box/glTF-pbrSpecularGlossiness/Box.gltf", "gltf/BoxInterleaved/glTF/BoxInterleaved.gltf",
                        "gltf/BoxInterleaved/glTF-Binary/BoxInterleaved.glb",
                        "gltf/BoxInterleaved/glTF-Embedded/BoxInterleaved.gltf"}) {
    const TriangleMesh m = load_mesh(model(v));
    EXPECT_EQ(m.num_faces(), 12) << v;
    const MeshReport r = repaired_report(m);
    EXPECT_TRUE(r.closed_manifold) << v << ": " << r.first_problem;
    EXPECT_EQ(r.vertices, 8) << v;
    // A 1 m cube: glTF is read in metres by default.
    EXPECT_NEAR(r.volume_mm3, 1e9, 1e-3) << v << " (positive volume: outward winding after node transforms)";
    EXPECT_NEAR(r.bbox_max.x - r.bbox_min.x, 1000, 1e-9) << v;
  }
}

TEST(LoadGltf, VertexColoursBecomeFaceColours) {
  for (const char* v :
       {"gltf/BoxVertexColors/glTF/BoxVertexColors.gltf", "gltf/BoxVertexColors/glTF-Binary/BoxVertexColors.glb",
        "gltf/BoxVertexColors/glTF-Embedded/BoxVertexColors.gltf"}) {
    const TriangleMesh m = load_mesh(model(v));
    ASSERT_EQ(m.face_colors.size(), m.faces.size()) << v;
    // Not all faces the same colour: the vertex colours vary around the box.
    bool differs = false;
    for (const Color& c : m.face_colors) {
      EXPECT_GE(c.r, 0.f);
      EXPECT_LE(c.r, 1.f);
      differs |= std::fabs(c.r - m.face_colors[0].r) > 1e-3 || std::fabs(c.g - m.face_colors[0].g) > 1e-3;
    }
    EXPECT_TRUE(differs) << v;
  }
}

TEST(LoadGltf, TriangleWithoutIndicesIsOpen) {
  for (const char* v : {"gltf/TriangleWithoutIndices/glTF/TriangleWithoutIndices.gltf",
                        "gltf/TriangleWithoutIndices/glTF-Embedded/TriangleWithoutIndices.gltf"}) {
    const TriangleMesh m = load_mesh(model(v));
    EXPECT_EQ(m.num_faces(), 1);
    const MeshReport r = analyze_mesh(m);
    EXPECT_FALSE(r.closed_manifold);
    EXPECT_EQ(r.boundary_edges, 3);
    EXPECT_NE(r.first_problem.find("boundary edge"), std::string::npos);
    EXPECT_THROW(prepare_closed_mesh(m, v), InputError);
  }
}

TEST(LoadGltf, MeshUsedByTwoNodesAppearsTwice) {
  const TriangleMesh m = load_mesh(model("gltf/SimpleMeshes/glTF/SimpleMeshes.gltf"));
  ASSERT_EQ(m.num_faces(), 2);
  // The second node is translated by (1,0,0): the two copies do not coincide.
  double min_x[2] = {1e9, 1e9};
  for (int f = 0; f < 2; ++f)
    for (int v : m.faces[f]) min_x[f] = std::min(min_x[f], m.vertices[v].x);
  EXPECT_NEAR(std::fabs(min_x[1] - min_x[0]), 1000, 1e-6);  // 1 m
  EXPECT_EQ(analyze_mesh(m).components, 2);
}

TEST(LoadGltf, DuckIsClosed) {
  for (const char* v :
       {"gltf/Duck/glTF/Duck.gltf", "gltf/Duck/glTF-Binary/Duck.glb", "gltf/Duck/glTF-Embedded/Duck.gltf"}) {
    const TriangleMesh m = load_mesh(model(v));
    EXPECT_EQ(m.num_faces(), 4212) << v;
    const MeshReport r = repaired_report(m);
    EXPECT_TRUE(r.closed_manifold) << v << ": " << r.first_problem;
    EXPECT_GT(r.volume_mm3, 0) << v;
  }
}

TEST(LoadGltf, DracoSamplesLoad) {
  // Decoded now (tests/mesh/compressed_gltf_test.cpp compares them with the uncompressed files).
  EXPECT_EQ(load_mesh(model("gltf/Box/glTF-Draco/Box.gltf")).num_faces(), 12);
  EXPECT_EQ(load_mesh(model("gltf/Duck/glTF-Draco/Duck.gltf")).num_faces(), 4212);
}

TEST(LoadGltf, MirroringNodeKeepsOutwardWinding) {
  for (const char* node : {"\"scale\":[-1,1,1]", "\"matrix\":[1,0,0,0, 0,-1,0,0, 0,0,1,0, 0,0,0,1]",
                           "\"rotation\":[0,0,0.7071068,0.7071068],\"scale\":[2,2,-2]"}) {
    const TriangleMesh m = load_mesh_from_memory(test::cube_gltf(node), "gltf", "mirror.gltf");
    EXPECT_GT(test::signed_volume(m), 0) << node;
  }
  const TriangleMesh plain = load_mesh_from_memory(test::cube_gltf("\"translation\":[5,0,0]"), "gltf", "t.gltf");
  EXPECT_NEAR(test::signed_volume(plain), 1e9, 1e-3);  // a 1 m cube 5 m along x
  double min_x = 1e9;
  for (const Vec3& p : plain.vertices) min_x = std::min(min_x, p.x);
  EXPECT_NEAR(min_x, 5000, 1e-9);
}

TEST(LoadGltf, StripsAndFansAreConverted) {
  // Strip 0,1,3,2 over the z=0 square gives triangles (0,1,3) and (1,2,3) after the odd flip...
  const TriangleMesh strip = load_mesh_from_memory(test::cube_gltf("", 5, {0, 1, 3, 2}), "gltf", "strip.gltf");
  ASSERT_EQ(strip.num_faces(), 2);
  for (const Face& f : strip.faces) {
    const Vec3 n = cross(strip.vertices[f[1]] - strip.vertices[f[0]], strip.vertices[f[2]] - strip.vertices[f[0]]);
    EXPECT_GT(n.z, 0) << "strip triangles keep one winding";
  }
  const TriangleMesh fan = load_mesh_from_memory(test::cube_gltf("", 6, {0, 1, 2, 3}), "gltf", "fan.gltf");
  ASSERT_EQ(fan.num_faces(), 2);
  EXPECT_EQ(fan.faces[0], (Face{0, 1, 2}));
  EXPECT_EQ(fan.faces[1], (Face{0, 2, 3}));
  try {
    load_mesh_from_memory(test::cube_gltf("", 1, {0, 1, 2, 3}), "gltf", "lines.gltf");
    ADD_FAILURE() << "lines accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("lines"), std::string::npos) << e.what();
  }
}

TEST(LoadGltf, SparseAccessorOverridesPositions) {
  // Base positions: the cube; sparse: vertex 6 moved to (2,2,2).
  const std::string pos = test::raw_bytes(test::cube_positions());
  std::string idx = test::raw_bytes(test::cube_indices());
  const std::string sp_idx = test::raw_bytes(std::vector<std::uint16_t>{6, 0});  // padded to 4 bytes
  const std::string sp_val = test::raw_bytes(std::vector<float>{2, 2, 2});
  const std::string buf = pos + idx + sp_idx + sp_val;
  const std::size_t o1 = pos.size(), o2 = o1 + idx.size(), o3 = o2 + sp_idx.size();
  const std::string doc =
      "{\"asset\":{\"version\":\"2.0\"},\"nodes\":[{\"mesh\":0}],"
      "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0},\"indices\":1}]}],"
      "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":8,\"type\":\"VEC3\","
      "\"sparse\":{\"count\":1,\"indices\":{\"bufferView\":2,\"componentType\":5123},\"values\":{\"bufferView\":3}}},"
      "{\"bufferView\":1,\"componentType\":5123,\"count\":36,\"type\":\"SCALAR\"}],"
      "\"bufferViews\":[{\"buffer\":0,\"byteLength\":" +
      std::to_string(pos.size()) + "},{\"buffer\":0,\"byteOffset\":" + std::to_string(o1) +
      ",\"byteLength\":" + std::to_string(idx.size()) + "},{\"buffer\":0,\"byteOffset\":" + std::to_string(o2) +
      ",\"byteLength\":2},{\"buffer\":0,\"byteOffset\":" + std::to_string(o3) +
      ",\"byteLength\":12}],\"buffers\":[{\"byteLength\":" + std::to_string(buf.size()) +
      ",\"uri\":\"data:application/octet-stream;base64," + test::base64(buf) + "\"}]}";
  const TriangleMesh m = load_mesh_from_memory(doc, "gltf", "sparse.gltf");
  EXPECT_DOUBLE_EQ(m.vertices[6].x, 2000);  // metres
  EXPECT_DOUBLE_EQ(m.vertices[5].x, 1000);
}

TEST(LoadGltf, NormalizedIntegerPositions) {
  // uint8 normalized positions: 255 -> 1.0.
  const std::string pos = test::raw_bytes(std::vector<std::uint8_t>{0, 0, 0, 0, 255, 0, 0, 0, 0, 255, 255, 0});
  const std::string doc =
      "{\"asset\":{\"version\":\"2.0\"},\"nodes\":[{\"mesh\":0}],"
      "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0}}]}],"
      "\"accessors\":[{\"bufferView\":0,\"componentType\":5121,\"normalized\":true,\"count\":3,\"type\":\"VEC3\"}],"
      "\"bufferViews\":[{\"buffer\":0,\"byteLength\":12,\"byteStride\":4}],"
      "\"buffers\":[{\"byteLength\":12,\"uri\":\"data:application/octet-stream;base64," +
      test::base64(pos) + "\"}]}";
  const TriangleMesh m = load_mesh_from_memory(doc, "gltf", "quantized.gltf");
  ASSERT_EQ(m.num_faces(), 1);
  EXPECT_DOUBLE_EQ(m.vertices[1].x, 1000);  // 1 m
  EXPECT_DOUBLE_EQ(m.vertices[2].y, 1000);
}

TEST(LoadGltf, UrisOutsideTheModelFolderAreRefused) {
  const auto dir = test::temp_dir("escape");
  std::filesystem::create_directories(dir / "model");
  const std::string bin(100, '\0');
  test::write_text(dir / "secret.bin", bin);
  for (const std::string& uri :
       {std::string("../secret.bin"), (dir / "secret.bin").string(), std::string("sub/../../secret.bin")}) {
    test::write_text(dir / "model" / "m.gltf",
                     "{\"asset\":{\"version\":\"2.0\"},\"buffers\":[{\"byteLength\":100,\"uri\":\"" + uri + "\"}]}");
    try {
      load_mesh((dir / "model" / "m.gltf").string());
      ADD_FAILURE() << uri << " was read";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("outside the model's folder"), std::string::npos) << e.what();
    }
  }
  // A symlink inside the folder that points out is refused too.
  std::filesystem::create_symlink(dir / "secret.bin", dir / "model" / "link.bin");
  test::write_text(dir / "model" / "m.gltf",
                   "{\"asset\":{\"version\":\"2.0\"},\"buffers\":[{\"byteLength\":100,\"uri\":\"link.bin\"}]}");
  EXPECT_THROW(load_mesh((dir / "model" / "m.gltf").string()), InputError);
  std::filesystem::remove_all(dir);
}

TEST(LoadGltf, HostileStructures) {
  // Deep nesting, absurd counts, cycles through children, missing scene.
  EXPECT_THROW(load_mesh_from_memory(std::string(100000, '['), "gltf", "deep.gltf"), InputError);
  EXPECT_THROW(load_mesh_from_memory(test::cube_gltf("\"children\":[0]"), "gltf", "self.gltf"), InputError);
  std::string doc = test::cube_gltf();
  const std::string from = "\"count\":8,";
  doc.replace(doc.find(from), from.size(), "\"count\":4000000000,");
  EXPECT_THROW(load_mesh_from_memory(doc, "gltf", "huge.gltf"), InputError);
  EXPECT_THROW(load_mesh_from_memory("glTF\x02\0\0\0\xff\xff\0\0", "glb", "t.glb"), InputError);
  EXPECT_THROW(load_mesh_from_memory("", "gltf", "empty.gltf"), InputError);
  EXPECT_THROW(load_mesh_from_memory("{\"asset\":{\"version\":\"2.0\"}}", "gltf", "nothing.gltf"), InputError);
}

TEST(LoadMesh, HostilePolygonFiles) {
  EXPECT_THROW(load_mesh_from_memory("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "obj", "idx.obj"), InputError);
  EXPECT_THROW(load_mesh_from_memory("v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n", "obj", "nan.obj"), InputError);
  EXPECT_THROW(load_mesh_from_memory("v 0 0 0\nv 1 0 0\nv inf 1 0\nf 1 2 3\n", "obj", "inf.obj"), InputError);
  EXPECT_THROW(load_mesh_from_memory("OFF\n4000000000 1 0\n0 0 0\n", "off", "count.off"), InputError);
  EXPECT_THROW(load_mesh_from_memory("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", "off", "idx.off"), InputError);
  EXPECT_THROW(load_mesh_from_memory("ply\nformat ascii 1.0\nelement vertex 99999999\nend_header\n", "ply", "c.ply"),
               InputError);
  EXPECT_THROW(load_mesh_from_memory("not a mesh", "xyz", "a.xyz"), InputError);
  LoadOptions small;
  small.max_file_bytes = 10;
  EXPECT_THROW(load_mesh(model("classic/cube.off"), small), InputError);
  EXPECT_THROW(load_mesh("/nonexistent/file.obj"), InputError);
}

}  // namespace
}  // namespace foldkit
