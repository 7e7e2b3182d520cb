#include <algorithm>
// The net, check, unfold and export commands as a user runs them: exit codes, messages, files.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include "foldkit/net/net_file.hpp"
#include "foldkit/unfold/unfold.hpp"
#include "run_cli.hpp"

namespace {

namespace fs = std::filesystem;

using foldkit::test::CliRun;
std::string tmp(const std::string& name) { return foldkit::test::cli_tmp(name); }
CliRun run(const std::string& args) { return foldkit::test::run_cli(args); }

std::string model(const std::string& rel) { return std::string(FOLDKIT_SHARED_MODELS) + "/" + rel; }
std::string example(const std::string& rel) { return std::string(FOLDKIT_SOURCE_DIR) + "/examples/" + rel; }
TEST(NetCommand, WritesANetThatCheckReads) {
  const std::string net = tmp("octa.net.json");
  const CliRun r = run("net " + example("geometry/octahedron.off") + " --tree bfs -o " + net);
  ASSERT_EQ(r.code, 0) << r.err;
  const foldkit::Net n = foldkit::read_net_file(net);
  EXPECT_EQ(n.num_faces(), 8);
  const CliRun c = run("check " + net + " --json");
  EXPECT_EQ(c.code, 0) << c.out << c.err;  // every octahedron BFS net folds
  const auto j = nlohmann::json::parse(c.out);
  EXPECT_EQ(j["verdicts"]["linear"]["status"], "free");
  EXPECT_EQ(j["verdicts"]["uniform"]["status"], "free");
}

TEST(CheckCommand, ExitsThreeWhenThePathCollides) {
  const std::string net = tmp("bunny-bfs.net.json");
  if (!fs::exists(model("paper/bunny-128.off"))) GTEST_SKIP();
  ASSERT_EQ(run("net " + model("paper/bunny-128.off") + " -o " + net).code, 0);
  const CliRun c = run("check " + net + " --path linear");
  EXPECT_EQ(c.code, 3);
  EXPECT_NE(c.out.find("collides"), std::string::npos);
  EXPECT_NE(c.out.find("flat layout overlaps"), std::string::npos);
}

TEST(CheckCommand, BadInputExitsOneNamingTheFile) {
  const std::string bad = tmp("broken.net.json");
  std::ofstream(bad) << "{\"vertices\": 3}";
  const CliRun c = run("check " + bad);
  EXPECT_EQ(c.code, 1);
  EXPECT_NE(c.err.find(bad), std::string::npos) << c.err;
  EXPECT_EQ(run("check " + tmp("missing.net.json")).code, 1);
  EXPECT_EQ(run("check " + bad + " --path sideways").code, 2);
}

TEST(UnfoldCommand, FindsACertifiedNetAndRecordsSeedTimeAndVerdict) {
  const std::string net = tmp("l.net.json");
  const CliRun r = run("unfold " + example("geometry/l-shape.off") + " --seed 3 --time-limit 30 -o " + net);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("unfold"), std::string::npos);  // progress on stderr
  const auto j = nlohmann::json::parse(std::ifstream(net));
  EXPECT_EQ(j["seed"], 3);
  EXPECT_EQ(j["verdicts"]["linear"]["status"], "free");
  EXPECT_GT(j["extras"]["unfold"]["seconds"].get<double>(), 0);
  EXPECT_TRUE(j["quality"].contains("hull_area_ratio"));
  EXPECT_EQ(run("check " + net + " --path linear").code, 0);
}

TEST(UnfoldCommand, StarReportsNoSingleNetAndKeepsEarlierOutputOnBadInput) {
  if (!fs::exists(model("classic/star.off"))) GTEST_SKIP();
  const std::string net = tmp("star.net.json");
  const CliRun r = run("unfold " + model("classic/star.off") + " --time-limit 1 -o " + net);
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.out.find("no single linear-foldable net"), std::string::npos) << r.out;
  ASSERT_TRUE(fs::exists(net));  // the best net is written with its first collision
  const auto j = nlohmann::json::parse(std::ifstream(net));
  EXPECT_EQ(j["verdicts"]["linear"]["status"], "collides");
  EXPECT_TRUE(j["verdicts"]["linear"].contains("first_collision"));
  // A failing run leaves the earlier output untouched.
  const auto before = fs::last_write_time(net);
  const std::string empty = tmp("empty.obj");
  std::ofstream(empty).close();
  EXPECT_EQ(run("unfold " + empty + " -o " + net).code, 1);
  EXPECT_EQ(fs::last_write_time(net), before);
}

TEST(UnfoldCommand, SearchesForThePrintSizeAndLayoutPrintsAtIt) {
  // The heart at 110 mm on A4 does not fit in one piece: unfold splits it into pieces that fit,
  // says how large it prints in one piece, and layout (given no size) lays it out at 110 mm
  // without splitting anything more.
  const std::string net = tmp("heart-110.net.json");
  const CliRun r =
      run("unfold " + example("organs/heart.obj") + " --seed 1 --jobs 1 --height 110mm --paper a4 -o " + net);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("one piece"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(std::ifstream(net));
  const auto& print = j["extras"]["unfold"]["print"];
  EXPECT_EQ(print["size"], "height");
  EXPECT_DOUBLE_EQ(print["value"].get<double>(), 110);
  EXPECT_EQ(print["paper"], "A4");
  EXPECT_EQ(print["slit_extra_pieces"], foldkit::PrintFit{}.slit_extra_pieces);  // --slit-pieces' default
  const double one_piece = print["one_piece_scale"].get<double>();
  EXPECT_GT(one_piece, 0);
  EXPECT_EQ(print["fit_pieces"].get<int>() > 0, one_piece < print["scale"].get<double>());
  const std::string layout = tmp("heart-110.layout.json");
  const CliRun l = run("layout " + net + " -o " + tmp("heart-110.pdf") + " --layout " + layout);
  ASSERT_EQ(l.code, 0) << l.err;
  EXPECT_NE(l.err.find("at the size unfold searched it for"), std::string::npos) << l.err;
  const auto lj = nlohmann::json::parse(std::ifstream(layout));
  EXPECT_NEAR(lj["scale"].get<double>(), print["scale"].get<double>(), 1e-9);
  EXPECT_EQ(lj["pieces_split"], 0);
  EXPECT_EQ(lj["pieces"].size(),
            j["parent"].size() - std::count_if(j["parent"].begin(), j["parent"].end(),
                                               [](const auto& p) { return p.template get<int>() >= 0; }));
}

TEST(ExportCommand, WritesFoldAndGltf) {
  const std::string net = tmp("cube.net.json");
  ASSERT_EQ(run("net " + example("geometry/cube.off") + " -o " + net).code, 0);
  ASSERT_EQ(run("export " + net + " -o " + tmp("cube.fold")).code, 0);
  ASSERT_EQ(run("export " + net + " -o " + tmp("cube.gltf") + " --frames 5").code, 0);
  EXPECT_EQ(nlohmann::json::parse(std::ifstream(tmp("cube.fold")))["faces_vertices"].size(), 12u);
  EXPECT_EQ(nlohmann::json::parse(std::ifstream(tmp("cube.gltf")))["animations"].size(), 1u);
  EXPECT_EQ(run("export " + net + " -o " + tmp("cube.txt")).code, 2);
}

TEST(Help, EveryCommandHasHelp) {
  for (const char* c : {"info", "simplify", "net", "check", "unfold", "export", "layout", "cut", "kit", "bench"}) {
    const CliRun r = run(std::string(c) + " --help");
    EXPECT_EQ(r.code, 0) << c;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << c;
  }
}

}  // namespace
