#include "foldkit/mesh/simplify_mesh.hpp"

#include <gtest/gtest.h>

#include "foldkit/mesh/find_self_intersections.hpp"
#include "foldkit/mesh/load_mesh.hpp"
#include "foldkit/mesh/mesh_topology.hpp"
#include "foldkit/mesh/prepare_mesh.hpp"
#include "foldkit/mesh/shape_generators.hpp"
#include "foldkit/mesh/wrap_mesh.hpp"
#include "foldkit/error.hpp"
#include "mesh_test_support.hpp"

namespace foldkit {
namespace {

void expect_valid(const SimplifyResult& s, const TriangleMesh& input, int target, const std::string& what) {
  const MeshReport r = analyze_mesh(s.mesh);
  EXPECT_TRUE(r.closed_manifold) << what << ": " << r.first_problem;
  EXPECT_EQ(r.components, 1) << what;
  EXPECT_EQ(r.genus, analyze_mesh(input).genus) << what;
  EXPECT_LE(s.mesh.num_faces(), target) << what;
  EXPECT_GE(s.mesh.num_faces(), target - 2) << what;
  EXPECT_TRUE(s.reached_target) << what;
  EXPECT_GT(s.min_angle_deg, 1.0) << what << " has slivers";
  EXPECT_GT(r.volume_mm3, 0) << what << " turned inside out";
  ASSERT_EQ(s.mesh.source_face.size(), s.mesh.faces.size()) << what;
  for (int f : s.mesh.source_face) {
    EXPECT_GE(f, 0);
    EXPECT_LT(f, input.num_faces());
  }
  EXPECT_NO_THROW(build_topology(s.mesh, what));
  EXPECT_EQ(find_self_intersections(s.mesh).pairs, 0) << what << " intersects itself";
  // The shape error is measured and small at papercraft sizes.
  EXPECT_GT(s.shape_error.symmetric, 0) << what;
  EXPECT_LT(s.shape_error.symmetric, 0.08) << what;
  EXPECT_LE(s.shape_error.to_reference, s.shape_error.symmetric);
}

TEST(SimplifyMesh, OrgansToPapercraftSizes) {
  for (const char* name : {"organs/stomach.obj", "organs/kidney_left.obj", "organs/heart_left_ventricle.obj",
                           "organs/stomach_unindexed.glb"}) {
    const TriangleMesh input = prepare_closed_mesh(load_mesh(test::model(name)), name);
    for (int target : {150, 200, 250}) {
      SimplifyOptions opt;
      opt.target_faces = target;
      const SimplifyResult s = simplify_mesh(input, opt);
      EXPECT_EQ(s.input_faces, input.num_faces());
      expect_valid(s, input, target, std::string(name) + " -> " + std::to_string(target));
      // The volume stays close to the original: quadric decimation keeps the shape.
      const double v0 = analyze_mesh(input).volume_mm3, v1 = analyze_mesh(s.mesh).volume_mm3;
      EXPECT_NEAR(v1 / v0, 1.0, 0.2) << name << " " << target;
      EXPECT_GE(s.min_angle_deg, 10.0) << name << " " << target;
    }
  }
}

// The atlas spleen is a clean closed 2-manifold that a collapse-only simplifier crosses through
// itself at 200 faces (3 pairs before the collapse guard).
TEST(SimplifyMesh, AtlasSpleenNeverIntersectsItself) {
  LoadOptions lo;
  lo.unit_mm = 1000;
  const TriangleMesh input = prepare_closed_mesh(load_mesh(test::model("atlas/VH_M_Spleen.glb"), lo), "spleen");
  ASSERT_EQ(find_self_intersections(input).pairs, 0);
  for (int target : {150, 200, 300}) {
    SimplifyOptions opt;
    opt.target_faces = target;
    expect_valid(simplify_mesh(input, opt), input, target, "spleen -> " + std::to_string(target));
  }
}

TEST(SimplifyMesh, RefusesAnInputThatIntersectsItself) {
  TriangleMesh m = make_icosphere(3, 20.0);
  m.vertices[0] = -1.5 * m.vertices[0];  // pulled through the far side
  ASSERT_GT(find_self_intersections(m).pairs, 0);
  SimplifyOptions opt;
  opt.target_faces = 100;
  EXPECT_THROW(simplify_mesh(m, opt), InputError);
}

TEST(SimplifyMesh, BunnyTo64And128) {
  const TriangleMesh input = prepare_closed_mesh(load_mesh(test::model("classic/bunny-3674.obj")), "bunny");
  for (int target : {64, 128}) {
    SimplifyOptions opt;
    opt.target_faces = target;
    expect_valid(simplify_mesh(input, opt), input, target, "bunny -> " + std::to_string(target));
  }
}

TEST(SimplifyMesh, SmallMeshIsReturnedUnchanged) {
  const TriangleMesh cube = prepare_closed_mesh(load_mesh(test::model("classic/cube.off")), "cube");
  SimplifyOptions opt;
  opt.target_faces = 200;
  const SimplifyResult s = simplify_mesh(cube, opt);
  EXPECT_EQ(s.mesh.num_faces(), 12);
  EXPECT_NEAR(s.min_angle_deg, 45.0, 1e-9);
}

TEST(SimplifyMesh, ColoursFollowTheSourceFaces) {
  TriangleMesh duck = prepare_closed_mesh(load_mesh(test::model("gltf/Duck/glTF-Binary/Duck.glb")), "duck");
  ASSERT_EQ(duck.face_colors.size(), duck.faces.size());
  // The Duck crosses itself near its eye (4 face pairs): simplify refuses it as it is, and takes
  // its wrap.
  SimplifyOptions opt;
  opt.target_faces = 300;
  EXPECT_THROW(simplify_mesh(duck, opt), InputError);
  duck = wrap_mesh(duck).mesh;
  const SimplifyResult s = simplify_mesh(duck, opt);
  ASSERT_EQ(s.mesh.face_colors.size(), s.mesh.faces.size());
  EXPECT_LE(s.mesh.num_faces(), 300);
}

}  // namespace
}  // namespace foldkit
