// The first ten minutes of a newcomer (issue 21): `foldkit make` and its `foldkit MODEL`
// shorthand, the messages for a wrong kind of file, default output names, lengths with units,
// paper names in any case, `foldkit` alone, the bash completion and the manual pages.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "../../src/cli/length_parse.hpp"
#include "run_cli.hpp"

namespace {

namespace fs = std::filesystem;
using foldkit::test::CliRun;

std::string tmp(const std::string& name) { return foldkit::test::cli_tmp(name); }
CliRun run(const std::string& args) { return foldkit::test::run_cli(args); }
std::string example(const std::string& rel) { return std::string(FOLDKIT_SOURCE_DIR) + "/examples/" + rel; }

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// ---- lengths ----

TEST(LengthParse, UnitsAndBareMillimetres) {
  using foldkit::cli::parse_length_mm;
  EXPECT_DOUBLE_EQ(*parse_length_mm("60mm"), 60);
  EXPECT_DOUBLE_EQ(*parse_length_mm("6cm"), 60);
  EXPECT_DOUBLE_EQ(*parse_length_mm("2.5in"), 63.5);
  EXPECT_DOUBLE_EQ(*parse_length_mm("60"), 60);
  EXPECT_DOUBLE_EQ(*parse_length_mm(" 6 CM "), 60);
  EXPECT_DOUBLE_EQ(*parse_length_mm("0.1m"), 100);
  EXPECT_DOUBLE_EQ(*parse_length_mm("+1.5"), 1.5);
  EXPECT_FALSE(parse_length_mm("60mx"));
  EXPECT_FALSE(parse_length_mm("mm"));
  EXPECT_FALSE(parse_length_mm(""));
  EXPECT_FALSE(parse_length_mm("six cm"));
  EXPECT_FALSE(parse_length_mm("6cm2"));
}

// A net of the octahedron, made once for the layout tests.
const std::string& octahedron_net() {
  static const std::string net = [] {
    const std::string path = tmp("octa-first.net.json");
    const CliRun r = run("net " + example("geometry/octahedron.off") + " --tree bfs -o " + path);
    EXPECT_EQ(r.code, 0) << r.err;
    return path;
  }();
  return net;
}

double layout_scale(const std::string& layout_json) {
  return nlohmann::json::parse(read(layout_json))["scale"].get<double>();
}

TEST(Lengths, LayoutHeightTakesUnitsAndBareMillimetres) {
  const std::string net = octahedron_net();
  const CliRun mm = run("layout " + net + " --height 60 -o " + tmp("h-mm.svg"));
  ASSERT_EQ(mm.code, 0) << mm.err;
  for (const std::string h : {"60mm", "6cm", "2.3622047244094488in"}) {
    SCOPED_TRACE(h);
    const CliRun r = run("layout " + net + " --height " + h + " -o " + tmp("h-unit.svg"));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NEAR(layout_scale(tmp("h-unit.layout.json")), layout_scale(tmp("h-mm.layout.json")), 1e-9);
  }
  const CliRun margin = run("layout " + net + " --margin 1cm --gap 0.1in -o " + tmp("margin.svg"));
  EXPECT_EQ(margin.code, 0) << margin.err;
}

TEST(Lengths, ABadLengthSaysWhatALengthLooksLike) {
  const CliRun r = run("layout " + octahedron_net() + " --height 60mx -o " + tmp("bad.svg"));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "--height")) << r.err;
  EXPECT_TRUE(contains(r.err, "'60mx' is not a length")) << r.err;
  EXPECT_TRUE(contains(r.err, "60mm, 6cm, 2.5in")) << r.err;
}

TEST(Paper, NamesInAnyCaseAndSizesWithUnits) {
  const std::string net = octahedron_net();
  for (const std::string paper : {"a4", "LETTER", "Letter", "210x297", "21x29.7cm", "8.5x11in"}) {
    SCOPED_TRACE(paper);
    const CliRun r = run("layout " + net + " --paper " + paper + " -o " + tmp("paper.svg"));
    EXPECT_EQ(r.code, 0) << r.err;
  }
  const CliRun bad = run("layout " + net + " --paper B5 -o " + tmp("paper.svg"));
  EXPECT_EQ(bad.code, 2);
  EXPECT_TRUE(contains(bad.err, "A4")) << bad.err;  // the message lists the presets
}

// ---- make ----

TEST(Make, OneCommandFromAModelToAPdfAndEveryFileBesideIt) {
  const fs::path dir = tmp("make-octa");
  fs::remove_all(dir);
  const CliRun r = run("make " + example("geometry/octahedron.off") + " -o " + (dir / "octa.pdf").string() +
                       " --height 6cm --max-nets 2000");
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  for (const char* f : {"octa.pdf", "octa.net.json", "octa.layout.json", "octa.svg", "octa-p1.gpgl", "octa-p1.hpgl"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  // The PDF has the sheets and the how-it-folds page.
  EXPECT_TRUE(contains(read(dir / "octa.pdf"), "/Count 2")) << "expected 1 sheet + 1 instructions page";
  // The summary: faces, pieces, pages, verdict, files.
  EXPECT_TRUE(contains(r.out, "8 faces")) << r.out;
  EXPECT_TRUE(contains(r.out, "1 piece on 1 page of A4, 60 mm tall")) << r.out;
  EXPECT_TRUE(contains(r.out, "linear path): certified collision-free")) << r.out;
  EXPECT_TRUE(contains(r.out, (dir / "octa.pdf").string())) << r.out;
  EXPECT_TRUE(contains(r.err, "make [")) << r.err;  // one progress display
}

TEST(Make, TheSameSeedGivesTheSameFiles) {
  const fs::path a = tmp("make-seed-a"), b = tmp("make-seed-b");
  for (const fs::path& d : {a, b}) {
    fs::remove_all(d);
    const CliRun r =
        run("make " + example("geometry/l-shape.off") + " -o " + (d / "l.pdf").string() + " --seed 7 --max-nets 500");
    ASSERT_EQ(r.code, 0) << r.out << r.err;
  }
  for (const char* f : {"l.pdf", "l.net.json", "l.layout.json", "l.svg", "l-p1.gpgl"}) {
    SCOPED_TRACE(f);
    EXPECT_EQ(read(a / f), read(b / f));
  }
}

TEST(Make, ModelAloneIsShorthandAndWritesBesideTheModel) {
  const fs::path dir = tmp("make-beside");
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy_file(example("geometry/tetrahedron.off"), dir / "tetra.off");
  const CliRun r = run((dir / "tetra.off").string() + " --max-nets 200");
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_TRUE(fs::exists(dir / "tetra.pdf"));
  EXPECT_TRUE(fs::exists(dir / "tetra.net.json"));
  EXPECT_TRUE(fs::exists(dir / "tetra.layout.json"));
}

TEST(Make, AMissingModelNamesTheFile) {
  const CliRun r = run("make " + tmp("no-such-model.obj"));
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(contains(r.err, "no-such-model.obj")) << r.err;
}

// ---- helpful errors ----

TEST(Errors, AModelWhereANetIsExpectedSaysSoAndNamesTheCommand) {
  const std::string model = example("organs/heart.obj");
  const CliRun r = run("layout " + model + " -o " + tmp("heart.pdf"));
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(contains(r.err, "heart.obj is a 3D model")) << r.err;
  EXPECT_TRUE(contains(r.err, "foldkit unfold " + model)) << r.err;
  EXPECT_TRUE(contains(r.err, "foldkit make " + model)) << r.err;
  EXPECT_FALSE(contains(r.err, "JSON")) << r.err;
}

TEST(Errors, ANetWhereALayoutIsExpectedSaysSoAndNamesTheCommand) {
  const CliRun r = run("cut " + octahedron_net() + " -o " + tmp("octa.gpgl"));
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(contains(r.err, "is a net file")) << r.err;
  EXPECT_TRUE(contains(r.err, "foldkit layout " + octahedron_net())) << r.err;
}

TEST(Errors, MissingOutputDefaultsToANameFromTheInputAndSaysWhere) {
  const fs::path dir = tmp("default-out");
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy_file(example("geometry/octahedron.off"), dir / "octa.off");
  const CliRun u = run("unfold " + (dir / "octa.off").string() + " --time-limit 5");
  ASSERT_EQ(u.code, 0) << u.err;
  EXPECT_TRUE(fs::exists(dir / "octa.net.json"));
  EXPECT_TRUE(contains(u.err + u.out, (dir / "octa.net.json").string())) << u.err << u.out;
  const CliRun l = run("layout " + (dir / "octa.net.json").string());
  ASSERT_EQ(l.code, 0) << l.err;
  EXPECT_TRUE(fs::exists(dir / "octa.pdf"));
  EXPECT_TRUE(fs::exists(dir / "octa.layout.json"));
  EXPECT_TRUE(contains(l.err + l.out, (dir / "octa.pdf").string())) << l.err << l.out;
}

TEST(Errors, AnUnknownWordIsNeitherACommandNorAModel) {
  const CliRun r = run("hart");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "'hart' is neither a command nor a model file")) << r.err;
}

TEST(Overview, FoldkitAloneListsTheCommandsByTaskAndAQuickStart) {
  const CliRun r = run("");
  EXPECT_EQ(r.code, 0) << r.err;
  std::size_t last = 0;
  for (const char* group : {"Make", "Inspect:", "Fold:", "Print:", "Cut:", "Learn"}) {
    const std::size_t at = r.out.find(group);
    ASSERT_NE(at, std::string::npos) << group << " missing:\n" << r.out;
    EXPECT_GT(at, last) << group << " out of order:\n" << r.out;
    last = at;
  }
  EXPECT_TRUE(contains(r.out, "Quick start:")) << r.out;
  EXPECT_TRUE(contains(r.out, "foldkit heart.obj")) << r.out;
  EXPECT_FALSE(contains(r.out, "completion")) << "the packaging helpers stay hidden:\n" << r.out;
}

// ---- completion and manual pages ----

TEST(Completion, TheBashScriptIsValidAndKnowsCommandsOptionsAndFileKinds) {
  const std::string script = tmp("foldkit.bash");
  const CliRun r = run("completion bash -o " + script);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string text = read(script);
  EXPECT_TRUE(contains(text, "make")) << text;
  EXPECT_TRUE(contains(text, "--max-pieces")) << text;
  EXPECT_TRUE(contains(text, "net.json")) << text;
  EXPECT_TRUE(contains(text, "complete -o filenames")) << text;
  EXPECT_EQ(std::system(("bash -n " + script).c_str()), 0);
  // Completing `foldkit ma` offers make; `foldkit layout --pa` offers --paper.
  const std::string probe = tmp("probe.sh");
  std::ofstream(probe) << "source " << script << "\n"
                       << "COMP_WORDS=(foldkit ma); COMP_CWORD=1; _foldkit; echo \"${COMPREPLY[*]}\"\n"
                       << "COMP_WORDS=(foldkit layout --pa); COMP_CWORD=2; _foldkit; echo \"${COMPREPLY[*]}\"\n"
                       << "COMP_WORDS=(foldkit make x.obj --repair ''); COMP_CWORD=4; _foldkit; "
                          "echo \"${COMPREPLY[*]}\"\n";
  FILE* p = popen(("bash " + probe).c_str(), "r");
  std::string out;
  char buf[512];
  for (std::size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  pclose(p);
  EXPECT_TRUE(contains(out, "make")) << out;
  EXPECT_TRUE(contains(out, "--paper")) << out;
  EXPECT_TRUE(contains(out, "auto wrap none") || contains(out, "auto none wrap")) << out;
}

TEST(ManPages, OnePagePerCommandFromTheOptionDefinitions) {
  const fs::path dir = tmp("man1");
  fs::remove_all(dir);
  const CliRun r = run("man -o " + dir.string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* page : {"foldkit.1", "foldkit-make.1", "foldkit-layout.1", "foldkit-unfold.1", "foldkit-cut.1"})
    EXPECT_TRUE(fs::exists(dir / page)) << page;
  const std::string make = read(dir / "foldkit-make.1");
  EXPECT_TRUE(contains(make, ".TH FOLDKIT-MAKE 1")) << make;
  EXPECT_TRUE(contains(make, "\\-\\-max\\-pieces")) << make;
  EXPECT_TRUE(contains(make, ".SH EXIT STATUS")) << make;
  // The build makes and installs the same pages beside the binary's build tree.
  const fs::path built = fs::path(FOLDKIT_BINARY).parent_path().parent_path() / "share/man/man1/foldkit-make.1";
  if (fs::exists(built)) {
    EXPECT_EQ(read(built), make);
  }
}

}  // namespace
