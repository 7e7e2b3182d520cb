// `foldkit cut` end to end: runs the real executable (FOLDKIT_BINARY).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <regex>

#include "foldkit/plotter/decode_gpgl.hpp"
#include "test_helpers.hpp"

namespace foldkit::plotter {
namespace {

using ::testing::HasSubstr;

struct CliRun {
  int code = -1;
  std::string output;  // stdout and stderr
};

CliRun run(const std::string& args, const std::string& command = "cut") {
  CliRun r;
  const std::string cmd = std::string(FOLDKIT_BINARY) + " " + command + " " + args + " 2>&1 </dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

class CutCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(FOLDKIT_BINARY)) GTEST_SKIP() << "foldkit not built: " << FOLDKIT_BINARY;
    dir_ = std::filesystem::temp_directory_path() / ("foldkit-cut-test-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  std::string two_pieces() const { return test::data("layout/two-pieces.layout.json"); }
  std::filesystem::path dir_;
};

TEST_F(CutCommand, DryRunReportsTravelBeforeAndAfter) {
  const CliRun r = run(test::data("layout/hexagon-grid.layout.json") + " --dry-run");
  ASSERT_EQ(r.code, 0) << r.output;
  std::smatch m;
  ASSERT_TRUE(
      std::regex_search(r.output, m, std::regex(R"(travel ([0-9.]+) mm in layout order -> ([0-9.]+) mm planned)")))
      << r.output;
  EXPECT_LT(std::stod(m[2]), std::stod(m[1]));
  EXPECT_THAT(r.output, HasSubstr("dry run"));
}

TEST_F(CutCommand, WritesTheSameBytesAsTheLibraryGolden) {
  const std::string out = (dir_ / "job.gpgl").string();
  const CliRun r = run(two_pieces() + " --page 1 -o " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(read_file(out), read_file(test::data("plotter/two-pieces-p1.cameo3.card-160gsm.gpgl")));
}

TEST_F(CutCommand, SendsToTheMockPlotter) {
  const CliRun r = run(two_pieces() + " --transport mock");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("sent page 2"));
  EXPECT_THAT(r.output, HasSubstr("plotter says \"CAMEO 3 V1.60\""));
}

TEST_F(CutCommand, VanishingPlotterFailsNamingThePath) {
  const CliRun r = run(two_pieces() + " --transport mock:vanish-after=300");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("page 1, path "));
  EXPECT_THAT(r.output, HasSubstr("disconnected"));
  EXPECT_THAT(r.output, ::testing::Not(HasSubstr("sent page 1")));
}

TEST_F(CutCommand, ExitCodes) {
  EXPECT_EQ(run(two_pieces() + " --page 0 --dry-run").code, 2);
  EXPECT_EQ(run(two_pieces() + " --page 3 --dry-run").code, 2);
  EXPECT_EQ(run(two_pieces() + " --device nosuch --dry-run").code, 2);
  EXPECT_EQ(run(two_pieces() + " --transport carrier-pigeon").code, 2);
  EXPECT_EQ(run(two_pieces() + " --material vellum --dry-run").code, 1);
  EXPECT_EQ(run((dir_ / "missing.json").string() + " --dry-run").code, 1);
  const std::string bad = (dir_ / "bad.layout.json").string();
  write_file_atomic(
      bad,
      R"({"format":"foldkit-layout","version":1,"pages":[{"width_mm":10,"height_mm":10,"paths":[{"op":"cut","points":[[0,0],[20,0]]}]}]})");
  const CliRun r = run(bad + " --dry-run");
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.output, HasSubstr("off the page"));
  // A Portrait 3 has one holder, card-160gsm scores with a tool in holder 2: refused.
  EXPECT_EQ(run(two_pieces() + " --device portrait3 --dry-run").code, 2);
  EXPECT_EQ(run(two_pieces() + " --device portrait3 --material copy-paper-80gsm --dry-run").code, 0);
}

// Issue 20: the tools in the holders, the mat, the busy limit and the HPGL axes from the command line.
TEST_F(CutCommand, ToolsMatBusyLimitAndHpglSwap) {
  const std::string a = (dir_ / "auto.gpgl").string(), r = (dir_ / "ratchet.gpgl").string();
  ASSERT_EQ(run(two_pieces() + " --page 1 -o " + a).code, 0);
  ASSERT_EQ(run(two_pieces() + " --page 1 --tool1 ratchet -o " + r).code, 0);
  EXPECT_THAT(read_file(a), HasSubstr("FC18,1,1\x03TF3,1\x03"));
  EXPECT_THAT(read_file(r), ::testing::Not(HasSubstr("TF")));
  // A pen where the blade should be: refused before anything is written.
  const CliRun pen = run(two_pieces() + " --page 1 --tool1 pen --dry-run");
  EXPECT_EQ(pen.code, 2) << pen.output;
  EXPECT_THAT(pen.output, HasSubstr("holds a pen"));
  EXPECT_EQ(run(two_pieces() + " --tool2 laser --dry-run").code, 2);
  EXPECT_EQ(run(two_pieces() + " --busy-timeout 0 --dry-run").code, 2);
  const std::string m = (dir_ / "mat.gpgl").string();
  ASSERT_EQ(run(two_pieces() + " --page 1 --mat 0 -o " + m).code, 0);
  EXPECT_TRUE(read_file(m).starts_with("TG0\x03"));
  EXPECT_EQ(run(two_pieces() + " --mat 5 --dry-run").code, 2);
  const std::string h = (dir_ / "plain.hpgl").string(), s = (dir_ / "swapped.hpgl").string();
  ASSERT_EQ(run(two_pieces() + " --page 1 -o " + h).code, 0);
  ASSERT_EQ(run(two_pieces() + " --page 1 --hpgl-swap-xy -o " + s).code, 0);
  EXPECT_NE(read_file(h), read_file(s));
  // The Cameo 4 job goes to a mock playing a Cameo 4: nothing refused.
  const CliRun c4 = run(two_pieces() + " --model cameo4 --device mock");
  EXPECT_EQ(c4.code, 0) << c4.output;
  EXPECT_THAT(c4.output, ::testing::Not(HasSubstr("rejected")));
}

TEST_F(CutCommand, ListsDevicesAndMaterials) {
  const CliRun d = run("--list-devices");
  EXPECT_EQ(d.code, 0);
  EXPECT_THAT(d.output, HasSubstr("cameo3        0b4d:112f"));
  EXPECT_EQ(run("--models", "plotters").output, d.output);
  const CliRun m = run("--list-materials");
  EXPECT_EQ(m.code, 0);
  EXPECT_THAT(m.output, HasSubstr("copy-paper-80gsm"));
}

TEST_F(CutCommand, PlottersSaysClearlyWhenThereIsNone) {
  // The test machine has no plotter (umockdev tests cover one being there).
  const CliRun r = run("", "plotters");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("No cutting plotter found on USB"));
}

TEST_F(CutCommand, DeviceAndProtocolChoices) {
  const std::string plt = (dir_ / "job.plt").string(), gpgl = (dir_ / "job.gpgl").string();
  // file:PATH is a job file; the protocol follows its extension...
  ASSERT_EQ(run(two_pieces() + " --page 1 --device file:" + plt).code, 0);
  EXPECT_TRUE(read_file(plt).starts_with("IN;SP2;VS10;FS50;PU"));  // creases first, holder 2
  ASSERT_EQ(run(two_pieces() + " --page 1 --device file:" + gpgl).code, 0);
  EXPECT_EQ(read_file(gpgl), read_file(test::data("plotter/two-pieces-p1.cameo3.card-160gsm.gpgl")));
  // ... unless --protocol says otherwise; GPGL when the name says nothing.
  const std::string other = (dir_ / "job.out").string();
  ASSERT_EQ(run(two_pieces() + " --page 1 --protocol hpgl --device file:" + other).code, 0);
  EXPECT_TRUE(read_file(other).starts_with("IN;"));
  ASSERT_EQ(run(two_pieces() + " --page 1 --device file:" + other).code, 0);
  EXPECT_TRUE(read_file(other).starts_with("TG1\x03"));
  // Combinations that cannot work are usage errors.
  EXPECT_EQ(run(two_pieces() + " --protocol hpgl --device usb").code, 2);
  EXPECT_EQ(run(two_pieces() + " --protocol hpgl --device mock").code, 2);
  EXPECT_EQ(run(two_pieces() + " --protocol pcl --dry-run").code, 2);
  EXPECT_EQ(run(two_pieces() + " --device usb:nosuch").code, 2);
  EXPECT_EQ(run(two_pieces() + " --device tty:" + (dir_ / "ttyNONE").string()).code, 2);
  EXPECT_EQ(run(two_pieces() + " --device mock:frobnicate").code, 2);
  EXPECT_EQ(run(two_pieces() + " --preview x.svg --dry-run").code, 2);
  // No plotter on the test machine: a clear message, exit 1.
  const CliRun usb = run(two_pieces() + " --device usb");
  EXPECT_EQ(usb.code, 1);
  EXPECT_THAT(usb.output, HasSubstr("no Silhouette plotter found on USB"));
}

TEST_F(CutCommand, MockPreviewPerPage) {
  const std::string svg = (dir_ / "cut.svg").string();
  const CliRun r = run(two_pieces() + " --device mock --preview " + svg);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("mock plotter cut 6 strokes, end of job seen"));
  EXPECT_THAT(read_file((dir_ / "cut-p1.svg").string()), HasSubstr("width=\"210mm\""));
  EXPECT_TRUE(std::filesystem::exists(dir_ / "cut-p2.svg"));
  const std::string png = (dir_ / "p1.png").string();
  ASSERT_EQ(run(two_pieces() + " --page 1 --device mock --preview " + png).code, 0);
  EXPECT_TRUE(read_file(png).starts_with("\x89PNG"));
}

// Unplugged mid-job, then --resume: the two runs together cut every stroke of the job once.
TEST_F(CutCommand, ResumeAfterUnplugSendsNothingTwice) {
  const std::string progress = (dir_ / "progress.json").string();
  const std::string first = (dir_ / "first.gpgl").string(), second = (dir_ / "second.gpgl").string();
  const std::string whole = (dir_ / "whole.gpgl").string();
  ASSERT_EQ(run(two_pieces() + " --page 1 -o " + whole).code, 0);
  const CliRun a =
      run(two_pieces() + " --page 1 --device mock:vanish-after=300,record=" + first + " --resume-file " + progress);
  EXPECT_EQ(a.code, 1) << a.output;
  EXPECT_THAT(a.output, HasSubstr("reached page 1, inside path"));
  EXPECT_THAT(a.output, HasSubstr("run the same command with --resume"));
  EXPECT_THAT(read_file(progress), HasSubstr("\"delivered_bytes\": 291"));
  // Without --resume an existing progress file is not overwritten.
  EXPECT_EQ(run(two_pieces() + " --page 1 --device mock --resume-file " + progress).code, 2);
  // Other options make other bytes: refused.
  EXPECT_EQ(run(two_pieces() + " --page 1 --overcut 1 --device mock --resume --resume-file " + progress).code, 2);
  const CliRun b =
      run(two_pieces() + " --page 1 --device mock:record=" + second + " --resume --resume-file " + progress);
  ASSERT_EQ(b.code, 0) << b.output;
  EXPECT_THAT(b.output, HasSubstr("resuming page 1, inside path"));
  EXPECT_FALSE(std::filesystem::exists(progress));
  // The first plotter got a piece of a command before the cable went: not executed.
  std::string got_first = read_file(first);
  got_first.resize(got_first.rfind('\x03') + 1);
  const DecodedGpgl x = decode_gpgl(got_first), y = decode_gpgl(read_file(second));
  const DecodedGpgl w = decode_gpgl(read_file(whole));
  std::size_t segments = 0, whole_segments = 0;
  for (const auto* d : {&x, &y})
    for (const auto& s : d->strokes) segments += s.points.size() - 1;
  for (const auto& s : w.strokes) whole_segments += s.points.size() - 1;
  EXPECT_EQ(segments, whole_segments);
  // One pair per D: the cable went inside a stroke, whose first segments the first plotter cut
  // and whose rest the resumed run cuts after a tool-up move: one stroke in two parts.
  EXPECT_EQ(x.strokes.size() + y.strokes.size(), w.strokes.size() + 1);
  EXPECT_TRUE(y.ended);
}

TEST_F(CutCommand, NoMediaAndPausedPlotter) {
  const CliRun none = run(two_pieces() + " --page 1 --device mock:no-media");
  EXPECT_EQ(none.code, 1);
  EXPECT_THAT(none.output, HasSubstr("no media loaded: load the sheet"));
  const CliRun waited = run(two_pieces() + " --page 1 --device mock:status=22 --wait-media 5");
  EXPECT_EQ(waited.code, 0) << waited.output;
  EXPECT_THAT(waited.output, HasSubstr("no media loaded: load the sheet on its mat and press Load"));
  const CliRun paused = run(two_pieces() + " --page 1 --device mock:status=33");
  EXPECT_EQ(paused.code, 0) << paused.output;
  EXPECT_THAT(paused.output, HasSubstr("paused on the plotter"));
}

// Ctrl-C while cutting: exit 130, the plotter gets the end-of-job commands (tool up, home).
TEST_F(CutCommand, InterruptLiftsTheToolAndParks) {
  const std::string record = (dir_ / "got.gpgl").string(), progress = (dir_ / "p.json").string();
  const std::string cmd = "sh -c '" + std::string(FOLDKIT_BINARY) + " cut " +
                          test::data("layout/hexagon-grid.layout.json") +
                          " --device mock:delay-ms=150,record=" + record + " --resume-file " + progress +
                          " >/dev/null 2>&1 & pid=$!; "
                          // Interrupt only once the cut is under way (its progress file is written
                          // after the first chunk): a fixed sleep raced a slow start (sanitizer
                          // build), and a background job ignores SIGINT until main installs its
                          // handler.
                          "i=0; while [ ! -s " +
                          progress +
                          " ] && [ $i -lt 600 ]; do sleep 0.05; i=$((i+1)); done; "
                          "kill -INT $pid; wait $pid; echo $?'";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_TRUE(p);
  char buf[64] = {0};
  const std::size_t n = fread(buf, 1, sizeof buf - 1, p);
  pclose(p);
  EXPECT_EQ(std::string(buf, n), "130\n");
  const DecodedGpgl d = decode_gpgl(read_file(record));
  ASSERT_GE(d.commands.size(), 6u);
  EXPECT_TRUE(d.ended);
  EXPECT_EQ(d.commands[d.commands.size() - 4], "M0,0");
  EXPECT_THAT(read_file(progress), HasSubstr("\"reached\": \"page 1"));
}

// The whole chain: model -> net -> layout -> cut job bytes -> decoded strokes == layout paths.
TEST_F(CutCommand, LayoutThenCutDecodesBackToTheLayout) {
  const std::string bin = FOLDKIT_BINARY;
  const std::string net = (dir_ / "cube.net.json").string(), pdf = (dir_ / "cube.pdf").string();
  const std::string model = std::string(FOLDKIT_SHARED_MODELS) + "/classic/cube.off";
  ASSERT_EQ(std::system((bin + " net " + model + " -o " + net + " >/dev/null 2>&1").c_str()), 0);
  ASSERT_EQ(std::system((bin + " layout " + net + " -o " + pdf + " --height 60 >/dev/null 2>&1").c_str()), 0);
  const std::string layout_path = (dir_ / "cube.layout.json").string();
  const LayoutDocument layout = read_layout_file(layout_path);
  const std::string job = (dir_ / "cube.gpgl").string();
  const CliRun r = run(layout_path + " --page 1 --overcut 0 -o " + job);
  ASSERT_EQ(r.code, 0) << r.output;
  const DecodedGpgl d = decode_gpgl(read_file(job));
  const LayoutPage& page = layout.pages[0];
  ASSERT_EQ(d.strokes.size(),
            page.paths.size() - std::count_if(page.paths.begin(), page.paths.end(),
                                              [](const LayoutPath& p) { return p.op == PathOp::Draw; }));
  int cuts = 0;
  for (const LayoutPath& lp : page.paths) {
    if (lp.op == PathOp::Draw) continue;
    cuts += lp.op == PathOp::Cut;
    bool found = false;
    for (const DecodedStroke& s : d.strokes) {
      if (s.points.size() != lp.points.size() + (lp.closed ? 1 : 0)) continue;
      bool all = true;
      for (const Vec2& p : lp.points) {
        bool hit = false;
        for (const Vec2& q : s.points) hit = hit || norm(p - q) <= 0.0354;  // half a device unit (0.05 mm) on each axis
        all = all && hit;
      }
      if (all && s.holder == (lp.op == PathOp::Cut ? 1 : 2)) found = true;
    }
    EXPECT_TRUE(found) << to_string(lp.op) << " path at " << lp.points[0].x << ", " << lp.points[0].y;
  }
  EXPECT_GE(cuts, 1);
  // Creases before every cut.
  bool cutting = false;
  for (const DecodedStroke& s : d.strokes) {
    if (s.holder == 1) cutting = true;
    EXPECT_FALSE(cutting && s.holder == 2) << "crease after a cut";
  }
}

}  // namespace
}  // namespace foldkit::plotter
