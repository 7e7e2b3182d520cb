#include "foldkit/net/net_file.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "foldkit/error.hpp"
#include "foldkit/net/build_net.hpp"
#include "foldkit/net/spanning_tree.hpp"
#include "test_meshes.hpp"

namespace foldkit {
namespace {

Net sample_net() {
  const TriangleMesh mesh = test::l_prism_mesh();
  const MeshTopology topo = build_topology(mesh);
  Net net = build_net(mesh, topo, spanning_tree(mesh, topo, {TreeKind::BreadthFirst, 3, -1}));
  net.seed = 42;
  net.source = "l.off";
  net.generator = "test";
  PathVerdict v;
  v.status = PathVerdict::Status::Collides;
  v.face_a = 1;
  v.face_b = 7;
  v.time = 0.25;
  v.colliding_pairs = 2;
  net.verdicts["linear"] = v;
  net.quality["hull_area_ratio"] = 0.5;
  net.extras_json = R"({"unfold":{"restarts":3}})";
  return net;
}

TEST(NetFile, RoundTripKeepsEveryField) {
  const Net net = sample_net();
  const Net back = net_from_json(net_to_json(net), "mem");
  EXPECT_EQ(back.parent, net.parent);
  ASSERT_EQ(back.flat.size(), net.flat.size());
  for (size_t f = 0; f < net.flat.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      EXPECT_DOUBLE_EQ(back.flat[f][k].x, net.flat[f][k].x);
      EXPECT_DOUBLE_EQ(back.flat[f][k].y, net.flat[f][k].y);
    }
  EXPECT_EQ(back.fold_angle, net.fold_angle);
  EXPECT_EQ(back.seed, net.seed);
  EXPECT_EQ(back.source, "l.off");
  EXPECT_EQ(back.verdicts.at("linear").status, PathVerdict::Status::Collides);
  EXPECT_EQ(back.verdicts.at("linear").face_b, 7);
  EXPECT_DOUBLE_EQ(back.verdicts.at("linear").time, 0.25);
  EXPECT_DOUBLE_EQ(back.quality.at("hull_area_ratio"), 0.5);
  EXPECT_EQ(nlohmann::json::parse(back.extras_json)["unfold"]["restarts"], 3);
  EXPECT_EQ(back.mesh.name, net.mesh.name);
}

TEST(NetFile, HasTheFieldsOtherToolsRelyOn) {
  const auto j = nlohmann::json::parse(net_to_json(sample_net()));
  for (const char* f : {"vertices", "faces", "parent", "flat", "fold_angle", "seed", "verdicts"})
    EXPECT_TRUE(j.contains(f)) << f;
  EXPECT_EQ(j["faces"].size(), 28u);
  EXPECT_EQ(j["flat"][0].size(), 3u);
  EXPECT_EQ(j["flat"][0][0].size(), 2u);
}

void expect_rejected(const std::string& text, const std::string& fragment) {
  try {
    net_from_json(text, "bad.json");
    ADD_FAILURE() << "accepted: " << fragment;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(NetFile, RejectsMalformedNetsWithClearMessages) {
  const auto good = nlohmann::json::parse(net_to_json(sample_net()));
  expect_rejected("{not json", "not valid JSON");
  expect_rejected("[]", "object");
  auto j = good;
  j.erase("parent");
  expect_rejected(j.dump(), "missing field \"parent\"");
  j = good;
  j["faces"][3][1] = 999;
  expect_rejected(j.dump(), "refers to vertex 999");
  j = good;
  j["vertices"][0][0] = "x";
  expect_rejected(j.dump(), "must be a number");
  j = good;
  j["parent"][5] = 100;
  expect_rejected(j.dump(), "out of range");
  j = good;
  // Mirror the layout: every triangle becomes clockwise.
  for (auto& tri : j["flat"])
    for (auto& p : tri) p[0] = -p[0].get<double>();
  expect_rejected(j.dump(), "clockwise");
  j = good;
  j["flat"][4][2][0] = j["flat"][4][2][0].get<double>() + 1.0;
  expect_rejected(j.dump(), "not congruent");
  j = good;
  // Move one whole child triangle: congruent and counter-clockwise, but off its crease.
  for (auto& p : j["flat"][7]) p[1] = p[1].get<double>() + 50.0;
  expect_rejected(j.dump(), "does not share its crease");
}

TEST(NetFile, WriteIsAtomicAndReadable) {
  const std::string path = ::testing::TempDir() + "/roundtrip.net.json";
  write_net_file(path, sample_net());
  EXPECT_EQ(read_net_file(path).num_faces(), 28);
  EXPECT_THROW(read_net_file(::testing::TempDir() + "/missing.json"), InputError);
  EXPECT_THROW(write_net_file("/nonexistent-dir/x.json", sample_net()), OutputError);
}

}  // namespace
}  // namespace foldkit
