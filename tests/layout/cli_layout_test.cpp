// The `foldkit layout` command end to end: net file in, sheets and layout file out.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

namespace {

namespace fs = std::filesystem;

struct RunResult {
  int code = -1;
  std::string out;
};

RunResult run(const std::string& args) {
  RunResult r;
  const std::string cmd = std::string(FOLDKIT_BINARY) + " " + args + " 2>/dev/null";
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 512> buf;
  while (fgets(buf.data(), buf.size(), pipe)) r.out += buf.data();
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

class CliLayout : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(FOLDKIT_BINARY)) GTEST_SKIP() << "foldkit binary not built";
    dir = fs::temp_directory_path() / ("foldkit-cli-layout-" + std::to_string(::getpid()) + "-" +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
    net = (dir / "oct.net.json").string();
    ASSERT_EQ(run("net " + std::string(FOLDKIT_SHARED_MODELS) + "/classic/octahedron.off -o " + net).code, 0);
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path dir;
  std::string net;
};

TEST_F(CliLayout, WritesSheetsAndLayoutFileBesideThem) {
  const RunResult r = run("layout " + net + " -o " + (dir / "oct.pdf").string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("layout: fits, 1 page(s)"), std::string::npos) << r.out;
  ASSERT_TRUE(fs::exists(dir / "oct.pdf"));
  ASSERT_TRUE(fs::exists(dir / "oct.layout.json"));
  std::ifstream in(dir / "oct.layout.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["format"], "foldkit-layout");
  EXPECT_EQ(j["net"], "oct.net.json");
  EXPECT_EQ(j["seams"].size(), 5u);  // octahedron: 12 edges - 7 creases
}

TEST_F(CliLayout, HeightAndSplitAreReported) {
  const std::string layout = (dir / "custom.json").string();
  const RunResult r =
      run("layout " + net + " --height 200 --paper A4 --layout " + layout + " -o " + (dir / "big.svg").string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("layout: split"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("net split into"), std::string::npos) << r.out;
  std::ifstream in(layout);
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["status"], "split");
  EXPECT_GT(j["pages"].size(), 1u);
  EXPECT_TRUE(fs::exists(dir / "big.svg"));
  EXPECT_TRUE(fs::exists(dir / "big-2.svg"));
}

TEST_F(CliLayout, BadOptionsExitWithUsageError) {
  EXPECT_EQ(run("layout " + net + " --paper B17 -o " + (dir / "x.pdf").string()).code, 2);
  EXPECT_EQ(run("layout " + net + " --height 50 --scale 2 -o " + (dir / "x.pdf").string()).code, 2);
  EXPECT_EQ(run("layout " + net + " -o " + (dir / "x.doc").string()).code, 2);
  EXPECT_EQ(run("layout " + (dir / "missing.json").string() + " -o " + (dir / "x.pdf").string()).code, 1);
  EXPECT_FALSE(fs::exists(dir / "x.pdf"));
}

TEST_F(CliLayout, CustomPaperSize) {
  const RunResult r = run("layout " + net + " --paper 300x200 --margin 5 -o " + (dir / "w.png").string() + " --dpi 50");
  ASSERT_EQ(r.code, 0) << r.out;
  std::ifstream in(dir / "w.layout.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_DOUBLE_EQ(j["paper"]["width_mm"].get<double>(), 300);
  EXPECT_DOUBLE_EQ(j["paper"]["height_mm"].get<double>(), 200);
  EXPECT_DOUBLE_EQ(j["paper"]["margin_mm"].get<double>(), 5);
}

TEST_F(CliLayout, RegistrationMarksAndInstructionsPage) {
  const RunResult r = run("layout " + net + " --registration-marks --instructions -o " + (dir / "m.pdf").string());
  ASSERT_EQ(r.code, 0) << r.out;
  std::ifstream in(dir / "m.layout.json");
  const auto j = nlohmann::json::parse(in);
  const auto& page = j["pages"][0];
  EXPECT_EQ(page["registration_marks"], true);
  EXPECT_DOUBLE_EQ(page["registration"]["width_mm"].get<double>(), 180);
  EXPECT_DOUBLE_EQ(page["registration"]["height_mm"].get<double>(), 230);
  EXPECT_EQ(page["registration"]["brackets"].size(), 3u);
  // The net keeps inside the marks.
  for (const auto& p : page["paths"])
    for (const auto& q : p["points"]) {
      EXPECT_GT(q[0].get<double>(), 15 + 5);
      EXPECT_LT(q[1].get<double>(), 250);
    }
  // Sheets plus the instructions page.
  if (std::system("command -v pdfinfo >/dev/null 2>&1") != 0) GTEST_SKIP() << "pdfinfo missing";
  FILE* pipe = popen(("pdfinfo '" + (dir / "m.pdf").string() + "'").c_str(), "r");
  std::string info;
  std::array<char, 256> buf;
  while (pipe && fgets(buf.data(), buf.size(), pipe)) info += buf.data();
  if (pipe) pclose(pipe);
  const auto at = info.find("Pages:");
  ASSERT_NE(at, std::string::npos) << info;
  EXPECT_EQ(std::stoul(info.substr(at + 6)), j["pages"].size() + 1) << info;

  // PNG sheets get the instructions as a file of their own.
  ASSERT_EQ(run("layout " + net + " --instructions --dpi 40 -o " + (dir / "p.png").string()).code, 0);
  EXPECT_TRUE(fs::exists(dir / "p-instructions.png"));
}

}  // namespace
