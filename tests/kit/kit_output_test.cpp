// `foldkit kit` output files: kit.pdf (page count), per-page GPGL/HPGL plotter jobs that match
// the layout's cut paths, per-page SVGs, copies on the teacher's page and in the report, and
// reruns with the same seed that give byte-identical files.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "foldkit/io/atomic_file.hpp"
#include "foldkit/plotter/decode_gpgl.hpp"
#include "foldkit/plotter/layout_document.hpp"

namespace fs = std::filesystem;
using namespace foldkit;

namespace {

const std::string kModels = std::string(FOLDKIT_SOURCE_DIR) + "/examples/geometry";

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("foldkit-kitout-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

int run(const std::string& args) {
  const std::string cmd = std::string("\"") + FOLDKIT_BINARY + "\" " + args + " > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A two-model kit (a cube on one sheet, the L-shape on two) so the test stays fast.
fs::path write_kit(const fs::path& dir) {
  const fs::path kit = dir / "small.toml";
  std::ofstream(kit)
      << "format = \"foldkit-kit\"\nversion = 1\ntitle = \"Small kit\"\naudience = \"tests\"\ncopies = 2\n\n"
         "[[models]]\nname = \"cube\"\nmesh = \""
      << kModels
      << "/cube.off\"\nheight_mm = 60\n\n"
         "[[models]]\nname = \"ell\"\nmesh = \""
      << kModels << "/l-shape.off\"\nheight_mm = 60\n";
  return kit;
}

int pdf_pages(const fs::path& pdf) {
  const std::string cmd = "pdfinfo \"" + pdf.string() + "\" 2>/dev/null";
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return -1;
  char line[512];
  int pages = -1;
  while (std::fgets(line, sizeof line, p))
    if (std::sscanf(line, "Pages: %d", &pages) == 1) break;
  ::pclose(p);
  return pages;
}

}  // namespace

TEST(KitOutput, PdfPlotterJobsSvgsAndDeterminism) {
  const fs::path dir = scratch("small");
  const fs::path kit = write_kit(dir);
  const fs::path out = dir / "out", again = dir / "again";
  ASSERT_EQ(run("kit \"" + kit.string() + "\" -o \"" + out.string() + "\" --seed 5"), 0);
  const nlohmann::json report = nlohmann::json::parse(read_file((out / "report.json").string()));
  ASSERT_EQ(report["models"].size(), 2u);

  // kit.pdf: cover + per model (its sheets + one storyboard) + teacher's page.
  const std::string pdf = read_file((out / "kit.pdf").string());
  ASSERT_EQ(pdf.rfind("%PDF", 0), 0u);
  int expected_pages = 2;
  for (const auto& m : report["models"]) expected_pages += m["pages"].get<int>() + 1;
  EXPECT_EQ(report["kit_pdf_pages"].get<int>(), expected_pages);
  if (std::system("command -v pdfinfo > /dev/null 2>&1") == 0) {  // braces: EXPECT_EQ hides an if-else
    EXPECT_EQ(pdf_pages(out / "kit.pdf"), expected_pages);
  }
  EXPECT_FALSE(fs::exists(out / ".kit-sheets"));  // temporary sheet images are removed

  for (const auto& m : report["models"]) {
    const std::string name = m["name"];
    const auto files = m["files"].get<std::vector<std::string>>();
    // The report names files relative to the output folder.
    const auto listed = [&](const fs::path& p) {
      return std::find(files.begin(), files.end(), p.filename().string()) != files.end();
    };
    const plotter::LayoutDocument layout = plotter::read_layout_file((out / (name + ".layout.json")).string());
    ASSERT_EQ(static_cast<int>(layout.pages.size()), m["pages"].get<int>());
    for (std::size_t page = 0; page < layout.pages.size(); ++page) {
      const std::string stem = name + "-p" + std::to_string(page + 1);
      const fs::path gpgl = out / (stem + ".gpgl"), hpgl = out / (stem + ".hpgl");
      ASSERT_TRUE(fs::exists(gpgl)) << gpgl;
      EXPECT_TRUE(listed(gpgl)) << gpgl;
      EXPECT_TRUE(listed(hpgl)) << hpgl;
      // Every cut path of the page is one blade stroke of the job (holder 1 is the blade).
      int cuts = 0;
      for (const auto& p : layout.pages[page].paths) cuts += p.op == plotter::PathOp::Cut;
      const plotter::DecodedGpgl decoded = plotter::decode_gpgl(read_file(gpgl.string()));
      int blade_strokes = 0;
      for (const auto& s : decoded.strokes) blade_strokes += s.holder == 1;
      EXPECT_GT(cuts, 0);
      EXPECT_EQ(blade_strokes, cuts) << gpgl;
      EXPECT_TRUE(decoded.ended) << gpgl;
      EXPECT_EQ(read_file(hpgl.string()).rfind("IN;", 0), 0u) << hpgl;
      const fs::path svg = out / (page == 0 ? name + ".svg" : name + "-" + std::to_string(page + 1) + ".svg");
      EXPECT_TRUE(fs::exists(svg)) << svg;
      EXPECT_TRUE(listed(svg)) << svg;
    }
  }

  // copies = 2 in the kit file: every sheet and plotter job twice.
  int sheets = 0;
  for (const auto& m : report["models"]) {
    EXPECT_EQ(m["copies"].get<int>(), 2);
    EXPECT_EQ(m["sheets_to_print"].get<int>(), 2 * m["pages"].get<int>());
    sheets += m["sheets_to_print"].get<int>();
    ASSERT_EQ(m["plotter_jobs"].size(), 2 * m["pages"].get<std::size_t>());  // GPGL and HPGL per page
    for (const auto& job : m["plotter_jobs"]) EXPECT_EQ(job["runs"].get<int>(), 2);
  }
  EXPECT_EQ(report["sheets_to_print"].get<int>(), sheets);
  fs::remove_all(dir);
}

namespace {

// Every "seconds" field removed: the report's wall times are the one thing allowed to differ.
void drop_seconds(nlohmann::json& j) {
  if (j.is_object()) {
    j.erase("seconds");
    for (auto& [key, v] : j.items()) drop_seconds(v);
  } else if (j.is_array()) {
    for (auto& v : j) drop_seconds(v);
  }
}

std::vector<std::string> files_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) names.push_back(fs::relative(e.path(), dir).string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

// The promise: the same seed gives identical files. Two runs (one and two jobs) into
// different folders must agree byte for byte on every file: nets, layouts, PDFs (no creation
// date), SVGs, GPGL and HPGL; report.json up to its wall times.
TEST(KitOutput, RerunWithTheSameSeedIsByteIdentical) {
  const fs::path dir = scratch("rerun");
  const fs::path kit = write_kit(dir);
  const fs::path a = dir / "a", b = dir / "b";
  ASSERT_EQ(run("kit \"" + kit.string() + "\" -o \"" + a.string() + "\" --seed 11"), 0);
  ASSERT_EQ(run("kit \"" + kit.string() + "\" -o \"" + b.string() + "\" --seed 11 --jobs 2"), 0);
  const std::vector<std::string> names = files_in(a);
  ASSERT_EQ(names, files_in(b));
  int compared = 0;
  for (const std::string& f : names) {
    const std::string x = read_file((a / f).string()), y = read_file((b / f).string());
    if (f == "report.json") {
      nlohmann::json rx = nlohmann::json::parse(x), ry = nlohmann::json::parse(y);
      drop_seconds(rx);
      drop_seconds(ry);
      EXPECT_EQ(rx, ry);
      continue;
    }
    EXPECT_TRUE(x == y) << f << " differs between two runs with the same seed";
    EXPECT_EQ(x.find("CreationDate"), std::string::npos) << f;
    ++compared;
  }
  // Not vacuous: the kit PDF, per model a net, a layout, a PDF, SVGs and plotter jobs.
  EXPECT_GE(compared, 1 + 2 * 6);
  // The net files carry no wall times at all (they are in report.json).
  for (const char* net : {"cube.net.json", "ell.net.json"}) {
    const auto j = nlohmann::json::parse(read_file((a / net).string()));
    ASSERT_TRUE(j.contains("verdicts"));
    for (const auto& [key, v] : j["verdicts"].items()) EXPECT_FALSE(v.contains("seconds")) << net << " " << key;
  }
  fs::remove_all(dir);
}
