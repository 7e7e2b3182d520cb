// The features / learn / plan / appt commands end to end through the foldkit binary.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

std::string tmp_dir() {
  const fs::path d = fs::temp_directory_path() / ("foldkit_learn_cli_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d.string();
}

int run(const std::string& args, const std::string& out_file) {
  const std::string cmd = std::string(FOLDKIT_BINARY) + " " + args + " > " + out_file + " 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string slurp(const std::string& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const std::string kCube = std::string(FOLDKIT_SHARED_MODELS) + "/classic/cube.off";

TEST(LearnCli, LearnWritesFoldableNetAndParamsThenFeaturesAndPlan) {
  const std::string d = tmp_dir();
  const std::string net = d + "/cube.json", params = d + "/params.json", log = d + "/log.txt";
  ASSERT_EQ(
      run("learn " + kCube + " --unfolders 4 --iterations 3 --population 30 --generations 15 --seed 4 --jobs 2 -o " +
              net + " --params-out " + params,
          log),
      0)
      << slurp(log);
  const auto j = nlohmann::json::parse(slurp(net));
  EXPECT_EQ(j["seed"], 4);
  EXPECT_EQ(j["verdicts"]["linear"]["status"], "free");
  const auto p = nlohmann::json::parse(slurp(params));
  EXPECT_EQ(p["target"].size(), 4u);
  // --init from the learned params.
  EXPECT_EQ(run("learn " + kCube + " --unfolders 4 --iterations 1 --population 20 --generations 5 --init " + params +
                    " -o " + d + "/cube2.json",
                log),
            0)
      << slurp(log);

  ASSERT_EQ(run("features " + net + " --json", log), 0) << slurp(log);
  const auto f = nlohmann::json::parse(slurp(log));
  EXPECT_EQ(f["faces"], 12);
  EXPECT_EQ(f["cut_edges"], 7);
  EXPECT_EQ(f["fitness_features"].size(), 4u);

  const std::string planned = d + "/planned.json";
  ASSERT_EQ(run("plan " + net + " -o " + planned, log), 0) << slurp(log);
  const auto pl = nlohmann::json::parse(slurp(planned));
  const auto& plan = pl["extras"]["plan"];
  EXPECT_EQ(plan["status"], "straight-line");
  EXPECT_EQ(plan["keyframes"].size(), 2u);
  EXPECT_EQ(plan["keyframes"][0].size(), 11u);
  EXPECT_EQ(plan["foldability"], 1.0);
  fs::remove_all(d);
}

TEST(LearnCli, BadUsageAndBadInput) {
  const std::string d = tmp_dir();
  EXPECT_EQ(run("learn " + kCube + " -o " + d + "/x.json --path sideways", d + "/log"), 2);
  EXPECT_EQ(run("learn " + kCube + " -o " + d + "/x.json --unfolders 1", d + "/log"), 2);
  EXPECT_EQ(run("features " + d + "/missing.json", d + "/log"), 1);
  std::ofstream(d + "/bad.json") << "{\"target\": 3}";
  EXPECT_EQ(run("learn " + kCube + " -o " + d + "/x.json --init " + d + "/bad.json", d + "/log"), 1);
  fs::remove_all(d);
}

TEST(LearnCli, ApptPrintsTable) {
  const std::string d = tmp_dir();
  const std::string log = d + "/appt.txt";
  ASSERT_EQ(run("appt " + std::string(FOLDKIT_SHARED_MODELS) +
                    "/classic/octahedron.off --nets 2 --plans 2 --population 30 --generations 10 --learn-unfolders 2 "
                    "--learn-iterations 1 --json",
                log),
            0)
      << slurp(log);
  const std::string out = slurp(log);
  const auto j = nlohmann::json::parse(out.substr(out.find('{')));
  EXPECT_EQ(j["dof"], 7);
  EXPECT_EQ(j["arbitrary"]["plans"], 2 * j["arbitrary"]["nets"].get<int>());
  fs::remove_all(d);
}

}  // namespace
