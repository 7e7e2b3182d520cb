#include "foldkit/fold/export_net.hpp"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "foldkit/net/build_net.hpp"
#include "foldkit/net/spanning_tree.hpp"
#include "test_meshes.hpp"

namespace foldkit {
namespace {

Net l_net() {
  const TriangleMesh mesh = test::l_prism_mesh();
  const MeshTopology topo = build_topology(mesh);
  return build_net(mesh, topo, spanning_tree(mesh, topo, {}));
}

TEST(ExportFold, CreasesAndBoundaryMatchTheNet) {
  const Net net = l_net();
  const auto j = nlohmann::json::parse(net_to_fold(net));
  EXPECT_EQ(j["faces_vertices"].size(), 28u);
  int creases = 0, boundary = 0, valleys = 0;
  for (size_t e = 0; e < j["edges_assignment"].size(); ++e) {
    const std::string a = j["edges_assignment"][e];
    if (a == "B") ++boundary;
    else ++creases;
    if (a == "V") {
      ++valleys;
      EXPECT_GT(j["edges_foldAngle"][e].get<double>(), 0);  // FOLD: valley positive
    }
  }
  EXPECT_EQ(creases, 27);  // one per tree edge
  // Every cut edge has two sides on the boundary: 2 * (E - F + 1) segments.
  EXPECT_EQ(boundary, 2 * (42 - 28 + 1));
  EXPECT_LE(valleys, 1);
  // Euler: a tree of triangles is a disc: V - E + F = 1.
  EXPECT_EQ(static_cast<int>(j["vertices_coords"].size()) - static_cast<int>(j["edges_vertices"].size()) + 28, 1);
}

TEST(ExportGltf, AnimationLoadsAndEndsOnTheMesh) {
  const Net net = l_net();
  const std::string text = net_to_gltf_animation(net, {FoldPath::Linear, 10, 2.0});
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadASCIIFromString(&model, &err, &warn, text.c_str(), static_cast<unsigned>(text.size()), ""))
      << err;
  ASSERT_EQ(model.nodes.size(), 28u);
  ASSERT_EQ(model.animations.size(), 1u);
  EXPECT_EQ(model.animations[0].channels.size(), 56u);
  // Every face ends at its mesh position (identity motion) and starts moved (it was folded flat).
  auto keyframe = [&](int sampler, int frame, int width) {
    const auto& acc = model.accessors[model.animations[0].samplers[sampler].output];
    const auto& view = model.bufferViews[acc.bufferView];
    return reinterpret_cast<const float*>(model.buffers[0].data.data() + view.byteOffset) + width * frame;
  };
  int moved = 0;
  for (int f = 0; f < 28; ++f) {
    const float* q_end = keyframe(2 * f, 9, 4);
    const float* t_end = keyframe(2 * f + 1, 9, 3);
    EXPECT_NEAR(std::abs(q_end[3]), 1.0, 1e-6) << f;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(t_end[k], 0, 1e-6) << f;
    if (std::abs(keyframe(2 * f, 0, 4)[3]) < 0.9999) ++moved;
  }
  EXPECT_GT(moved, 20);
}

}  // namespace
}  // namespace foldkit
