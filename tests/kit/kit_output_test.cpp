// `foldkit kit` output files: kit.pdf (page count), per-page GPGL/HPGL plotter jobs that match
// the layout's cut paths, per-page SVGs, and identical reruns with the same seed (plotter
// bytes exactly, nets up to the checker's wall times).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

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
  std::ofstream(kit) << "format = \"foldkit-kit\"\nversion = 1\ntitle = \"Small kit\"\naudience = \"tests\"\ncopies = 2\n\n"
                        "[[models]]\nname = \"cube\"\nmesh = \"" << kModels << "/cube.off\"\nheight_mm = 60\n\n"
                        "[[models]]\nname = \"ell\"\nmesh = \"" << kModels << "/l-shape.off\"\nheight_mm = 60\n";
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
  ASSERT_EQ(run("kit \"" + kit.string() + "\" -o \"" + out.string() + "\" --seed 5 --time-limit 3"), 0);
  const nlohmann::json report = nlohmann::json::parse(read_file((out / "report.json").string()));
  ASSERT_EQ(report["models"].size(), 2u);

  // kit.pdf: cover + per model (its sheets + one storyboard) + teacher's page.
  const std::string pdf = read_file((out / "kit.pdf").string());
  ASSERT_EQ(pdf.rfind("%PDF", 0), 0u);
  int expected_pages = 2;
  for (const auto& m : report["models"]) expected_pages += m["pages"].get<int>() + 1;
  EXPECT_EQ(report["kit_pdf_pages"].get<int>(), expected_pages);
  if (std::system("command -v pdfinfo > /dev/null 2>&1") == 0)
    EXPECT_EQ(pdf_pages(out / "kit.pdf"), expected_pages);
  EXPECT_FALSE(fs::exists(out / ".kit-sheets"));  // temporary sheet images are removed

  for (const auto& m : report["models"]) {
    const std::string name = m["name"];
    const auto files = m["files"].get<std::vector<std::string>>();
    const auto listed = [&](const fs::path& p) {
      return std::find(files.begin(), files.end(), p.string()) != files.end();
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

  // Same seed, other job count: identical nets and plotter bytes.
  ASSERT_EQ(run("kit \"" + kit.string() + "\" -o \"" + again.string() + "\" --seed 5 --time-limit 3 --jobs 2"), 0);
  for (const auto& e : fs::directory_iterator(out)) {
    const std::string f = e.path().filename().string();
    if (f.ends_with(".net.json") || f.ends_with(".gpgl") || f.ends_with(".hpgl")) {
      ASSERT_TRUE(fs::exists(again / f)) << f;
      if (f.ends_with(".net.json")) {
        // The certificates' wall times are the only thing allowed to differ.
        auto a = nlohmann::json::parse(read_file(e.path().string()));
        auto b = nlohmann::json::parse(read_file((again / f).string()));
        for (auto* j : {&a, &b})
          for (auto& [key, v] : (*j)["verdicts"].items()) v.erase("seconds");
        EXPECT_EQ(a, b) << f;
      } else {
        EXPECT_EQ(read_file(e.path().string()), read_file((again / f).string())) << f;
      }
    }
  }
  fs::remove_all(dir);
}
