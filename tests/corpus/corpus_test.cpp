// The corpus test (issue 15): every model of ../shared/models (organs, atlas, classic, paper,
// the glTF Duck) reaches a certified linearly foldable net with `foldkit unfold --faces 200`
// and default settings, one piece per part folded, and `foldkit check` confirms the verdict
// independently. classic/star.off has no single linearly foldable net (the founding paper's
// example): it must fail as one piece and come out in certified pieces with --max-pieces.
// Labelled "corpus": the sanitizer job leaves it out (the same code paths run there through
// the mesh and unfold tests; the whole corpus sanitized takes far too long).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "run_cli.hpp"

namespace {

namespace fs = std::filesystem;

using foldkit::test::CliRun;
using foldkit::test::run_cli;
std::string tmp(const std::string& name) { return foldkit::test::cli_tmp(name); }

std::vector<std::string> corpus() {
  const fs::path root(FOLDKIT_SHARED_MODELS);
  std::vector<std::string> out;
  for (const char* sub : {"organs", "atlas", "classic", "paper"}) {
    if (!fs::is_directory(root / sub)) continue;
    for (const auto& e : fs::directory_iterator(root / sub)) {
      const std::string ext = e.path().extension().string();
      if (ext == ".obj" || ext == ".off" || ext == ".glb" || ext == ".gltf" || ext == ".ply" || ext == ".stl")
        out.push_back(std::string(sub) + "/" + e.path().filename().string());
    }
  }
  out.push_back("gltf/Duck/glTF-Binary/Duck.glb");
  std::sort(out.begin(), out.end());
  return out;
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string s = info.param;
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

class Corpus : public ::testing::TestWithParam<std::string> {};

TEST_P(Corpus, UnfoldsIntoACertifiedLinearlyFoldableNet) {
  const std::string rel = GetParam();
  const std::string model = std::string(FOLDKIT_SHARED_MODELS) + "/" + rel;
  const std::string tag = test_name({rel, 0});
  const std::string net = tmp(tag + ".net.json");
  // ATTRIBUTION.md: this glTF was written in millimetres, not the specification's metres.
  const std::string unit = rel == "organs/stomach_unindexed.glb" ? " --unit mm" : "";
  const CliRun u = run_cli("unfold " + model + " --faces 200" + unit + " -o " + net);
  const bool star = rel == "classic/star.off";
  if (star) {
    EXPECT_EQ(u.code, 3) << "star.off has no single linearly foldable net\n" << u.out << u.err;
    const CliRun pieces = run_cli("unfold " + model + " --faces 200 --max-pieces 8 -o " + net);
    ASSERT_EQ(pieces.code, 0) << pieces.out << pieces.err;
  } else {
    ASSERT_EQ(u.code, 0) << u.out << u.err;
  }
  std::ifstream in(net);
  const nlohmann::json j = nlohmann::json::parse(in);
  const auto& extras = j.at("extras");
  EXPECT_EQ(extras.at("unfold").at("status"), "found") << rel;
  const int pieces = extras.at("unfold").at("pieces");
  if (star) {
    EXPECT_GE(pieces, 2);
    EXPECT_LE(pieces, 3);  // two pieces are known to fold; three leaves slack for the seed
  } else {
    EXPECT_EQ(pieces, 1) << rel << ": one piece per part folded";
  }
  const auto& prepare = extras.at("prepare");
  EXPECT_LE(j.at("faces").size(), 200u) << rel;
  // 1-6 % for clean models; up to ~20 % where the wrap drops inner parts (docs/benchmarks.md).
  EXPECT_LT(prepare.at("hausdorff").at("symmetric").get<double>(), 0.25) << rel;
  // The verdict, certified again by a separate command from the file alone.
  const CliRun c = run_cli("check " + net + " --path linear");
  EXPECT_EQ(c.code, 0) << rel << ": " << c.out << c.err;
}

INSTANTIATE_TEST_SUITE_P(SharedModels, Corpus, ::testing::ValuesIn(corpus()), test_name);

}  // namespace
