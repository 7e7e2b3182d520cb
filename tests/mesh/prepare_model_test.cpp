#include "foldkit/mesh/prepare_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "foldkit/error.hpp"
#include "foldkit/mesh/load_mesh.hpp"
#include "foldkit/mesh/shape_generators.hpp"
#include "mesh_test_support.hpp"

namespace foldkit {
namespace {

void expect_foldable(const PreparedModel& p, const std::string& what) {
  const MeshReport r = analyze_mesh(p.mesh);
  EXPECT_TRUE(r.closed_manifold) << what << ": " << r.first_problem;
  EXPECT_GT(r.volume_mm3, 0) << what;
  EXPECT_EQ(find_self_intersections(p.mesh).pairs, 0) << what;
}

TEST(PrepareModel, CleanModelIsKeptAsItIs) {
  const TriangleMesh sphere = make_icosphere(2, 30.0);
  const PreparedModel p = prepare_model(sphere, "sphere");
  expect_foldable(p, "sphere");
  EXPECT_FALSE(p.wrapped);
  EXPECT_FALSE(p.simplified);
  EXPECT_EQ(p.mesh.num_faces(), sphere.num_faces());
  EXPECT_EQ(p.shape_error.symmetric, 0);
  EXPECT_TRUE(p.notes.empty());
}

TEST(PrepareModel, SelfIntersectingModelIsWrappedOrRefused) {
  TriangleMesh m = make_icosphere(3, 20.0);
  m.vertices[0] = -1.5 * m.vertices[0];
  PrepareOptions o;
  o.target_faces = 200;
  const PreparedModel p = prepare_model(m, "dented", o);
  expect_foldable(p, "dented");
  EXPECT_TRUE(p.wrapped);
  EXPECT_GT(p.part_self_intersections, 0);
  EXPECT_LE(p.mesh.num_faces(), 200);
  ASSERT_FALSE(p.notes.empty());
  EXPECT_NE(p.notes.back().find("wrapped"), std::string::npos) << p.notes.back();
  EXPECT_NE(p.notes.back().find("self-intersection"), std::string::npos) << p.notes.back();

  o.repair = RepairMode::None;
  try {
    prepare_model(m, "dented.obj", o);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no net can fold into a mesh that intersects itself"), std::string::npos)
        << e.what();
  }
}

TEST(PrepareModel, OpenModelIsRefusedWithRepairNone) {
  TriangleMesh m = make_icosphere(2, 20.0);
  m.faces.pop_back();
  PrepareOptions o;
  o.repair = RepairMode::None;
  try {
    prepare_model(m, "open.obj", o);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a closed 2-manifold"), std::string::npos) << e.what();
  }
  o.repair = RepairMode::Auto;
  const PreparedModel p = prepare_model(m, "open.obj", o);
  expect_foldable(p, "open");
  EXPECT_TRUE(p.wrapped);
}

TEST(PrepareModel, WrapAlwaysWrapsWhenAsked) {
  PrepareOptions o;
  o.repair = RepairMode::Wrap;
  o.target_faces = 100;
  const PreparedModel p = prepare_model(make_grid_box(4), "box", o);
  expect_foldable(p, "box");
  EXPECT_TRUE(p.wrapped);
  EXPECT_GT(p.shape_error.symmetric, 0);
  EXPECT_LT(p.shape_error.symmetric, 0.1);
}

TEST(PrepareModel, RepairModeNames) {
  EXPECT_EQ(repair_mode_from_string("auto"), RepairMode::Auto);
  EXPECT_EQ(repair_mode_from_string("wrap"), RepairMode::Wrap);
  EXPECT_EQ(repair_mode_from_string("none"), RepairMode::None);
  EXPECT_THROW(repair_mode_from_string("fix"), UsageError);
  EXPECT_EQ(to_string(RepairMode::Wrap), "wrap");
}

// Two spheres as one mesh: a large one and a small one, placed at `small_centre`.
TriangleMesh sphere_and_small_sphere(Vec3 small_centre) {
  TriangleMesh m = make_icosphere(3, 30.0);
  const TriangleMesh small = make_icosphere(1, 3.0);
  const int base = m.num_vertices();
  for (const Vec3& v : small.vertices) m.vertices.push_back(v + small_centre);
  for (const Face& f : small.faces) m.faces.push_back({f[0] + base, f[1] + base, f[2] + base});
  return m;
}

// The largest part is folded alone only when it hides the others inside its closed volume; a
// part that merely sits in its bounding box (in a cup, or here in a sphere's box corner) shows.
TEST(PrepareModel, DefaultPartIsTheLargestOnlyWhenItHidesTheOthers) {
  for (const bool inside : {true, false}) {
    const TriangleMesh m = repair_mesh(sphere_and_small_sphere(inside ? Vec3{5, 0, 0} : Vec3{22, 22, 22}));
    const auto parts = list_parts(m);
    ASSERT_EQ(parts.size(), 2u);
    std::string note;
    EXPECT_EQ(resolve_part_selector(m, parts, "", &note), inside ? "largest" : "all") << note;
    EXPECT_NE(note.find(inside ? "which encloses the others" : "show through the largest"), std::string::npos) << note;
    EXPECT_EQ(resolve_part_selector(m, parts, "2"), "2");
  }
}

// The atlas kidney's capsule is a thin closed membrane shaped as a cup, open at the hilum, with
// the renal column and pyramids in the cup. Folded alone it wrapped into a shell 0.3-0.7 mm
// thick (volume 5,600-10,800 mm^3 at 200-1,000 faces); all parts together give the solid organ.
// An atlas GLB (metres) prepared with the default settings at `faces` faces.
PreparedModel prepared_atlas(const TriangleMesh& raw, int faces) {
  PrepareOptions o;
  o.target_faces = faces;
  return prepare_model(raw, raw.name, o);
}

TriangleMesh load_atlas(const std::string& rel) {
  LoadOptions lo;
  lo.unit_mm = 1000;
  return load_mesh(test::model(rel), lo);
}

TEST(PrepareModel, AtlasKidneyIsFoldedAsTheSolidOrganItLooksLike) {
  const PreparedModel p = prepared_atlas(load_atlas("atlas/VH_M_Kidney_R.glb"), 500);
  expect_foldable(p, "kidney");
  EXPECT_EQ(p.parts.size(), 14u);
  const MeshReport r = analyze_mesh(p.mesh);
  EXPECT_GT(2 * r.volume_mm3 / r.area_mm2, 10.0) << r.volume_mm3 << " mm^3, " << r.area_mm2 << " mm^2";
}

// A wrap coarser than the face count asked (its alpha raised for wide open borders) says so.
TEST(PrepareModel, AWrapWithFewerFacesThanAskedSaysSo) {
  const TriangleMesh raw = load_atlas("atlas/VH_F_Urinary_Bladder.glb");
  const PreparedModel p = prepared_atlas(raw, 2000);
  ASSERT_LT(p.mesh.num_faces(), 2000);
  const std::string held = "the wrap holds " + std::to_string(p.mesh.num_faces()) + " faces, fewer than the 2000 asked";
  EXPECT_TRUE(std::any_of(p.notes.begin(), p.notes.end(),
                          [&](const std::string& n) { return n.find(held) != std::string::npos; }));
  const PreparedModel q = prepared_atlas(raw, 200);  // the same wrap, simplified: no such note
  EXPECT_TRUE(std::none_of(q.notes.begin(), q.notes.end(),
                           [](const std::string& n) { return n.find("the wrap holds") != std::string::npos; }));
}

// Every atlas organ (several parts, open borders, non-manifold edges, or a spleen that
// simplifies into itself) becomes a foldable 200-face mesh with the default settings.
TEST(PrepareModel, AtlasOrgansBecomeFoldable) {
  for (const char* name : {"atlas/VH_F_Heart.glb", "atlas/VH_M_Kidney_R.glb", "atlas/VH_F_Pancreas.glb",
                           "atlas/VH_F_Urinary_Bladder.glb", "atlas/VH_F_Uterus.glb", "atlas/VH_M_Spleen.glb"}) {
    LoadOptions lo;
    lo.unit_mm = 1000;  // glTF is in metres
    const TriangleMesh raw = load_mesh(test::model(name), lo);
    PrepareOptions o;
    o.target_faces = 200;
    const PreparedModel p = prepare_model(raw, name, o);
    expect_foldable(p, name);
    EXPECT_EQ(analyze_mesh(p.mesh).components, 1) << name;
    EXPECT_LE(p.mesh.num_faces(), 200) << name;
    EXPECT_GE(p.mesh.num_faces(), 150) << name;
    // Measured (docs/benchmarks.md, corpus table): 4.7-20 % (the heart's valves and inner walls
    // vanish inside the wrap of all its parts; the kidney capsule's deep, narrow hilum is more
    // than alpha deep and is bridged); min angles 4-12 degrees.
    EXPECT_LT(p.shape_error.symmetric, 0.25) << name;
    EXPECT_GE(p.min_angle_deg, 3.0) << name;
  }
}

}  // namespace
}  // namespace foldkit
