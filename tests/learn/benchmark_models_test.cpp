// The generated benchmark models of the learn tables (mesh/shape_generators.hpp): closed,
// outward, genus 0, the face counts of the paper's Moneybox-48 and Fish-96, and identical to
// the committed example files.
#include <gtest/gtest.h>

#include <map>

#include "foldkit/mesh/load_mesh.hpp"
#include "foldkit/mesh/mesh_topology.hpp"
#include "foldkit/mesh/shape_generators.hpp"

namespace foldkit {
namespace {

double signed_volume(const TriangleMesh& m) {
  double v = 0;
  for (const Face& f : m.faces) v += dot(m.vertices[f[0]], cross(m.vertices[f[1]], m.vertices[f[2]])) / 6;
  return v;
}

void expect_closed_genus0(const TriangleMesh& m) {
  std::map<std::pair<int, int>, int> half_edges;
  for (const Face& f : m.faces)
    for (int k = 0; k < 3; ++k) ++half_edges[{f[k], f[(k + 1) % 3]}];
  for (const auto& [e, count] : half_edges) {
    EXPECT_EQ(count, 1) << m.name;
    EXPECT_TRUE(half_edges.count({e.second, e.first})) << m.name << ": open edge";
  }
  EXPECT_EQ(m.num_vertices() - static_cast<int>(half_edges.size()) / 2 + m.num_faces(), 2) << m.name;
}

TEST(BenchmarkModels, MoneyboxIsABoxWithASlot) {
  const TriangleMesh m = make_slotted_box();
  EXPECT_EQ(m.num_faces(), 48);
  expect_closed_genus0(m);
  const SlottedBoxOptions o;
  EXPECT_NEAR(signed_volume(m), o.sx * o.sy * o.sz - o.slot_x * o.slot_y * o.slot_depth, 1e-6);
  SlottedBoxOptions more;
  more.side_rows = 4, more.slot_rows = 2;
  EXPECT_EQ(make_slotted_box(more).num_faces(), 16 + 8 * 6);
  more.slot_depth = more.sz;
  EXPECT_THROW(make_slotted_box(more), std::invalid_argument);
}

TEST(BenchmarkModels, FishIsClosedAndOutward) {
  const TriangleMesh m = make_fish();
  EXPECT_EQ(m.num_faces(), 96);
  expect_closed_genus0(m);
  EXPECT_GT(signed_volume(m), 0);
  FishOptions o;
  o.segments = 6;
  EXPECT_EQ(make_fish(o).num_faces(), 72);
}

TEST(BenchmarkModels, CommittedExamplesAreTheGeneratedMeshes) {
  for (const auto& [file, mesh] : {std::pair{"moneybox-48.off", make_slotted_box()}, {"fish-96.off", make_fish()}}) {
    const TriangleMesh loaded = load_mesh(std::string(FOLDKIT_SOURCE_DIR) + "/examples/geometry/" + file);
    ASSERT_EQ(loaded.num_faces(), mesh.num_faces()) << file;
    ASSERT_EQ(loaded.num_vertices(), mesh.num_vertices()) << file;
    for (int i = 0; i < mesh.num_vertices(); ++i) EXPECT_LT(norm(loaded.vertices[i] - mesh.vertices[i]), 1e-3) << file;
  }
}

}  // namespace
}  // namespace foldkit
