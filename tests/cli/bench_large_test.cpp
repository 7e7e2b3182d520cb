// foldkit bench unfold --large (issue 19): the table's rows and their per-run peak memory.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "run_cli.hpp"

namespace {

TEST(BenchLarge, ReportsEachRunsOwnPeakMemoryAndTheSimplifiedFaceCount) {
  const std::string out = foldkit::test::cli_tmp("bench-large.json");
  const foldkit::test::CliRun r = foldkit::test::run_cli(
      "bench unfold --large --only kidney_left@300 --sizes 300 --seeds 2 --time-limit 20 --json " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("kidney_left@300"), std::string::npos) << r.out;
  std::ifstream in(out);
  const auto j = nlohmann::json::parse(in);
  ASSERT_EQ(j["unfold_large"].size(), 1u);
  const auto& row = j["unfold_large"][0];
  EXPECT_EQ(row["faces"], 300);  // simplified by foldkit's own simplify
  EXPECT_EQ(row["seeds"], 2);
  EXPECT_TRUE(row["per_run_peak"].get<bool>());
  ASSERT_EQ(row["peaks_mib"].size(), 2u);
  for (const auto& p : row["peaks_mib"]) {
    // A child's own peak: more than an empty process, far less than a leak would make it.
    EXPECT_GT(p.get<double>(), 2.0);
    EXPECT_LT(p.get<double>(), 1024.0);
  }
  for (const auto& n : row["nets"]) EXPECT_GT(n.get<double>(), 0.0);  // the child's figures came back
  EXPECT_LE(row["successes"].get<int>(), 2);
}

// An atlas organ is prepared as `unfold --faces N` prepares it: wrapped into one shell, then
// simplified to about N faces (the wrap stops short of N when the shell has fewer).
TEST(BenchLarge, PreparesAnAtlasOrganAsUnfoldDoes) {
  const std::string out = foldkit::test::cli_tmp("bench-large-atlas.json");
  const foldkit::test::CliRun r = foldkit::test::run_cli(
      "bench unfold --large --only atlas-bladder@200 --sizes 200 --seeds 1 --time-limit 20 --json " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(out);
  const auto j = nlohmann::json::parse(in);
  ASSERT_EQ(j["unfold_large"].size(), 1u);
  const auto& row = j["unfold_large"][0];
  EXPECT_EQ(row["model"], "atlas-bladder@200");
  EXPECT_LE(row["faces"].get<int>(), 200);
  EXPECT_GE(row["faces"].get<int>(), 150);
  EXPECT_GT(row["nets"][0].get<double>(), 0.0);
}

}  // namespace
