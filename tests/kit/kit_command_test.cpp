// `foldkit kit`: the whole chain on the geometry kit, report.json, determinism across --jobs,
// and how bad kits and broken models are reported.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "foldkit/io/atomic_file.hpp"
#include "foldkit/net/net_file.hpp"
#include "sanitizer_build.hpp"

namespace fs = std::filesystem;
using namespace foldkit;

namespace {

const std::string kKits = std::string(FOLDKIT_SOURCE_DIR) + "/templates/kits";

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("foldkit-kit-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

// Runs the CLI; returns its exit code, stderr in `err`.
int run(const std::string& args, std::string* err = nullptr) {
  const fs::path err_file = fs::temp_directory_path() / ("foldkit-kit-" + std::to_string(::getpid()) + ".err");
  const std::string cmd =
      std::string("\"") + FOLDKIT_BINARY + "\" " + args + " > /dev/null 2> \"" + err_file.string() + "\"";
  const int status = std::system(cmd.c_str());
  if (err) *err = read_file(err_file.string());
  fs::remove(err_file);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

nlohmann::json report_of(const fs::path& dir) {
  return nlohmann::json::parse(read_file((dir / "report.json").string()));
}

}  // namespace

TEST(KitCommand, GeometryKitEndToEnd) {
  const fs::path out = scratch("geometry");
  // The star has no linearly foldable net, so its search always uses the whole budget.
  ASSERT_EQ(run("kit \"" + kKits + "/geometry.toml\" -o \"" + out.string() + "\" --max-nets 3000"), 0);
  const nlohmann::json r = report_of(out);
  EXPECT_EQ(r["title"], "Geometry solids");
  EXPECT_TRUE(r["all_made"].get<bool>());
  ASSERT_EQ(r["models"].size(), 7u);
  for (const auto& m : r["models"]) {
    const std::string name = m["name"];
    for (const char* key : {"name", "faces", "linearly_foldable", "uniformly_foldable", "pieces", "seed", "seconds"})
      EXPECT_TRUE(m.contains(key)) << name << " lacks " << key;
    EXPECT_FALSE(m.contains("error")) << m.dump();
    EXPECT_GE(m["pieces"].get<int>(), 1) << name;
    EXPECT_TRUE(fs::exists(out / (name + ".pdf"))) << name;
    // The report's verdict is the certified one recorded in the net file.
    const Net net = read_net_file((out / (name + ".net.json")).string());
    EXPECT_EQ(net.num_faces(), m["faces"].get<int>());
    ASSERT_TRUE(net.verdicts.count("linear")) << name;
    EXPECT_EQ(m["linearly_foldable"].get<bool>(), net.verdicts.at("linear").status == PathVerdict::Status::Free)
        << name;
    EXPECT_EQ(net.seed, m["seed"].get<std::uint64_t>());
    EXPECT_FALSE(m.contains("search_out_of_time")) << name;
  }
  EXPECT_EQ(r["models"][6]["nets_evaluated"].get<int>(), 3000);  // the star: the whole budget
  // The founding paper: the star has no linearly foldable net at all.
  EXPECT_EQ(r["models"][6]["name"], "star");
  EXPECT_FALSE(r["models"][6]["linearly_foldable"].get<bool>());
  EXPECT_EQ(r["models"][1]["faces"], 12);  // the cube is below its face target: unchanged
  // The founding paper's L-28 folds linearly (and uniformly); the search must find such a net.
  EXPECT_EQ(r["models"][5]["name"], "l-shape");
  EXPECT_TRUE(r["models"][5]["linearly_foldable"].get<bool>());
  for (const auto& m : r["models"]) EXPECT_EQ(m["unfolder"].get<std::string>().rfind("search", 0), 0u) << m["name"];
  fs::remove_all(out);
}

// The founding paper's classroom kit: every organ should get a certified linearly foldable net
// (the paper's own nets took hours of learning; foldkit's search takes seconds).
TEST(KitCommand, HumanOrgansKitFoldsLinearly) {
  const fs::path out = scratch("organs");
  ASSERT_EQ(run("kit \"" + kKits + "/human-organs.toml\" -o \"" + out.string() + "\" --jobs 2"), 0);
  const nlohmann::json r = report_of(out);
  ASSERT_EQ(r["models"].size(), 6u);
  for (const auto& m : r["models"]) {
    EXPECT_FALSE(m.contains("error")) << m.dump();
    EXPECT_TRUE(m["linearly_foldable"].get<bool>()) << m["name"];
    EXPECT_GE(m["faces"].get<int>(), 150) << m["name"];
  }
  // What the README promises a teacher (11 sheets, a tab on every seam, 13 pieces), so a search change
  // that costs sheets or glue tabs fails here (issue 19's reverted screening change took it to 12 sheets and 10
  // untabbed seams). The searches are deterministic but time-limited; at sanitizer speed a
  // model's search may end on the clock with another net, so only the plain build checks this.
  if (!test::kSanitizerBuild) {
    int untabbed = 0, pieces = 0;
    for (const auto& m : r["models"]) untabbed += m["untabbed_seams"].get<int>(), pieces += m["pieces"].get<int>();
    EXPECT_LE(r["sheets_to_print"].get<int>(), 11);
    EXPECT_EQ(untabbed, 0);
    EXPECT_LE(pieces, 13);  // 15 before the leafless halves were reshaped (the heart: 4 -> 2)
  }
  fs::remove_all(out);
}

TEST(KitCommand, JobsDoNotChangeTheNets) {
  const fs::path a = scratch("jobs1"), b = scratch("jobs3");
  ASSERT_EQ(run("kit \"" + kKits + "/geometry.toml\" -o \"" + a.string() + "\" --jobs 1 --seed 5 --max-nets 2000"), 0);
  ASSERT_EQ(run("kit \"" + kKits + "/geometry.toml\" -o \"" + b.string() + "\" --jobs 3 --seed 5 --max-nets 2000"), 0);
  // The star too: with no linearly foldable net its search ends on the count budget, not the clock.
  for (const char* name : {"tetrahedron", "cube", "icosahedron", "dodecahedron", "l-shape", "star"}) {
    const Net na = read_net_file((a / (std::string(name) + ".net.json")).string());
    const Net nb = read_net_file((b / (std::string(name) + ".net.json")).string());
    EXPECT_EQ(na.parent, nb.parent) << name;
    EXPECT_EQ(na.seed, nb.seed) << name;
  }
  // A different kit seed gives different model seeds.
  const fs::path c = scratch("seed6");
  ASSERT_EQ(run("kit \"" + kKits + "/geometry.toml\" -o \"" + c.string() + "\" --seed 6 --max-nets 500"), 0);
  EXPECT_NE(report_of(a)["models"][0]["seed"], report_of(c)["models"][0]["seed"]);
  fs::remove_all(a);
  fs::remove_all(b);
  fs::remove_all(c);
}

// A missing mesh and an open one (a lone triangle) fail; the models around them are still
// made, in parallel, and the log (not a terminal here) says which failed and why.
TEST(KitCommand, BrokenModelIsReportedAndTheRestMade) {
  const fs::path dir = scratch("broken");
  write_file_atomic((dir / "open.off").string(), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  const std::string geometry = std::string(FOLDKIT_SOURCE_DIR) + "/examples/geometry/";
  write_file_atomic((dir / "kit.toml").string(),
                    "title = \"T\"\n"
                    "[[models]]\nname = \"cube\"\nmesh = \"" +
                        geometry +
                        "cube.off\"\n"
                        "[[models]]\nname = \"ghost\"\nmesh = \"missing.obj\"\n"
                        // repair = "none": refused as open (by default it would be wrapped and made)
                        "[[models]]\nname = \"open\"\nmesh = \"open.off\"\nrepair = \"none\"\n"
                        "[[models]]\nname = \"tetra\"\nmesh = \"" +
                        geometry + "tetrahedron.off\"\n");
  const fs::path out = dir / "out";
  std::string err;
  EXPECT_EQ(run("kit \"" + (dir / "kit.toml").string() + "\" -o \"" + out.string() + "\" --jobs 2", &err), 1);
  const nlohmann::json r = report_of(out);
  EXPECT_FALSE(r["all_made"].get<bool>());
  ASSERT_EQ(r["models"].size(), 4u);
  for (int i : {0, 3}) {
    EXPECT_FALSE(r["models"][i].contains("error")) << r["models"][i].dump();
    EXPECT_TRUE(fs::exists(out / (r["models"][i]["name"].get<std::string>() + ".pdf")));
  }
  ASSERT_TRUE(r["models"][1].contains("error"));
  EXPECT_NE(r["models"][1]["error"].get<std::string>().find("missing.obj"), std::string::npos);
  ASSERT_TRUE(r["models"][2].contains("error"));
  EXPECT_FALSE(fs::exists(out / "ghost.pdf"));
  EXPECT_FALSE(fs::exists(out / "open.pdf"));
  EXPECT_TRUE(fs::exists(out / "kit.pdf"));
  // Plain progress lines: every model ends with a done or FAILED line naming it.
  for (const char* done : {"cube: done in", "tetra: done in"}) EXPECT_NE(err.find(done), std::string::npos) << err;
  EXPECT_NE(err.find("ghost: FAILED"), std::string::npos) << err;
  EXPECT_NE(err.find("open: FAILED"), std::string::npos) << err;
  EXPECT_NE(err.find("cube: unfold"), std::string::npos) << err;
  EXPECT_EQ(err.find("\033["), std::string::npos) << "no terminal escapes in a log";
  fs::remove_all(dir);
}

TEST(KitCommand, GeneticBaselineUnfolder) {
  const fs::path out = scratch("genetic");
  ASSERT_EQ(run("kit \"" + kKits + "/geometry.toml\" -o \"" + out.string() + "\" --unfolder genetic"), 0);
  const nlohmann::json r = report_of(out);
  EXPECT_TRUE(r["all_made"].get<bool>());
  for (const auto& m : r["models"]) {
    EXPECT_EQ(m["unfolder"].get<std::string>().rfind("genetic", 0), 0u) << m["name"];
    EXPECT_TRUE(m["valid_net"].get<bool>()) << m["name"];
  }
  EXPECT_FALSE(r["models"][6]["linearly_foldable"].get<bool>());  // still no star
  fs::remove_all(out);
}

TEST(KitCommand, BadKitFileExitsOneWithTheLine) {
  const fs::path dir = scratch("bad");
  write_file_atomic((dir / "kit.toml").string(),
                    "title = \"T\"\n[[models]]\nname = \"a\"\nmesh = \"a.obj\"\nfaces = \"many\"\n");
  std::string err;
  EXPECT_EQ(run("kit \"" + (dir / "kit.toml").string() + "\" -o \"" + (dir / "out").string() + "\"", &err), 1);
  EXPECT_NE(err.find("kit.toml:5"), std::string::npos) << err;
  EXPECT_NE(err.find("faces must be a whole number"), std::string::npos) << err;
  write_file_atomic((dir / "kit2.toml").string(),
                    "title = \"T\"\nmaterial = \"unobtainium\"\n[[models]]\nname = \"a\"\nmesh = \"a.obj\"\n");
  EXPECT_EQ(run("kit \"" + (dir / "kit2.toml").string() + "\" -o \"" + (dir / "out").string() + "\"", &err), 1);
  EXPECT_NE(err.find("unobtainium"), std::string::npos) << err;
  EXPECT_EQ(run("kit \"" + (dir / "kit.toml").string() + "\" -o x --jobs 0"), 2);
  fs::remove_all(dir);
}
