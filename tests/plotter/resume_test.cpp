// Faults while sending and carrying on afterwards: unplugged at every point of a job then
// resumed (nothing cut twice, nothing missed), Ctrl-C (tool lifted and parked), a paused
// plotter, no media, malformed commands, and the mock's preview picture.
#include "foldkit/plotter/resume_job.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <sstream>

#include "foldkit/error.hpp"
#include "foldkit/plotter/decode_gpgl.hpp"
#include "foldkit/plotter/encode_gpgl.hpp"
#include "foldkit/plotter/encode_hpgl.hpp"
#include "foldkit/plotter/mock_transport.hpp"
#include "foldkit/plotter/render_cut_preview.hpp"
#include "foldkit/plotter/send_job.hpp"
#include "test_helpers.hpp"

namespace foldkit::plotter {
namespace {

using ::testing::HasSubstr;

SendOptions fast() {
  SendOptions o;
  o.poll_interval = std::chrono::milliseconds(0);
  o.chunk_bytes = 256;  // many chunks, so failures land in many places
  return o;
}

PlannedJob grid_plan() {
  const auto layout = read_layout_file(test::data("layout/hexagon-grid.layout.json"));
  return plan_paths(cut_job_from_layout(layout, 0, test::material("card-220gsm")));
}

// Tool-down segments with their tool, in device units: the unit of "cut twice".
using Segment = std::tuple<int, int, long, long, long, long>;  // holder, force, from, to
std::multiset<Segment> segments(const DecodedGpgl& d) {
  std::multiset<Segment> out;
  for (const DecodedStroke& s : d.strokes)
    for (std::size_t i = 0; i + 1 < s.points.size(); ++i)
      out.insert({s.holder, s.force, std::lround(s.points[i].x * 20), std::lround(s.points[i].y * 20),
                  std::lround(s.points[i + 1].x * 20), std::lround(s.points[i + 1].y * 20)});
  return out;
}

std::multiset<Segment> merged(std::multiset<Segment> a, const std::multiset<Segment>& b) {
  a.insert(b.begin(), b.end());
  return a;
}

TEST(ResumeJob, UnpluggedAnywhereThenResumedCutsEverythingExactlyOnce) {
  const EncodedJob job = encode_gpgl(grid_plan(), *find_silhouette_model("cameo3"));
  const auto want = segments(decode_gpgl(job.bytes));
  ASSERT_GT(want.size(), 100u);
  int resumed_inside_a_path = 0;
  // Every 97th byte: inside commands, at chunk ends, in the set-up and in the end of job.
  for (std::size_t vanish = 5; vanish < job.bytes.size(); vanish += 97) {
    MockTransportOptions o;
    o.vanish_after_bytes = vanish;
    MockTransport first(o);
    std::size_t delivered = 0;
    try {
      send_job(first, job, fast());
      FAIL() << "no error at " << vanish;
    } catch (const SendError& e) {
      delivered = e.delivered();
      EXPECT_FALSE(e.cancelled());
    }
    // The plotter received exactly the commands up to `delivered` whole (escapes and FG aside).
    EXPECT_EQ(first.device().job_bytes().substr(0, delivered), job.bytes.substr(0, delivered));
    const ResumedJob r = resume_job(job, delivered);
    resumed_inside_a_path += r.from > 0 && job.span_at(r.from) && job.span_at(r.from)->begin < r.from;
    MockTransport second;
    send_job(second, r.job, fast());
    EXPECT_TRUE(second.device().rejected().empty());
    const auto got_first = segments(first.device().decoded());
    const auto got_second = segments(second.device().decoded());
    EXPECT_EQ(merged(got_first, got_second), want) << "unplugged after " << vanish << " bytes, resumed at " << r.from;
    // Nothing twice: no segment of the first run is in the second, beyond what the job repeats.
    for (const Segment& s : got_second)
      EXPECT_LE(got_first.count(s) + got_second.count(s), want.count(s)) << "cut twice, resume at " << r.from;
    EXPECT_TRUE(second.device().decoded().ended);
  }
  EXPECT_GT(resumed_inside_a_path, 3);
}

TEST(ResumeJob, TwoInterruptionsInARowMapBackToTheOriginalJob) {
  const EncodedJob job = encode_gpgl(grid_plan(), *find_silhouette_model("cameo3"));
  auto run = [&](const EncodedJob& j, std::optional<std::size_t> vanish, std::multiset<Segment>& cut) {
    MockTransportOptions o;
    o.vanish_after_bytes = vanish;
    MockTransport t(o);
    std::size_t delivered = j.bytes.size();
    try {
      send_job(t, j, fast());
    } catch (const SendError& e) {
      delivered = e.delivered();
    }
    cut = merged(cut, segments(t.device().decoded()));
    return delivered;
  };
  std::multiset<Segment> cut;
  const std::size_t d1 = run(job, job.bytes.size() / 3, cut);
  const ResumedJob r1 = resume_job(job, d1);
  const std::size_t d2 = run(r1.job, r1.job.bytes.size() / 2, cut);
  const std::size_t original = r1.original_offset(d2);
  EXPECT_GT(original, d1);
  const ResumedJob r2 = resume_job(job, original);
  run(r2.job, std::nullopt, cut);
  EXPECT_EQ(cut, segments(decode_gpgl(job.bytes)));
}

TEST(ResumeJob, HpglCarriesOnWithAToolUpMove) {
  const EncodedJob job = encode_hpgl(grid_plan());
  // Resume inside the third path, after its tool-up move and before its PD.
  const PathSpan& s = job.spans.at(2);
  const std::size_t pu_end = job.bytes.find(';', s.begin) + 1;
  ASSERT_LT(pu_end, s.end);
  const ResumedJob r = resume_job(job, pu_end);
  const std::string pu = job.bytes.substr(s.begin, pu_end - s.begin);
  EXPECT_EQ(r.job.bytes.substr(0, r.prefix), "IN;" + s.tool_commands + pu);
  EXPECT_EQ(r.job.bytes.substr(r.prefix), job.bytes.substr(pu_end));
  EXPECT_THROW(resume_job(job, pu_end - 1), UsageError);  // not at a command end
  EXPECT_THROW(resume_job(job, job.bytes.size() + 1), UsageError);
}

TEST(ResumeJob, RegistrationMarksAreSearchedAgain) {
  const PlannedJob plan = plan_paths(cut_job_from_layout(test::two_pieces(), 1, test::material("card-160gsm")));
  const EncodedJob job = encode_gpgl(plan, *find_silhouette_model("cameo3"));
  const std::size_t inside = job.bytes.find('\x03', job.spans.back().begin) + 1;  // after its first M
  const ResumedJob r = resume_job(job, inside);
  EXPECT_TRUE(decode_gpgl(r.job.bytes).registration_search);
  EXPECT_EQ(r.job.bytes.substr(0, job.setup_end), job.bytes.substr(0, job.setup_end));
}

// A send stopped between chunks (cancel or time limit): the plotter got the job up to there,
// then the end-of-job commands (tool up, home), and the error says how far it got.
void expect_stopped_and_parked(const SendError& e, const MockTransport& t, const EncodedJob& job) {
  EXPECT_THAT(e.what(), HasSubstr("tool lifted and parked"));
  EXPECT_GT(e.delivered(), 0u);
  EXPECT_LT(e.delivered(), job.end_begin);
  EXPECT_EQ(t.device().job_bytes(), job.bytes.substr(0, e.delivered()) + job.park_commands());
  const DecodedGpgl d = t.device().decoded();
  EXPECT_TRUE(d.ended);
  EXPECT_EQ(d.commands.back(), "TB50,0");
  EXPECT_EQ(d.commands[d.commands.size() - 4], "M0,0");
}

TEST(SendJob, CancelLiftsTheToolAndParks) {
  const EncodedJob job = encode_gpgl(grid_plan(), *find_silhouette_model("cameo3"));
  MockTransport t;
  CancelToken cancel;
  int chunks = 0;
  const ProgressCallback stop_after_three = [&](const ProgressEvent& e) {
    if (e.stage.starts_with("send") && ++chunks == 3) cancel.request();
  };
  try {
    SendOptions o = fast();
    o.stop.cancel = &cancel;
    send_job(t, job, o, stop_after_three);
    FAIL();
  } catch (const SendError& e) {
    EXPECT_TRUE(e.cancelled());
    expect_stopped_and_parked(e, t, job);
  }
}

// A time limit (an unattended cut must not run past it) stops between chunks the same way a
// cancel does: the tool lifted and parked, with cancelled() false.
TEST(SendJob, TimeLimitLiftsTheToolAndParks) {
  const EncodedJob job = encode_gpgl(grid_plan(), *find_silhouette_model("cameo3"));
  MockTransportOptions mo;
  mo.write_delay = std::chrono::milliseconds(20);
  MockTransport t(mo);
  SendOptions o = fast();
  o.stop.seconds = 0.5;
  try {
    send_job(t, job, o);
    FAIL() << "the whole job went out within the time limit";
  } catch (const SendError& e) {
    EXPECT_FALSE(e.cancelled());
    EXPECT_THAT(e.what(), HasSubstr("stopped at the time limit: tool lifted and parked"));
    expect_stopped_and_parked(e, t, job);
  }
  // Without a limit the same job goes out whole.
  MockTransport whole(mo);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_GT(send_job(whole, job, fast()).chunks, 10);
  EXPECT_GT(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(1000));
  EXPECT_EQ(whole.device().job_bytes(), job.bytes);
}

TEST(SendJob, WaitsForAPausedPlotterThenGivesUp) {
  const EncodedJob job = encode_gpgl(grid_plan(), *find_silhouette_model("cameo3"));
  {
    MockTransportOptions o;
    o.device.status_script = "0333";  // ready at the start, then paused for three polls
    MockTransport t(o);
    std::vector<std::string> messages;
    send_job(t, job, fast(), [&](const ProgressEvent& e) {
      if (e.stage == "plotter") messages.push_back(e.message);
    });
    EXPECT_EQ(t.device().job_bytes(), job.bytes);
    ASSERT_EQ(messages.size(), 1u);
    EXPECT_THAT(messages[0], HasSubstr("paused"));
  }
  MockTransportOptions o;
  o.device.status_script = "0";
  o.device.idle_status = '3';  // paused for good
  MockTransport t(o);
  SendOptions so = fast();
  so.pause_timeout = std::chrono::milliseconds(30);
  so.poll_interval = std::chrono::milliseconds(5);
  try {
    send_job(t, job, so);
    FAIL();
  } catch (const SendError& e) {
    EXPECT_THAT(e.what(), HasSubstr("stayed paused"));
    EXPECT_GT(e.delivered(), 0u);  // the first chunk went before the pause
  }
}

TEST(SendJob, NoMediaWaitsWhenAskedAndSaysWhy) {
  const EncodedJob job = encode_gpgl(grid_plan(), *find_silhouette_model("cameo3"));
  SendOptions so = fast();
  so.media_timeout = std::chrono::milliseconds(2000);
  {
    MockTransportOptions o;
    o.device.status_script = "22";  // the sheet goes in after two polls
    MockTransport t(o);
    std::string said;
    send_job(t, job, so, [&](const ProgressEvent& e) {
      if (e.stage == "plotter") said += e.message;
    });
    EXPECT_EQ(t.device().job_bytes(), job.bytes);
    EXPECT_THAT(said, HasSubstr("no media loaded: load the sheet"));
  }
  MockTransportOptions o;
  o.device.idle_status = '2';
  MockTransport t(o);
  so.media_timeout = std::chrono::milliseconds(30);
  so.poll_interval = std::chrono::milliseconds(5);
  try {
    send_job(t, job, so);
    FAIL();
  } catch (const SendError& e) {
    EXPECT_THAT(e.what(), HasSubstr("no media loaded after waiting"));
    EXPECT_EQ(e.delivered(), 0u);
  }
  EXPECT_TRUE(t.device().job_bytes().empty());
}

TEST(FakeSilhouette, RejectsMalformedCommands) {
  FakeSilhouette f;
  f.receive(
      "M1x,2\x03"
      "Q9\x03"
      "D5\x03"
      "M10,10\x03"
      "D20,20\x03");
  EXPECT_THAT(f.rejected(), ::testing::ElementsAre("M1x,2", "Q9", "D5"));
  ASSERT_EQ(f.decoded().strokes.size(), 1u);
  EXPECT_EQ(f.job_bytes(),
            "M10,10\x03"
            "D20,20\x03");
}

TEST(CutPreview, SvgAndPngShowEveryStrokePerTool) {
  const auto dir = std::filesystem::temp_directory_path() / ("foldkit-preview-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const PlannedJob plan = plan_paths(cut_job_from_layout(test::two_pieces(), 0, test::material("card-160gsm")));
  MockTransport t;
  send_job(t, encode_gpgl(plan, *find_silhouette_model("cameo3")), fast());
  const DecodedGpgl d = t.device().decoded();
  CutPreviewOptions o;
  o.width_mm = 210;
  o.height_mm = 297;
  write_cut_preview((dir / "p.svg").string(), d.strokes, o);
  const std::string svg = read_file((dir / "p.svg").string());
  EXPECT_THAT(svg, HasSubstr("width=\"210mm\""));
  // Page 1 of two-pieces: three cuts by the knife (red), three creases by the tool (blue, dashed).
  auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = svg.find(what); at != std::string::npos; at = svg.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("stroke:rgb(85%,10%,10%)"), 3u);
  EXPECT_EQ(count("stroke:rgb(10%,30%,90%)"), 3u);
  EXPECT_EQ(count("stroke-dasharray"), 3u);
  write_cut_preview((dir / "p.png").string(), d.strokes, o);
  const std::string png = read_file((dir / "p.png").string());
  EXPECT_TRUE(png.starts_with("\x89PNG"));
  EXPECT_THROW(write_cut_preview((dir / "p.pdf").string(), d.strokes, o), UsageError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace foldkit::plotter
