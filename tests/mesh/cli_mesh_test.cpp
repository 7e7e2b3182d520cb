// The info and simplify commands run as a user would: exit codes 0/1/2 and messages on stderr.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

#include "foldkit/mesh/load_mesh.hpp"
#include "foldkit/mesh/prepare_mesh.hpp"
#include "mesh_test_support.hpp"

namespace foldkit {
namespace {

struct CliRun {
  int code = -1;
  std::string out, err;
};

CliRun run(const std::string& args) {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string err_file = (dir / ("foldkit-cli-err-" + std::to_string(::getpid()))).string();
  const std::string cmd = std::string(FOLDKIT_BINARY) + " " + args + " 2>" + err_file;
  CliRun r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  FILE* e = std::fopen(err_file.c_str(), "r");
  if (e) {
    while ((n = fread(buf.data(), 1, buf.size(), e)) > 0) r.err.append(buf.data(), n);
    std::fclose(e);
  }
  std::remove(err_file.c_str());
  return r;
}

TEST(CliInfo, ReportsAClosedMeshAsJson) {
  // This GLB was written in millimetres (glTF's unit is the metre): --unit mm.
  const CliRun r = run("info " + test::model("organs/stomach_unindexed.glb") + " --unit mm --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["unit"], "mm");
  EXPECT_EQ(j["unit_auto"], false);
  EXPECT_EQ(j["faces"], 1810);
  ASSERT_EQ(j["parts"].size(), 1u);
  EXPECT_EQ(j["parts"][0]["faces"], 1810);
  EXPECT_EQ(j["parts"][0]["closed"], true);
  EXPECT_EQ(j["closed"], true);
  EXPECT_EQ(j["components"], 1);
  EXPECT_EQ(j["genus"], 0);
  EXPECT_GT(j["repair"]["welded_vertices"].get<int>(), 4000);
}

TEST(CliInfo, OpenMeshIsReportedNotRefused) {
  const CliRun r = run("info " + test::model("gltf/TriangleWithoutIndices/glTF/TriangleWithoutIndices.gltf"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("closed:      no"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("boundary edges:      3"), std::string::npos) << r.out;
}

TEST(CliInfo, UnitScalesTheSize) {
  const CliRun r = run("info " + test::model("classic/cube.off") + " --unit in --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const double x = j["bbox_size_mm"][0];
  const MeshReport rep = analyze_mesh(load_mesh(test::model("classic/cube.off")));
  EXPECT_NEAR(x, 25.4 * (rep.bbox_max.x - rep.bbox_min.x), 1e-9);
}

TEST(CliInfo, GltfIsInMetresByDefaultAndSaysSo) {
  const std::string f = test::model("gltf/Box/glTF-Binary/Box.glb");
  const CliRun r = run("info " + f + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["unit"], "m");
  EXPECT_EQ(j["unit_mm"], 1000);
  EXPECT_EQ(j["unit_auto"], true);
  EXPECT_NEAR(j["bbox_size_mm"][0].get<double>(), 1000, 1e-6);  // the Box is 1 x 1 x 1 m
  const CliRun t = run("info " + f);
  EXPECT_NE(t.out.find("unit:        m (the format's unit: glTF is in metres; --unit to change)"), std::string::npos)
      << t.out;
  const CliRun o = run("info " + test::model("classic/cube.off"));
  EXPECT_NE(o.out.find("unit:        mm (the format's unit; --unit to change)"), std::string::npos) << o.out;
  const CliRun mm = run("info " + f + " --unit mm --json");
  EXPECT_NEAR(nlohmann::json::parse(mm.out)["bbox_size_mm"][0].get<double>(), 1, 1e-9);
}

TEST(CliInfo, ListsTheNamedParts) {
  const std::string f = test::model("atlas/VH_M_Kidney_R.glb");
  const CliRun r = run("info " + f + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["parts"].size(), 14u);
  int faces = 0;
  for (const auto& p : j["parts"]) {
    faces += p["faces"].get<int>();
    EXPECT_EQ(p["name"].get<std::string>().rfind("VH_M_", 0), 0u) << p;
    EXPECT_TRUE(p.contains("boundary_edges") && p.contains("non_manifold_edges") && p.contains("area_mm2"));
  }
  EXPECT_EQ(faces, j["faces"].get<int>());
  EXPECT_EQ(j["parts"][0]["index"], 1);
  const CliRun t = run("info " + f);
  EXPECT_NE(t.out.find("parts:       14 "), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("VH_M_kidney_capsule_R"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find(" faces  closed"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find(" faces  open, "), std::string::npos) << t.out;
}

TEST(CliInfo, BadInputExitsOneWithTheFileInTheMessage) {
  const std::string f = test::model("broken/RecursiveNodes/RecursiveNodes.gltf");
  const CliRun r = run("info " + f);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find(f + ": node graph has a cycle"), std::string::npos) << r.err;
  EXPECT_EQ(run("info /nonexistent.obj").code, 1);
}

TEST(CliInfo, BadUsageExitsTwo) {
  EXPECT_EQ(run("info").code, 2);
  EXPECT_EQ(run("info " + test::model("classic/cube.off") + " --unit parsec").code, 2);
  const CliRun h = run("info --help");
  EXPECT_EQ(h.code, 0);
  EXPECT_NE(h.out.find("--json"), std::string::npos);
}

TEST(CliSimplify, WritesAValidMeshAtomically) {
  const auto dir = test::temp_dir("cli-simplify");
  for (const char* ext : {".obj", ".off", ".ply", ".stl"}) {
    const std::string out = (dir / (std::string("kidney") + ext)).string();
    const CliRun r = run("simplify " + test::model("organs/kidney_left.obj") + " --faces 200 -o " + out);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("200 faces"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("min angle"), std::string::npos) << r.out;
    const MeshReport rep = analyze_mesh(repair_mesh(load_mesh(out)));
    EXPECT_TRUE(rep.closed_manifold) << ext << ": " << rep.first_problem;
    EXPECT_EQ(rep.faces, 200) << ext;
  }
  // No temporary files are left beside the outputs.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 4);
  std::filesystem::remove_all(dir);
}

// A coloured model reads back from every output format; PLY keeps its face colours.
TEST(CliSimplify, ColouredModelReadsBack) {
  const auto dir = test::temp_dir("cli-simplify-colours");
  for (const char* ext : {".off", ".ply", ".obj", ".stl"}) {
    const std::string out = (dir / (std::string("duck") + ext)).string();
    const CliRun r = run("simplify " + test::model("gltf/Duck/glTF-Binary/Duck.glb") + " --faces 300 -o " + out);
    ASSERT_EQ(r.code, 0) << r.err;
    const TriangleMesh back = load_mesh(out);
    EXPECT_EQ(back.num_faces(), 300) << ext;
    if (std::string(ext) == ".ply") {
      EXPECT_EQ(back.face_colors.size(), back.faces.size());
    }
  }
  std::filesystem::remove_all(dir);
}

TEST(CliSimplify, JsonReportsShapeErrorAndNoSelfIntersection) {
  const auto dir = test::temp_dir("cli-simplify-json");
  const std::string out = (dir / "spleen.obj").string();
  const CliRun r = run("simplify " + test::model("atlas/VH_M_Spleen.glb") + " --faces 200 --json -o " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("faces"), 200);
  EXPECT_EQ(j.at("self_intersections"), 0);
  EXPECT_GT(j.at("hausdorff").at("symmetric").get<double>(), 0);
  EXPECT_GE(j.at("min_angle_deg").get<double>(), 10);
  EXPECT_FALSE(j.at("wrapped").get<bool>());
  std::filesystem::remove_all(dir);
}

TEST(CliSimplify, ExitCodes) {
  const auto dir = test::temp_dir("cli-simplify-codes");
  const std::string out = (dir / "x.obj").string();
  EXPECT_EQ(run("simplify " + test::model("classic/cube.off") + " -o " + out).code, 2) << "--faces missing";
  EXPECT_EQ(run("simplify " + test::model("classic/cube.off") + " --faces 2 -o " + out).code, 2);
  EXPECT_EQ(run("simplify " + test::model("organs/stomach.obj") + " --faces 100 -o " + (dir / "x.xyz").string()).code,
            2);
  const std::string triangle = test::model("gltf/TriangleWithoutIndices/glTF/TriangleWithoutIndices.gltf");
  const CliRun open = run("simplify " + triangle + " --faces 100 --repair none -o " + out);
  EXPECT_EQ(open.code, 1);
  EXPECT_NE(open.err.find("not a closed 2-manifold"), std::string::npos) << open.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  // By default (--repair auto) the open triangle is wrapped into a closed shell and said so.
  const CliRun wrapped = run("simplify " + triangle + " --faces 100 -o " + out);
  EXPECT_EQ(wrapped.code, 0) << wrapped.err;
  EXPECT_NE(wrapped.out.find("wrapped"), std::string::npos) << wrapped.out;
  EXPECT_TRUE(analyze_mesh(repair_mesh(load_mesh(out))).closed_manifold);
  EXPECT_EQ(run("simplify " + triangle + " --faces 100 --repair mend -o " + out).code, 2);
  EXPECT_EQ(run("simplify --help").code, 0);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace foldkit
