// Tests of the Bullet hinge simulation: the L-prism nets the certifier calls free / colliding,
// bunny-128 and the kidney organ (nets found by unfold, certified free), determinism, and the
// three outputs (plot, glTF animation, summary) plus the CLI.
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "foldkit/error.hpp"
#include "foldkit/fold/certify_path.hpp"
#include "foldkit/mesh/load_mesh.hpp"
#include "foldkit/mesh/mesh_topology.hpp"
#include "foldkit/net/build_net.hpp"
#include "foldkit/net/net_file.hpp"
#include "foldkit/net/spanning_tree.hpp"
#include "foldkit/simulate/l_prism_mesh.hpp"
#include "foldkit/simulate/plot_hinge_angles.hpp"
#include "foldkit/simulate/simulate_net.hpp"
#include "foldkit/simulate/simulation_gltf.hpp"
#include "foldkit/simulate/simulation_summary.hpp"
#include "foldkit/unfold/unfold.hpp"

using namespace foldkit;
namespace fs = std::filesystem;

namespace {

Net l_prism_net(TreeKind kind, std::uint64_t seed) {
  const TriangleMesh mesh = make_l_prism_mesh();
  const MeshTopology topo = build_topology(mesh);
  SpanningTreeOptions so;
  so.kind = kind;
  so.seed = seed;
  return build_net(mesh, topo, spanning_tree(mesh, topo, so));
}
// Found by trying BFS / DFS / random trees: the DFS tree folds freely on the uniform path, the
// random tree with seed 4 collides half-way (faces 2 and 20 at t ~ 0.59), not in the flat state.
Net free_net() { return l_prism_net(TreeKind::DepthFirst, 1); }
Net colliding_net() { return l_prism_net(TreeKind::Random, 4); }

// A net of the model that the certified checker proves free on `path`, found by unfold.
Net certified_net(const std::string& model, double unit_mm, FoldPath path) {
  LoadOptions lo;
  lo.unit_mm = unit_mm;
  UnfoldOptions uo;
  uo.path = path;
  uo.jobs = 1;
  uo.polish_seconds = 0;
  uo.stop.seconds = 60;
  const UnfoldResult u = unfold_mesh(load_mesh(model, lo), uo);
  EXPECT_EQ(u.status, Outcome::Found);
  return u.net;
}

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("foldkit_test_simulate_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST(LPrismMesh, IsAClosedSolidOf28Triangles) {
  const TriangleMesh m = make_l_prism_mesh(10, 5);
  EXPECT_EQ(m.num_faces(), 28);
  EXPECT_EQ(m.num_vertices(), 16);
  const MeshTopology topo = build_topology(m);  // throws unless closed and consistently oriented
  EXPECT_EQ(topo.num_edges(), 42);              // Euler: V - E + F = 2
  // Outward orientation: the signed volume is the L's area (3 squares) times the depth.
  double vol = 0;
  for (const Face& f : m.faces) vol += dot(m.vertices[f[0]], cross(m.vertices[f[1]], m.vertices[f[2]])) / 6;
  EXPECT_NEAR(vol, 3 * 10 * 10 * 5, 1e-9);
}

TEST(Simulate, CertifiedFreeNetReachesFoldedStateWithoutContact) {
  const Net net = free_net();
  ASSERT_EQ(certify_path(net, FoldPath::Uniform).verdict.status, PathVerdict::Status::Free);
  SimulateOptions o;
  const SimulationResult r = simulate_net(net, o);
  EXPECT_EQ(r.status, Outcome::Found);
  EXPECT_EQ(r.steps, o.steps);
  EXPECT_EQ(r.hinge_face.size(), 27u);
  ASSERT_EQ(r.angle_deg.size(), std::size_t(o.steps + 1));
  for (double a : r.angle_deg.front()) EXPECT_NEAR(a, 0, 1e-3);  // starts flat
  EXPECT_TRUE(r.reached_folded);
  EXPECT_LE(r.max_angle_error_deg, o.angle_tolerance_deg);
  EXPECT_FALSE(r.first_contact.has_value()) << "contact " << r.first_contact->face_a << "-" << r.first_contact->face_b
                                            << " at step " << r.first_contact->step;
  EXPECT_TRUE(r.contacts.empty());
  // The faces end where the model has them, and followed the uniform path on the way.
  EXPECT_LT(r.max_vertex_error_mm, 0.05);
  EXPECT_LT(r.max_path_deviation_mm, 1.0);  // the L is 40 x 40 x 20 mm
}

// The 127-hinge chain the old maximal-coordinate hinge solver could not hold together.
TEST(Simulate, Bunny128UniformNetReachesFoldedStateWithoutContact) {
  const Net net = certified_net(std::string(FOLDKIT_SHARED_MODELS) + "/paper/bunny-128.off", 10, FoldPath::Uniform);
  ASSERT_EQ(net.num_faces(), 128);
  ASSERT_EQ(certify_path(net, FoldPath::Uniform).verdict.status, PathVerdict::Status::Free);
  SimulateOptions o;
  o.steps = 150;  // ~1.2 degrees per step at full speed; the defaults take 600
  const SimulationResult r = simulate_net(net, o);
  EXPECT_EQ(r.hinge_face.size(), 127u);
  EXPECT_TRUE(r.reached_folded);
  EXPECT_LE(r.max_angle_error_deg, o.angle_tolerance_deg);
  EXPECT_FALSE(r.first_contact.has_value()) << "contact " << r.first_contact->face_a << "-" << r.first_contact->face_b
                                            << " at step " << r.first_contact->step;
  // Reduced coordinates and an exact solve: the faces follow the certified path closely
  // (the bunny is 25 mm across).
  EXPECT_LT(r.max_path_deviation_mm, 0.25);
  EXPECT_LT(r.max_vertex_error_mm, 0.05);
}

TEST(Simulate, KidneyOrganNetReachesFoldedStateUnderLinearControl) {
  const Net net = certified_net(std::string(FOLDKIT_SOURCE_DIR) + "/examples/organs/kidney.obj", 1, FoldPath::Linear);
  ASSERT_GT(net.num_faces(), 150);
  ASSERT_EQ(certify_path(net, FoldPath::Linear).verdict.status, PathVerdict::Status::Free);
  SimulateOptions o;
  o.control = FoldPath::Linear;
  o.steps = 100;
  const SimulationResult r = simulate_net(net, o);
  EXPECT_TRUE(r.reached_folded);
  EXPECT_LE(r.max_angle_error_deg, o.angle_tolerance_deg);
  EXPECT_FALSE(r.first_contact.has_value()) << "contact " << r.first_contact->face_a << "-" << r.first_contact->face_b
                                            << " at step " << r.first_contact->step;
  EXPECT_LT(r.max_path_deviation_mm, 0.5);  // the kidney is ~100 mm across
}

TEST(Simulate, CertifiedCollidingNetReportsContact) {
  const Net net = colliding_net();
  const CertifyResult c = certify_path(net, FoldPath::Uniform);
  ASSERT_EQ(c.verdict.status, PathVerdict::Status::Collides);
  ASSERT_GT(c.verdict.time, 0.0);  // a collision while folding, not an overlapping layout
  const SimulationResult r = simulate_net(net, {});
  ASSERT_TRUE(r.first_contact.has_value());
  EXPECT_GT(r.first_contact->step, 0);
  EXPECT_GT(r.first_contact->depth_mm, r.contact_depth_mm);
  // The same pair the certifier found first.
  EXPECT_EQ(std::make_pair(r.first_contact->face_a, r.first_contact->face_b),
            std::make_pair(std::min(c.verdict.face_a, c.verdict.face_b), std::max(c.verdict.face_a, c.verdict.face_b)));
}

TEST(Simulate, OverlappingFlatLayoutIsContactAtStepZero) {
  const Net net = l_prism_net(TreeKind::BreadthFirst, 1);
  const CertifyResult c = certify_path(net, FoldPath::Uniform);
  ASSERT_EQ(c.verdict.status, PathVerdict::Status::Collides);
  ASSERT_EQ(c.verdict.time, 0.0);
  SimulateOptions o;
  o.steps = 20;
  const SimulationResult r = simulate_net(net, o);
  ASSERT_TRUE(r.first_contact.has_value());
  EXPECT_EQ(r.first_contact->step, 0);
}

TEST(Simulate, DeterministicForTheSameInputs) {
  const Net net = colliding_net();
  SimulateOptions o;
  o.steps = 150;
  const SimulationResult a = simulate_net(net, o), b = simulate_net(net, o);
  EXPECT_EQ(a.angle_deg, b.angle_deg);
  ASSERT_EQ(a.contacts.size(), b.contacts.size());
  for (std::size_t i = 0; i < a.contacts.size(); ++i) {
    EXPECT_EQ(a.contacts[i].face_a, b.contacts[i].face_a);
    EXPECT_EQ(a.contacts[i].step, b.contacts[i].step);
    EXPECT_EQ(a.contacts[i].depth_mm, b.contacts[i].depth_mm);
  }
  EXPECT_EQ(simulation_to_gltf(net, a), simulation_to_gltf(net, b));
}

TEST(Simulate, LinearControlFinishesAllHingesTogether) {
  // The octahedron's creases all have the same angle, so use the L (90 and 0 degree creases)
  // and check that under linear control the nonzero hinges pass half-way at the same step.
  const Net net = free_net();
  SimulateOptions o;
  o.control = FoldPath::Linear;
  o.steps = 300;
  const SimulationResult r = simulate_net(net, o);
  std::vector<int> halfway;
  for (std::size_t i = 0; i < r.hinge_face.size(); ++i) {
    if (std::abs(r.target_deg[i]) < 1) continue;
    for (std::size_t s = 0; s < r.angle_deg.size(); ++s)
      if (std::abs(r.angle_deg[s][i]) >= 0.5 * std::abs(r.target_deg[i])) {
        halfway.push_back(static_cast<int>(s));
        break;
      }
  }
  ASSERT_FALSE(halfway.empty());
  const auto [lo, hi] = std::minmax_element(halfway.begin(), halfway.end());
  EXPECT_LE(*hi - *lo, 3);
  EXPECT_TRUE(r.reached_folded);
}

TEST(Simulate, RejectsBadOptions) {
  const Net net = free_net();
  SimulateOptions o;
  o.steps = 0;
  EXPECT_THROW(simulate_net(net, o), UsageError);
  o = {};
  o.thickness_mm = -1;
  EXPECT_THROW(simulate_net(net, o), UsageError);
  o = {};
  o.limit_slack_deg = -0.5;
  EXPECT_THROW(simulate_net(net, o), UsageError);
  EXPECT_THROW(sim_solver_from_string("gauss"), UsageError);
  EXPECT_EQ(sim_solver_from_string(to_string(SimSolver::Iterative)), SimSolver::Iterative);
}

TEST(SimulateOutputs, PlotGltfAndSummary) {
  const Net net = colliding_net();
  SimulateOptions o;
  o.steps = 120;
  o.keyframe_every = 10;
  const SimulationResult r = simulate_net(net, o);
  const fs::path d = temp_dir("outputs");
  plot_hinge_angles(r, (d / "p.svg").string(), (d / "p.png").string(), {});
  const std::string png = slurp(d / "p.png"), svg = slurp(d / "p.svg");
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_NE(svg.find("<svg"), std::string::npos);

  // glTF: loads with tinygltf, one node per face, keyframes at the sampled steps.
  const std::string gltf = simulation_to_gltf(net, r);
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadASCIIFromString(&model, &err, &warn, gltf.data(), static_cast<unsigned>(gltf.size()), ""))
      << err;
  EXPECT_EQ(model.nodes.size(), std::size_t(net.num_faces()));
  ASSERT_EQ(model.animations.size(), 1u);
  EXPECT_EQ(model.animations[0].channels.size(), std::size_t(2 * net.num_faces()));
  EXPECT_EQ(r.keyframe_step.size(), std::size_t(o.steps / o.keyframe_every + 1));
  // The last translation keyframe of face 5 is its centroid's final place, in metres.
  const auto& ch = model.animations[0].channels[2 * 5];
  ASSERT_EQ(ch.target_path, "translation");
  const tinygltf::Accessor& acc = model.accessors[model.animations[0].samplers[ch.sampler].output];
  const tinygltf::BufferView& bv = model.bufferViews[acc.bufferView];
  const float* xyz = reinterpret_cast<const float*>(model.buffers[0].data.data() + bv.byteOffset) + 3 * (acc.count - 1);
  const Face& f5 = net.mesh.faces[5];
  const Vec3 c = (1.0 / 3.0) * (net.mesh.vertices[f5[0]] + net.mesh.vertices[f5[1]] + net.mesh.vertices[f5[2]]);
  const Vec3 want = 1e-3 * r.keyframe_pose.back()[5].apply(c);
  EXPECT_NEAR(xyz[0], want.x, 1e-6);
  EXPECT_NEAR(xyz[1], want.y, 1e-6);
  EXPECT_NEAR(xyz[2], want.z, 1e-6);

  const auto j = nlohmann::json::parse(simulation_summary_json("x.json", net, o, r));
  EXPECT_EQ(j["reached_folded"].get<bool>(), r.reached_folded);
  EXPECT_EQ(j["steps"].get<int>(), o.steps);
  EXPECT_TRUE(j.contains("max_angle_error_deg"));
  EXPECT_TRUE(j["first_contact"].is_null() || j["first_contact"]["faces"].size() == 2);
  fs::remove_all(d);
}

TEST(SimulateCli, WritesTheFourOutputs) {
  const fs::path d = temp_dir("cli");
  write_net_file((d / "free.net.json").string(), free_net());
  write_net_file((d / "coll.net.json").string(), colliding_net());
  const std::string bin = FOLDKIT_BINARY;
  const std::string run_free = bin + " simulate " + (d / "free.net.json").string() + " --steps 400 -o " +
                               (d / "free").string() + " > /dev/null 2>&1";
  const std::string run_coll = bin + " simulate " + (d / "coll.net.json").string() + " --steps 400 -o " +
                               (d / "coll.json").string() + " > /dev/null 2>&1";
  const int free_rc = std::system(run_free.c_str()), coll_rc = std::system(run_coll.c_str());
  EXPECT_EQ(WEXITSTATUS(free_rc), 0);
  EXPECT_EQ(WEXITSTATUS(coll_rc), 3);  // contact
  for (const char* ext : {".svg", ".png", ".gltf", ".json"}) {
    EXPECT_TRUE(fs::exists(d / (std::string("free") + ext))) << ext;
    EXPECT_TRUE(fs::exists(d / (std::string("coll") + ext))) << ext;
  }
  const auto jf = nlohmann::json::parse(slurp(d / "free.json")), jc = nlohmann::json::parse(slurp(d / "coll.json"));
  EXPECT_TRUE(jf["reached_folded"].get<bool>());
  EXPECT_TRUE(jf["first_contact"].is_null());
  EXPECT_FALSE(jc["first_contact"].is_null());
  fs::remove_all(d);
}
