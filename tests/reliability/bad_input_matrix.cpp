// The bad-input matrix: every CLI command against missing, empty, wrong-format and truncated
// inputs, unwritable output paths, a full disk, and Ctrl-C during long runs. Each row must end
// with a clear message on stderr (naming the file, no "internal error"), a defined exit code,
// and any earlier output file left as it was. Rows are printed as "[matrix] | ... |" lines
// (docs/reliability.md collects them).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "foldkit/net/net_file.hpp"
#include "run_foldkit.hpp"

namespace foldkit {
namespace {

namespace fs = std::filesystem;
using testing::read_text;
using testing::run_foldkit;
using testing::RunFaults;
using testing::RunResult;
using testing::write_text;

const std::string kExamples = std::string(FOLDKIT_SOURCE_DIR) + "/examples/geometry/";
const std::string kPrevious = "earlier output: must survive a failed run\n";

enum class Input { Model, Net, Layout, Kit };

// One command as the matrix runs it: {in} is the input file, {out} the output file or folder.
struct Command {
  std::string name;
  Input input;
  std::vector<std::string> args;
  std::string out_ext;                     // extension of {out}; empty: the command writes no file
  std::string kept_file;                   // the file under {out} whose earlier content is checked ("" = {out} itself)
  std::vector<std::string> dev_full_args;  // the same run with a write going to /dev/full (empty: n/a)
};

const std::vector<Command>& commands() {
  static const std::vector<Command> c = {
      {"info", Input::Model, {"info", "{in}"}, "", "", {}},
      {"simplify", Input::Model, {"simplify", "{in}", "--faces", "20", "-o", "{out}"}, ".off", "", {}},
      {"net", Input::Model, {"net", "{in}", "-o", "{out}"}, ".net.json", "", {"net", "{in}", "-o", "/dev/full"}},
      {"unfold",
       Input::Model,
       {"unfold", "{in}", "--time-limit", "10", "-o", "{out}"},
       ".net.json",
       "",
       {"unfold", "{in}", "--time-limit", "10", "-o", "/dev/full"}},
      {"learn",
       Input::Model,
       {"learn", "{in}", "--iterations", "2", "--unfolders", "4", "--population", "20", "--generations", "5",
        "--time-limit", "10", "-o", "{out}"},
       ".net.json",
       "",
       {"learn", "{in}", "--iterations", "2", "--unfolders", "4", "--population", "20", "--generations", "5",
        "--time-limit", "10", "-o", "/dev/full"}},
      {"appt", Input::Model, {"appt", "{in}", "--nets", "2", "--plans", "1", "--learn-time-limit", "2"}, "", "", {}},
      {"check", Input::Net, {"check", "{in}"}, "", "", {}},
      {"features", Input::Net, {"features", "{in}"}, "", "", {}},
      {"plan",
       Input::Net,
       {"plan", "{in}", "--time-limit", "5", "-o", "{out}"},
       ".net.json",
       "",
       {"plan", "{in}", "--time-limit", "5", "-o", "/dev/full"}},
      {"export", Input::Net, {"export", "{in}", "-o", "{out}"}, ".fold", "", {}},
      {"layout", Input::Net, {"layout", "{in}", "-o", "{out}", "--layout", "{out}.layout.json"}, ".svg", "", {}},
      {"simulate", Input::Net, {"simulate", "{in}", "--steps", "30", "-o", "{out}"}, "", ".json", {}},
      {"cut",
       Input::Layout,
       {"cut", "{in}", "--model", "cameo3", "-o", "{out}"},
       ".gpgl",
       "",
       {"cut", "{in}", "--protocol", "hpgl", "-o", "/dev/full"}},
      {"kit", Input::Kit, {"kit", "{in}", "--time-limit", "5", "-o", "{out}"}, "", "/report.json", {}},
  };
  return c;
}

// The matrix's fixtures: one good file per input kind and its broken variants.
class Fixtures {
 public:
  static Fixtures& get() {
    static Fixtures f;
    return f;
  }
  fs::path dir;
  std::map<Input, fs::path> good;
  std::map<Input, std::string> ext = {
      {Input::Model, ".off"}, {Input::Net, ".net.json"}, {Input::Layout, ".layout.json"}, {Input::Kit, ".toml"}};

  fs::path variant(Input in, const std::string& kind) const { return dir / ("in-" + kind + ext.at(in)); }

 private:
  Fixtures() {
    dir = fs::path(::testing::TempDir()) / ("foldkit-matrix-" + std::to_string(getpid()));
    fs::create_directories(dir);
    good[Input::Model] = kExamples + "octahedron.off";
    good[Input::Net] = dir / "good.net.json";
    good[Input::Layout] = dir / "good.layout.json";
    good[Input::Kit] = dir / "good.toml";
    run_foldkit({"net", good[Input::Model].string(), "-o", good[Input::Net].string()});
    run_foldkit({"layout", good[Input::Net].string(), "-o", (dir / "good.svg").string(), "--layout",
                 good[Input::Layout].string()});
    write_text(good[Input::Kit],
               "format = \"foldkit-kit\"\nversion = 1\ntitle = \"Matrix\"\n\n[[models]]\n"
               "name = \"octahedron\"\nmesh = \"" +
                   kExamples + "octahedron.off\"\n");
    // Wrong format: each input gets the text of another kind of file.
    const std::map<Input, Input> wrong = {{Input::Model, Input::Net},
                                          {Input::Net, Input::Model},
                                          {Input::Layout, Input::Net},
                                          {Input::Kit, Input::Layout}};
    for (const auto& [in, path] : good) {
      const std::string text = read_text(path);
      write_text(variant(in, "empty"), "");
      write_text(variant(in, "wrong"), read_text(good[wrong.at(in)]));
      write_text(variant(in, "truncated"), text.substr(0, text.size() / 2));
    }
    write_text(dir / "a-file", "a file, not a folder\n");
  }
};

std::string substitute(const std::string& a, const std::string& in, const std::string& out) {
  std::string s = a;
  for (const auto& [key, value] : {std::pair<std::string, std::string>{"{in}", in}, {"{out}", out}})
    for (std::size_t p; (p = s.find(key)) != std::string::npos;) s.replace(p, key.size(), value);
  return s;
}

std::vector<std::string> args_for(const std::vector<std::string>& tmpl, const std::string& in, const std::string& out) {
  std::vector<std::string> v;
  for (const auto& a : tmpl) v.push_back(substitute(a, in, out));
  return v;
}

std::string last_line(const std::string& err) {
  std::string s = err;
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  const auto nl = s.find_last_of("\n\r");
  return nl == std::string::npos ? s : s.substr(nl + 1);
}

void print_row(const std::string& command, const std::string& fault, const RunResult& r, const std::string& kept) {
  std::string msg = last_line(r.err);
  for (char& c : msg)
    if (c == '|') c = '/';
  const std::string dir = Fixtures::get().dir.string();
  for (std::size_t p; (p = msg.find(dir)) != std::string::npos;) msg.replace(p, dir.size(), "…");
  if (msg.size() > 110) msg = msg.substr(0, 107) + "...";
  std::printf("[matrix] | %s | %s | %d | %s | %s |\n", command.c_str(), fault.c_str(), r.code, msg.c_str(),
              kept.c_str());
  std::fflush(stdout);
}

// A clear message: the last stderr line is foldkit's one-line error, names the file, and is
// not an internal error or a crash report.
void expect_clear_message(const RunResult& r, const std::string& names) {
  const std::string line = last_line(r.err);
  EXPECT_EQ(line.rfind("foldkit", 0), 0u) << "stderr:\n" << r.err;
  EXPECT_NE(line.find(names), std::string::npos) << "message does not name " << names << ":\n" << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("terminate called"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("Sanitizer"), std::string::npos) << r.err;
  EXPECT_FALSE(r.timed_out);
}

fs::path output_for(const Command& c, const std::string& row) {
  const fs::path out = Fixtures::get().dir / ("out-" + c.name + "-" + row + c.out_ext);
  if (c.out_ext.empty() && !c.kept_file.empty() && c.kept_file.front() == '/') fs::create_directories(out);
  return out;
}

fs::path kept_path(const Command& c, const fs::path& out) {
  return c.kept_file.empty() ? out : fs::path(out.string() + c.kept_file);
}

bool writes_output(const Command& c) { return !c.out_ext.empty() || !c.kept_file.empty(); }

// No temporary file of an atomic write may be left behind in `dir`.
void expect_no_temporaries(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << "left behind: " << e.path();
}

class BadInput : public ::testing::TestWithParam<std::string> {};

TEST_P(BadInput, EveryCommandExitsOneNamingTheFileAndKeepsEarlierOutput) {
  const std::string kind = GetParam();
  Fixtures& fx = Fixtures::get();
  for (const Command& c : commands()) {
    SCOPED_TRACE(c.name + " with a " + kind + " input");
    const fs::path in =
        kind == "missing" ? fx.dir / ("does-not-exist" + fx.ext.at(c.input)) : fx.variant(c.input, kind);
    const fs::path out = output_for(c, kind);
    if (writes_output(c)) write_text(kept_path(c, out), kPrevious);
    const RunResult r = run_foldkit(args_for(c.args, in.string(), out.string()));
    EXPECT_EQ(r.code, 1) << r.err;
    expect_clear_message(r, in.string());
    std::string kept = "n/a";
    if (writes_output(c)) {
      const bool same = read_text(kept_path(c, out)) == kPrevious;
      EXPECT_TRUE(same) << kept_path(c, out) << " was changed";
      kept = same ? "yes" : "NO";
    }
    print_row(c.name, kind + " input", r, kept);
  }
}

INSTANTIATE_TEST_SUITE_P(Matrix, BadInput, ::testing::Values("missing", "empty", "wrong", "truncated"));

TEST(BadOutput, UnwritablePathExitsOneNamingIt) {
  Fixtures& fx = Fixtures::get();
  for (const Command& c : commands()) {
    if (!writes_output(c)) continue;
    SCOPED_TRACE(c.name);
    // A folder that is a file: unwritable even for root.
    const fs::path out = fx.dir / "a-file" / ("out" + c.out_ext);
    const RunResult r = run_foldkit(args_for(c.args, fx.good.at(c.input).string(), out.string()));
    EXPECT_EQ(r.code, 1) << r.err;
    expect_clear_message(r, (fx.dir / "a-file").string());
    print_row(c.name, "unwritable output", r, "n/a");
  }
}

TEST(BadOutput, DevFullExitsOneWithNoSpaceLeft) {
  Fixtures& fx = Fixtures::get();
  for (const Command& c : commands()) {
    if (c.dev_full_args.empty()) continue;
    SCOPED_TRACE(c.name);
    const RunResult r = run_foldkit(args_for(c.dev_full_args, fx.good.at(c.input).string(), ""));
    EXPECT_EQ(r.code, 1) << r.err;
    expect_clear_message(r, "/dev/full");
    EXPECT_NE(last_line(r.err).find("No space left"), std::string::npos) << r.err;
    print_row(c.name, "output /dev/full", r, "n/a");
  }
}

TEST(BadOutput, FullDiskKeepsTheEarlierOutputAndNoTemporaries) {
  Fixtures& fx = Fixtures::get();
  for (const Command& c : commands()) {
    if (!writes_output(c)) continue;
    SCOPED_TRACE(c.name);
    const fs::path out = output_for(c, "disk-full");
    write_text(kept_path(c, out), kPrevious);
    RunFaults f;
    f.file_size_limit = 16;  // any real output is larger: its write fails like on a full disk
    const RunResult r = run_foldkit(args_for(c.args, fx.good.at(c.input).string(), out.string()), f);
    EXPECT_EQ(r.code, 1) << r.err;
    expect_clear_message(r, out.string());
    const bool same = read_text(kept_path(c, out)) == kPrevious;
    EXPECT_TRUE(same) << kept_path(c, out) << " was changed";
    expect_no_temporaries(kept_path(c, out).parent_path());
    print_row(c.name, "disk full (16-byte file limit)", r, same ? "yes" : "NO");
  }
}

TEST(BadUsage, UnknownOptionExitsTwo) {
  for (const std::string name : {"info", "simplify", "net", "check", "features", "learn", "plan", "appt", "unfold",
                                 "export", "layout", "cut", "simulate", "kit", "bench"}) {
    SCOPED_TRACE(name);
    const RunResult r = run_foldkit({name, "--no-such-option"});
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_FALSE(r.err.empty());
  }
}

// ---- Ctrl-C ----

TEST(Interrupt, UnfoldWritesItsBestNetCompletelyAndExits130) {
  const std::string star = kExamples + "star.off";  // no single linearly foldable net: searches to the limit
  const fs::path out = Fixtures::get().dir / "interrupted-unfold.net.json";
  write_text(out, kPrevious);
  RunFaults f;
  f.interrupt_when_stderr_has = "unfold [";
  const RunResult r = run_foldkit({"unfold", star, "--time-limit", "120", "-o", out.string()}, f);
  EXPECT_EQ(r.code, 130) << r.err;
  EXPECT_NE(last_line(r.err).find("interrupted"), std::string::npos) << r.err;
  EXPECT_LT(r.seconds, 60);
  // The earlier file is replaced by a whole net (never half of one): a search always ends with its best.
  const Net net = read_net_file(out.string());
  EXPECT_EQ(net.num_faces(), 24);
  EXPECT_EQ(nlohmann::json::parse(net.extras_json)["unfold"]["status"], "cancelled");
  expect_no_temporaries(out.parent_path());
  print_row("unfold", "SIGINT during the search", r, "replaced by the best net (complete)");
}

TEST(Interrupt, LayoutWritesNothingAndExits130) {
  const std::string bunny = std::string(FOLDKIT_SHARED_MODELS) + "/classic/bunny-3674.obj";
  if (!fs::exists(bunny)) GTEST_SKIP() << bunny;
  const fs::path dir = Fixtures::get().dir;
  const fs::path net = dir / "bunny.net.json", sheet = dir / "interrupted.svg",
                 layout = dir / "interrupted.layout.json";
  ASSERT_EQ(run_foldkit({"net", bunny, "-o", net.string()}).code, 0);
  write_text(sheet, kPrevious);
  write_text(layout, kPrevious);
  RunFaults f;
  f.interrupt_when_stderr_has = "layout [";
  const RunResult r = run_foldkit({"layout", net.string(), "-o", sheet.string(), "--layout", layout.string()}, f);
  EXPECT_EQ(r.code, 130) << r.err;
  EXPECT_NE(last_line(r.err).find("interrupted"), std::string::npos) << r.err;
  const bool same = read_text(sheet) == kPrevious && read_text(layout) == kPrevious;
  EXPECT_TRUE(same);
  expect_no_temporaries(dir);
  print_row("layout", "SIGINT during the layout", r, same ? "yes" : "NO");
}

TEST(Interrupt, CutToASlowDeviceStopsBetweenChunksAndExits130) {
  const fs::path dir = Fixtures::get().dir;
  const fs::path fifo = dir / "plotter.fifo";
  fs::remove(fifo);
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  // The plotter: a FIFO drained 4 KiB at a time through a one-page pipe buffer, so sending the
  // bunny's job (about 100 KiB of HPGL) takes many chunks and Ctrl-C lands between two of them.
  const int reader = open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(reader, 0);
  fcntl(reader, F_SETPIPE_SZ, 4096);
  const std::string bunny = std::string(FOLDKIT_SHARED_MODELS) + "/classic/bunny-3674.obj";
  const fs::path layout = dir / "cut-bunny.layout.json";
  if (!fs::exists(bunny)) GTEST_SKIP() << bunny;
  ASSERT_EQ(run_foldkit({"net", bunny, "-o", (dir / "cut-bunny.net.json").string()}).code, 0);
  ASSERT_EQ(run_foldkit({"layout", (dir / "cut-bunny.net.json").string(), "-o", (dir / "cut-bunny.svg").string(),
                         "--layout", layout.string()})
                .code,
            0);
  RunFaults f;
  f.slow_reader_fd = reader;
  f.interrupt_after_fifo_bytes = 8192;
  const RunResult r =
      run_foldkit({"cut", layout.string(), "--protocol", "hpgl", "--device", "file:" + fifo.string(), "-y"}, f);
  close(reader);
  EXPECT_EQ(r.code, 130) << r.out << r.err;
  EXPECT_NE(r.err.find("tool lifted"), std::string::npos) << r.err;  // the plotter is told to stop safely
  EXPECT_NE(last_line(r.err).find("interrupted"), std::string::npos) << r.err;
  print_row("cut", "SIGINT while sending to the plotter", r, "n/a (device)");
}

}  // namespace
}  // namespace foldkit
