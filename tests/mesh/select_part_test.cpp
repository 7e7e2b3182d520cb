// Named parts: glTF node/mesh names and OBJ o/g groups fill face_group/group_names, repair and
// split_components keep them in step, list_parts names the components and select_part picks them.
#include "foldkit/mesh/select_part.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "foldkit/error.hpp"
#include "foldkit/mesh/load_mesh.hpp"
#include "foldkit/mesh/prepare_mesh.hpp"
#include "mesh_test_support.hpp"

namespace foldkit {
namespace {

using json = nlohmann::json;

// A glTF with the unit cube as mesh 0 (named `mesh_name`, may be empty) used by one node per
// entry of `nodes` (each a JSON object body: name, translation...).
std::string cubes_gltf(const std::vector<json>& nodes, const std::string& mesh_name = "cube mesh") {
  json doc = json::parse(test::cube_gltf());
  doc["nodes"] = json::array();
  doc["scenes"][0]["nodes"] = json::array();
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    json n = nodes[i];
    n["mesh"] = 0;
    doc["nodes"].push_back(n);
    doc["scenes"][0]["nodes"].push_back(i);
  }
  if (!mesh_name.empty()) doc["meshes"][0]["name"] = mesh_name;
  return doc.dump();
}

TriangleMesh repaired_gltf(const std::string& text) {
  LoadOptions mm;
  mm.unit_mm = 1;
  return repair_mesh(load_mesh_from_memory(text, "gltf", "parts.gltf", mm));
}

TEST(NamedParts, GltfNodeNameElseMeshNameElseMeshIndex) {
  const std::string t = cubes_gltf({{{"name", "left kidney"}}, {{"translation", {3, 0, 0}}}});
  LoadOptions mm;
  mm.unit_mm = 1;
  const TriangleMesh m = load_mesh_from_memory(t, "gltf", "parts.gltf", mm);
  ASSERT_EQ(m.num_faces(), 24);
  ASSERT_EQ(m.face_group.size(), 24u);
  ASSERT_EQ(m.group_names, (std::vector<std::string>{"left kidney", "cube mesh"}));
  for (int f = 0; f < 24; ++f) EXPECT_EQ(m.face_group[f], f < 12 ? 0 : 1);
  const TriangleMesh anon = load_mesh_from_memory(cubes_gltf({{}}, ""), "gltf", "parts.gltf", mm);
  EXPECT_EQ(anon.group_names, (std::vector<std::string>{"mesh 0"}));
}

TEST(NamedParts, ObjObjectsAndGroups) {
  const std::string cube = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n";
  const std::string faces = "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
  // Faces before any o/g line are in OBJ's "default" group; "g" names win over the "o" name;
  // a new "o" clears the group; a repeated group name is the same group.
  const std::string obj =
      "f 1 2 3\no Body\nf 1 3 4\ng shell outer\n" + faces + "o Lid\nf 1 2 3\ng shell outer\nf 2 3 4\n";
  const TriangleMesh m = load_mesh_from_memory(cube + obj, "obj", "groups.obj");
  ASSERT_EQ(m.num_faces(), 16);
  ASSERT_EQ(m.face_group.size(), 16u);
  EXPECT_EQ(m.group_names, (std::vector<std::string>{"default", "Body", "shell outer", "Lid"}));
  const std::vector<int> want = {0, 1, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 3, 2};
  EXPECT_EQ(m.face_group, want);
  // No o/g lines: no groups at all.
  EXPECT_TRUE(load_mesh_from_memory(cube + faces, "obj", "plain.obj").face_group.empty());
}

std::string cube_faces(int base) {
  const int f[6][4] = {{1, 4, 3, 2}, {5, 6, 7, 8}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 4, 8, 7}, {4, 1, 5, 8}};
  std::string s;
  for (const auto& q : f)
    s += "f " + std::to_string(base + q[0]) + " " + std::to_string(base + q[1]) + " " + std::to_string(base + q[2]) +
         " " + std::to_string(base + q[3]) + "\n";
  return s;
}

TEST(NamedParts, RepairAndSplitKeepGroupsInStep) {
  // Two unit cubes 5 apart; the second's faces are given twice (repair drops the copies).
  const std::string obj = "o first\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n" +
                          cube_faces(0) +
                          "o second\nv 5 0 0\nv 6 0 0\nv 6 1 0\nv 5 1 0\nv 5 0 1\nv 6 0 1\nv 6 1 1\nv 5 1 1\n" +
                          cube_faces(8) + cube_faces(8);
  const TriangleMesh raw = load_mesh_from_memory(obj, "obj", "two.obj");
  ASSERT_EQ(raw.num_faces(), 36);
  MeshReport r;
  const TriangleMesh fixed = repair_mesh(raw, {}, &r);
  EXPECT_EQ(r.dropped_faces, 12);
  ASSERT_EQ(fixed.face_group.size(), 24u);
  for (int f = 0; f < 24; ++f) EXPECT_EQ(fixed.group_names[fixed.face_group[f]], f < 12 ? "first" : "second");
  const auto parts = split_components(fixed);
  ASSERT_EQ(parts.size(), 2u);
  for (int c = 0; c < 2; ++c) {
    ASSERT_EQ(parts[c].face_group.size(), 12u);
    for (int g : parts[c].face_group) EXPECT_EQ(parts[c].group_names[g], c == 0 ? "first" : "second");
  }
  const auto listed = list_parts(fixed);
  ASSERT_EQ(listed.size(), 2u);
  EXPECT_EQ(listed[0].name, "first");
  EXPECT_EQ(listed[1].name, "second");
}

TEST(SelectPart, ListsComponentsInFileOrderWithNamesAndDefects) {
  // Three cubes: "cortex" (scaled up), an unnamed node (the mesh name), "Cortex" again.
  const std::string t = cubes_gltf({{{"name", "cortex"}, {"scale", {2, 2, 2}}},
                                    {{"translation", {5, 0, 0}}},
                                    {{"name", "Cortex"}, {"translation", {10, 0, 0}}}});
  const TriangleMesh m = repaired_gltf(t);
  const auto parts = list_parts(m);
  ASSERT_EQ(parts.size(), 3u);
  EXPECT_EQ(parts[0].index, 1);
  EXPECT_EQ(parts[0].name, "cortex");
  EXPECT_EQ(parts[1].name, "cube mesh");
  EXPECT_EQ(parts[2].name, "Cortex #2");  // names compare case-insensitively
  for (const PartInfo& p : parts) {
    EXPECT_EQ(p.faces, 12);
    EXPECT_TRUE(p.closed);
    EXPECT_EQ(p.boundary_edges, 0);
  }
  EXPECT_NEAR(parts[0].area_mm2, 24, 1e-9);
  EXPECT_NEAR(parts[1].area_mm2, 6, 1e-9);

  // An open part reports its holes.
  std::vector<std::uint16_t> idx = test::cube_indices();
  idx.resize(30);  // drop the last two triangles (one side)
  const TriangleMesh open = repair_mesh(load_mesh_from_memory(test::cube_gltf("", 4, idx), "gltf", "open.gltf"));
  const auto op = list_parts(open);
  ASSERT_EQ(op.size(), 1u);
  EXPECT_FALSE(op[0].closed);
  EXPECT_EQ(op[0].boundary_edges, 4);
}

TEST(SelectPart, Selectors) {
  const std::string t = cubes_gltf({{{"name", "cortex"}, {"scale", {2, 2, 2}}},
                                    {{"name", "medulla"}, {"translation", {5, 0, 0}}},
                                    {{"name", "cortex"}, {"translation", {10, 0, 0}}}});
  const TriangleMesh m = repaired_gltf(t);
  const auto faces_x = [](const TriangleMesh& s) {
    double lo = 1e9;
    for (const Vec3& v : s.vertices) lo = std::min(lo, v.x);
    return lo;
  };
  // default with several parts: the largest, with a note saying so and how to change it.
  PartSelection d = select_part(m, "");
  EXPECT_EQ(d.chosen, (std::vector<int>{1}));
  EXPECT_EQ(d.mesh.num_faces(), 12);
  EXPECT_EQ(d.note,
            "3 parts; folding the largest, 'cortex' (12 faces); part all folds them together, a part's name or index "
            "picks one");
  EXPECT_EQ(select_part(m, "default").chosen, d.chosen);
  EXPECT_EQ(select_part(m, "largest").chosen, (std::vector<int>{1}));
  EXPECT_TRUE(select_part(m, "largest").note.empty());
  const PartSelection all = select_part(m, "all");
  EXPECT_EQ(all.chosen, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(all.mesh.num_faces(), 36);
  EXPECT_EQ(select_part(m, "2").chosen, (std::vector<int>{2}));
  EXPECT_NEAR(faces_x(select_part(m, "2").mesh), 5, 1e-12);
  EXPECT_EQ(select_part(m, "MEDULLA").chosen, (std::vector<int>{2}));
  // A group name picks every part of the group; a full label one part.
  const PartSelection cortex = select_part(m, "Cortex");
  EXPECT_EQ(cortex.chosen, (std::vector<int>{1, 3}));
  EXPECT_EQ(cortex.mesh.num_faces(), 24);
  EXPECT_EQ(select_part(m, "cortex #2").chosen, (std::vector<int>{3}));
  EXPECT_NEAR(faces_x(select_part(m, " cortex #2 ").mesh), 10, 1e-12);
  // Unknown selectors list the parts.
  for (const char* bad : {"0", "4", "-1", "capsule", "cortex #3"}) {
    try {
      select_part(m, bad);
      ADD_FAILURE() << bad;
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find("no part '" + std::string(bad) + "'"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("1 'cortex' (12 faces), 2 'medulla' (12 faces), 3 'cortex #2' (12 faces)"),
                std::string::npos)
          << e.what();
    }
  }
  // One closed part: default is all, nothing to say.
  const TriangleMesh one = repaired_gltf(cubes_gltf({{{"name", "only"}}}));
  const PartSelection o = select_part(one, "");
  EXPECT_EQ(o.chosen, (std::vector<int>{1}));
  EXPECT_TRUE(o.note.empty());
  EXPECT_EQ(o.mesh.num_faces(), 12);
}

TEST(SelectPart, UnnamedPartsAndCarriedAttributes) {
  // A mesh without groups, two separate triangles with colours: "part 1", "part 2".
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 0, 0}, {7, 0, 0}, {5, 2, 0}};
  m.faces = {{0, 1, 2}, {3, 4, 5}};
  m.face_colors = {Color{1, 0, 0, 1}, Color{0, 0, 1, 1}};
  m.source_face = {7, 9};
  const auto parts = list_parts(m);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].name, "part 1");
  EXPECT_EQ(parts[1].name, "part 2");
  EXPECT_FALSE(parts[0].closed);
  EXPECT_EQ(parts[0].boundary_edges, 3);
  const PartSelection s = select_part(m, "largest");  // the second triangle has area 2
  EXPECT_EQ(s.chosen, (std::vector<int>{2}));
  ASSERT_EQ(s.mesh.num_faces(), 1);
  EXPECT_EQ(s.mesh.num_vertices(), 3);
  ASSERT_EQ(s.mesh.face_colors.size(), 1u);
  EXPECT_FLOAT_EQ(s.mesh.face_colors[0].b, 1.0f);
  ASSERT_EQ(s.mesh.source_face.size(), 1u);
  EXPECT_EQ(s.mesh.source_face[0], 9);
  EXPECT_EQ(select_part(m, "PART 1").chosen, (std::vector<int>{1}));
}

TEST(SelectPart, TexturedPartKeepsItsUvs) {
  // The Duck is one textured part; selecting it by index keeps every attribute.
  const TriangleMesh duck = repair_mesh(load_mesh(test::model("gltf/Duck/glTF-Binary/Duck.glb")));
  const PartSelection s = select_part(duck, "1");
  ASSERT_TRUE(s.mesh.has_texture());
  EXPECT_EQ(s.mesh.num_faces(), duck.num_faces());
  EXPECT_EQ(s.mesh.face_uvs.size(), duck.face_uvs.size());
  EXPECT_EQ(s.mesh.face_group, duck.face_group);
  const auto parts = list_parts(duck);
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_EQ(parts[0].name, "LOD3spShape");
}

TEST(SelectPart, AtlasKidneyPartsAreNamedFromTheFile) {
  const TriangleMesh k = repair_mesh(load_mesh(test::model("atlas/VH_M_Kidney_R.glb")));
  const auto parts = list_parts(k);
  ASSERT_EQ(parts.size(), 14u);
  int faces = 0;
  bool capsule = false;
  for (const PartInfo& p : parts) {
    faces += p.faces;
    EXPECT_EQ(p.name.rfind("VH_M_", 0), 0u) << p.name;
    capsule = capsule || p.name == "VH_M_kidney_capsule_R";
  }
  EXPECT_TRUE(capsule);
  EXPECT_EQ(faces, k.num_faces());
  const PartSelection d = select_part(k, "");
  ASSERT_EQ(d.chosen.size(), 1u);
  EXPECT_NE(d.note.find("14 parts; folding the largest, '"), std::string::npos) << d.note;
}

}  // namespace
}  // namespace foldkit
