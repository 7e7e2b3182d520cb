// What foldkit sends, compared byte for byte with what Silhouette Studio sends a Cameo 3 (the
// decoded USB captures in tests/data/plotter/studio-captures/, from inkscape-silhouette's
// logs/*.pcapng) and, for machines no capture covers, with the command sequences of the
// reference drivers (inkscape-silhouette Graphtec.py, robocut Plotter.cpp), written out by
// hand here. docs/plotters.md quotes each line these follow.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "foldkit/error.hpp"
#include "foldkit/plotter/decode_gpgl.hpp"
#include "foldkit/plotter/encode_gpgl.hpp"
#include "foldkit/plotter/encode_hpgl.hpp"
#include "foldkit/plotter/fake_silhouette.hpp"
#include "foldkit/plotter/mock_transport.hpp"
#include "foldkit/plotter/send_job.hpp"
#include "test_helpers.hpp"

namespace foldkit::plotter {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

const SilhouetteModel& model(const std::string& key) {
  const SilhouetteModel* m = find_silhouette_model(key);
  if (!m) throw std::runtime_error("no model " + key);
  return *m;
}

// Decodes one capture line's payload: `|` is ETX, `\xNN` a byte, `\\` a backslash.
std::string unescape(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '|') {
      out += '\x03';
    } else if (s[i] == '\\' && i + 1 < s.size() && s[i + 1] == '\\') {
      out += '\\';
      ++i;
    } else if (s[i] == '\\' && i + 3 < s.size() && s[i + 1] == 'x') {
      out += static_cast<char>(std::stoi(s.substr(i + 2, 2), nullptr, 16));
      i += 3;
    } else {
      out += s[i];
    }
  }
  return out;
}

struct Capture {
  std::string setup_and_tool;  // job commands before the first stroke
  std::string end;             // job commands after the last stroke
};

// The job bytes Studio sent, without status polls, the sender's queries (FG, TB71, FA, TC) and
// the strokes (its binary `BE` form, which foldkit does not send).
Capture read_capture(const std::string& name) {
  std::ifstream in(test::data("plotter/studio-captures/" + name));
  if (!in) throw std::runtime_error("no capture " + name);
  Capture c;
  bool strokes_seen = false;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("OUT 0x1 ", 0) != 0) continue;
    const std::string payload = line.substr(8);
    if (payload == "\\x1b\\x05") continue;
    if (payload.find("BE") != std::string::npos) {
      strokes_seen = true;
      continue;
    }
    std::string bytes = unescape(payload);
    for (const char* query : {"FG\x03", "TB71\x03", "FA\x03", "TC\x03"})
      if (bytes == query) bytes.clear();
    (strokes_seen ? c.end : c.setup_and_tool) += bytes;
  }
  return c;
}

// A 12 x 12 inch page (Studio's Z6096,6096) with one 20 mm square cut in holder 1.
PlannedJob square(ToolSetting tool, double page_w = 304.8, double page_h = 304.8) {
  CutJob job;
  job.width_mm = page_w;
  job.height_mm = page_h;
  job.material = "test";
  CutPath sq;
  sq.closed = true;
  sq.points = {{20, 20}, {40, 20}, {40, 40}, {20, 40}};
  sq.tool = tool;
  job.paths = {sq};
  PlanOptions po;
  po.overcut_mm = 0;
  return plan_paths(job, po);
}

ToolSetting blade(HolderTool tool, int speed, int force, int depth, int holder = 1) {
  ToolSetting t;
  t.kind = ToolKind::Blade;
  t.tool = tool;
  t.speed = speed;
  t.force = force;
  t.depth = depth;
  t.holder = holder;
  return t;
}

// The encoded job without its strokes: set-up + tool, and end of job.
Capture without_strokes(const EncodedJob& e) {
  return {e.bytes.substr(0, e.spans.front().begin), e.bytes.substr(e.end_begin)};
}

void expect_matches_capture(const EncodedJob& e, const std::string& capture) {
  const Capture ours = without_strokes(e), studio = read_capture(capture);
  EXPECT_EQ(ours.setup_and_tool, studio.setup_and_tool) << capture;
  EXPECT_EQ(ours.end, studio.end) << capture;
}

TEST(StudioCapture, ParserReadsTheCaptures) {
  const Capture c = read_capture("silhouette_cameo3_default_settings.txt");
  EXPECT_EQ(c.setup_and_tool,
            "TG1\x03"
            "FN0\x03"
            "TB50,0\x03"
            "\\0,0\x03"
            "Z6096,6096\x03"
            "J1\x03"
            "!5,1\x03"
            "FX10,1\x03"
            "FE0,1\x03"
            "FF1,0,1\x03"
            "FF1,1,1\x03"
            "FC0,1,1\x03"
            "FC18,1,1\x03"
            "TF1,1\x03");
  EXPECT_EQ(c.end,
            "L0\x03"
            "\\0,0\x03"
            "M0,0\x03"
            "J0\x03"
            "FN0\x03"
            "TB50,0\x03");
}

TEST(StudioCapture, Cameo3DefaultSettingsAutoBladeDepth1) {
  expect_matches_capture(encode_gpgl(square(blade(HolderTool::AutoBlade, 5, 10, 1)), model("cameo3")),
                         "silhouette_cameo3_default_settings.txt");
}

TEST(StudioCapture, Cameo3AutoBladeDepth5) {
  expect_matches_capture(encode_gpgl(square(blade(HolderTool::AutoBlade, 5, 10, 5)), model("cameo3")),
                         "silhouette_cameo3_autoblade_depth5.txt");
}

TEST(StudioCapture, Cameo3RatchetBladeHasNoDepth) {
  const EncodedJob e = encode_gpgl(square(blade(HolderTool::RatchetBlade, 5, 10, 3)), model("cameo3"));
  expect_matches_capture(e, "silhouette_cameo3_ratchet_blade.txt");
  EXPECT_THAT(e.bytes, Not(HasSubstr("TF")));
}

TEST(StudioCapture, Cameo3BladeInHolder2) {
  expect_matches_capture(encode_gpgl(square(blade(HolderTool::RatchetBlade, 5, 10, 0, 2)), model("cameo3")),
                         "silhouette_cameo3_tool_2.txt");
}

TEST(StudioCapture, Cameo3Pen) {
  ToolSetting pen;
  pen.kind = ToolKind::Pen;
  pen.tool = HolderTool::Pen;
  pen.speed = 10;
  pen.force = 18;
  expect_matches_capture(encode_gpgl(square(pen), model("cameo3")), "silhouette_cameo3_pen.txt");
}

TEST(StudioCapture, Cameo3MaxSpeedMaxForce) {
  expect_matches_capture(encode_gpgl(square(blade(HolderTool::AutoBlade, 10, 33, 1)), model("cameo3")),
                         "silhouette_cameo3_max_speed_max_force.txt");
}

TEST(StudioCapture, Cameo3LongMatAndNoMat) {
  GpglOptions o;
  o.mat = 2;
  expect_matches_capture(encode_gpgl(square(blade(HolderTool::AutoBlade, 5, 10, 1)), model("cameo3"), o),
                         "silhouette_cameo3_12x24_cutting_mat.txt");
  // Without a mat Studio's cut area was 279.8 x 295 mm (Z5596,5900): the same page here.
  o.mat = 0;
  expect_matches_capture(encode_gpgl(square(blade(HolderTool::AutoBlade, 5, 10, 1), 295.0, 279.8), model("cameo3"), o),
                         "silhouette_cameo3_no_cutting_mat.txt");
}

// --- One pair per D ------------------------------------------------------------------------

TEST(EncodeGpglDraw, OnePairPerDrawByDefault) {
  const EncodedJob e = encode_gpgl(square(blade(HolderTool::AutoBlade, 5, 10, 1)), model("cameo3"));
  const DecodedGpgl d = decode_gpgl(e.bytes);
  int draws = 0;
  for (const std::string& c : d.commands)
    if (c.rfind("D", 0) == 0) {
      ++draws;
      EXPECT_EQ(std::count(c.begin(), c.end(), ','), 1) << c;
    }
  EXPECT_EQ(draws, 4);  // the square's four sides, each its own D
  EXPECT_THAT(e.bytes, HasSubstr("M400,400\x03"
                                 "D400,800\x03"
                                 "D800,800\x03"
                                 "D800,400\x03"
                                 "D400,400\x03"));
  GpglOptions o;
  o.max_points_per_draw = 3;  // the longer form stays an option, off by default
  EXPECT_THAT(encode_gpgl(square(blade(HolderTool::AutoBlade, 5, 10, 1)), model("cameo3"), o).bytes,
              HasSubstr("M400,400\x03"
                        "D400,800,800,800,800,400\x03"
                        "D400,400\x03"));
  o.max_points_per_draw = 0;
  EXPECT_THROW(encode_gpgl(square(blade(HolderTool::AutoBlade, 5, 10, 1)), model("cameo3"), o), UsageError);
}

// --- Registration-mark search ----------------------------------------------------------------

PlannedJob marked_square(double left_mm, double top_mm) {
  CutJob job;
  job.width_mm = 210;
  job.height_mm = 297;
  job.registration_marks = true;
  CutPath p;
  p.points = {{left_mm + 10, top_mm + 10}, {left_mm + 30, top_mm + 10}};
  p.tool = blade(HolderTool::AutoBlade, 5, 10, 1);
  job.paths = {p};
  return plan_paths(job);
}

TEST(EncodeGpglMarks, SearchStartsBeforeTheMarkClampedAtZero) {
  GpglOptions o;  // marks at 15 mm / 20 mm, 180 x 230 mm: search from 5 mm / 10 mm (Graphtec.py: 10 mm before)
  EXPECT_THAT(encode_gpgl(marked_square(15, 20), model("cameo3"), o).bytes, HasSubstr("TB123,4600,3600,200,100\x03"));
  o.marks.left_mm = 4;  // 10 mm before 4 mm is off the sheet: 0
  o.marks.top_mm = 8;
  EXPECT_THAT(encode_gpgl(marked_square(4, 8), model("cameo3"), o).bytes, HasSubstr("TB123,4600,3600,0,0\x03"));
  o.marks.search_margin_mm = 2.5;
  EXPECT_THAT(encode_gpgl(marked_square(4, 8), model("cameo3"), o).bytes, HasSubstr("TB123,4600,3600,110,30\x03"));
  o.marks.automatic_search = false;
  EXPECT_THAT(encode_gpgl(marked_square(4, 8), model("cameo3"), o).bytes, HasSubstr("TB23,4600,3600\x03"));
}

// --- TF only for the AutoBlade ---------------------------------------------------------------

TEST(EncodeGpglTools, DepthOnlyForAnAutoBladeInHolder1OfAnAutoBladeModel) {
  auto has_tf = [](const ToolSetting& t, const std::string& key) {
    return encode_gpgl(square(t), model(key)).bytes.find("TF") != std::string::npos;
  };
  EXPECT_TRUE(has_tf(blade(HolderTool::AutoBlade, 5, 10, 3), "cameo3"));
  EXPECT_FALSE(has_tf(blade(HolderTool::RatchetBlade, 5, 10, 3), "cameo3"));
  EXPECT_FALSE(has_tf(blade(HolderTool::AutoBlade, 5, 10, 3, 2), "cameo3"));  // TF is holder 1's
  EXPECT_FALSE(has_tf(blade(HolderTool::AutoBlade, 5, 10, 0), "cameo3"));     // depth 0: leave it
  EXPECT_FALSE(has_tf(blade(HolderTool::AutoBlade, 5, 10, 3), "cameo2"));     // no AutoBlade there
  EXPECT_TRUE(has_tf(blade(HolderTool::AutoBlade, 5, 10, 3), "cameo4"));
}

TEST(EncodeGpglTools, MaterialToolsReachTheJob) {
  Material m = test::material("card-160gsm");
  EXPECT_EQ(m.holder_tools[0], HolderTool::AutoBlade);
  EXPECT_EQ(m.holder_tools[1], HolderTool::ScoringTool);
  const CutJob job = cut_job_from_layout(test::two_pieces(), 0, m);
  EXPECT_THAT(encode_gpgl(plan_paths(job), model("cameo3")).bytes, HasSubstr("FC18,1,1\x03"
                                                                             "TF3,1\x03"));
  m.holder_tools[0] = HolderTool::RatchetBlade;
  EXPECT_THAT(encode_gpgl(plan_paths(cut_job_from_layout(test::two_pieces(), 0, m)), model("cameo3")).bytes,
              Not(HasSubstr("TF")));
  // A cut path needs a blade in its holder.
  m.holder_tools[0] = HolderTool::Pen;
  try {
    encode_gpgl(plan_paths(cut_job_from_layout(test::two_pieces(), 0, m)), model("cameo3"));
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_THAT(e.what(), HasSubstr("needs a blade but holder 1 holds a pen"));
  }
}

TEST(MaterialTools, ParsedFromTheMaterialFile) {
  const std::string base = R"({"format": "foldkit-material", "blade_depth": 2,
    "cut": {"force": 9, "speed": 4, "passes": 1}, "score": {"method": "low_force", "force": 3, "speed": 4},
    "draw": {"holder": 2, "force": 10, "speed": 5},)";
  const Material m = parse_material(base + R"( "tools": {"1": "ratchet", "2": "pen"},
    "hpgl": {"force_unit": "levels", "cut_force": 5, "score_force": 2, "draw_force": 1, "velocity_cm_s": 10,
             "blade_offset_mm": 0.25}})",
                                    "m.json");
  EXPECT_EQ(m.holder_tools[0], HolderTool::RatchetBlade);
  EXPECT_EQ(m.holder_tools[1], HolderTool::Pen);
  EXPECT_EQ(m.hpgl_force_unit, HpglForceUnit::Levels);
  EXPECT_EQ(m.hpgl_cut_force_g, 5);
  EXPECT_THROW(parse_material(base + R"( "tools": {"1": "laser"}, "hpgl": {}})", "m.json"), InputError);
  EXPECT_THROW(parse_material(base + R"( "hpgl": {"force_unit": "newtons"}})", "m.json"), InputError);
  // Levels go out as FS levels.
  PlanOptions po;
  po.overcut_mm = 0;
  EXPECT_THAT(encode_hpgl(plan_paths(cut_job_from_layout(test::two_pieces(), 0, m), po)).bytes, HasSubstr("FS5;"));
}

// --- Older models: the references' sequence --------------------------------------------------

TEST(EncodeGpglLegacy, Cameo2FollowsGraphtecPy) {
  // Graphtec.py setup() for a model before the Cameo 3: FW media, !speed, FXforce, FC18,
  // FY1, FN0 TB50,0, FE0,0; plot(): \0,0 Z L0 FE0,0 FF0,0,0, strokes, home H. No TG, no J.
  const EncodedJob e = encode_gpgl(square(blade(HolderTool::AutoBlade, 5, 10, 3)), model("cameo2"));
  EXPECT_EQ(without_strokes(e).setup_and_tool,
            "FW300\x03"
            "!5\x03"
            "FX10\x03"
            "FC18\x03"
            "FY1\x03"
            "FN0\x03"
            "TB50,0\x03"
            "FE0,0\x03"
            "\\0,0\x03"
            "Z6096,6096\x03"
            "L0\x03"
            "FE0,0\x03"
            "FF0,0,0\x03");
  EXPECT_EQ(without_strokes(e).end, "H\x03");
  EXPECT_EQ(e.spans.front().tool_commands,
            "!5\x03"
            "FX10\x03"
            "FC18\x03");
  // The fake, playing a Cameo 2, takes it all.
  FakeSilhouette fake(fake_options_for(model("cameo2")));
  fake.receive(e.bytes);
  EXPECT_TRUE(fake.rejected().empty()) << fake.rejected().front();
  EXPECT_EQ(fake.decoded().strokes.size(), 1u);
  EXPECT_TRUE(fake.decoded().ended);
}

// --- Cameo 4 / 5 ----------------------------------------------------------------------------

TEST(EncodeGpglCameo4, AddsTjAndTheSecondForceAsGraphtecPy) {
  // Graphtec.py setup(), PRODUCT_LINE_CAMEO4: J, FX, TJ0, !, FC0,1,n, FE, FF start/end, FX
  // again, TJ3, FC18,1,n, then TF.
  const std::string expected =
      "TG1\x03"
      "FN0\x03"
      "TB50,0\x03"
      "\\0,0\x03"
      "Z6096,6096\x03"
      "J1\x03"
      "FX10,1\x03"
      "TJ0\x03"
      "!5,1\x03"
      "FC0,1,1\x03"
      "FE0,1\x03"
      "FF1,0,1\x03"
      "FF1,1,1\x03"
      "FX10,1\x03"
      "TJ3\x03"
      "FC18,1,1\x03"
      "TF1,1\x03";
  for (const char* key : {"cameo4", "cameo5", "cameo5plus", "cameo4plus", "cameo4pro", "cameopromk2"}) {
    GpglOptions o;
    o.mat = 1;
    const EncodedJob e = encode_gpgl(square(blade(HolderTool::AutoBlade, 5, 10, 1)), model(key), o);
    EXPECT_EQ(without_strokes(e).setup_and_tool, expected) << key;
    EXPECT_EQ(without_strokes(e).end,
              "L0\x03"
              "\\0,0\x03"
              "M0,0\x03"
              "J0\x03"
              "FN0\x03"
              "TB50,0\x03")
        << key;
  }
  // A pen: no knife offset either time, corners FF0,0.
  ToolSetting pen;
  pen.kind = ToolKind::Pen;
  pen.tool = HolderTool::Pen;
  pen.holder = 2;
  EXPECT_THAT(encode_gpgl(square(pen), model("cameo4")).bytes, HasSubstr("J2\x03"
                                                                         "FX14,2\x03"
                                                                         "TJ0\x03"
                                                                         "!5,2\x03"
                                                                         "FC0,1,2\x03"
                                                                         "FE0,2\x03"
                                                                         "FF0,0,2\x03"
                                                                         "FX14,2\x03"
                                                                         "TJ3\x03"
                                                                         "FC0,1,2\x03"
                                                                         "M"));
}

TEST(EncodeGpglCameo4, PlusAndProMatsAndWidths) {
  const ToolSetting t = blade(HolderTool::AutoBlade, 5, 10, 1);
  EXPECT_TRUE(encode_gpgl(square(t), model("cameo4plus")).bytes.starts_with("TG8\x03"));  // 15 x 15 in
  EXPECT_TRUE(encode_gpgl(square(t), model("cameo5plus")).bytes.starts_with("TG8\x03"));
  EXPECT_TRUE(encode_gpgl(square(t), model("cameo4pro")).bytes.starts_with("TG9\x03"));  // 24 x 24 in
  EXPECT_TRUE(encode_gpgl(square(t), model("cameo4")).bytes.starts_with("TG1\x03"));
  // Widths of the references: Cameo 4 Pro 600 mm, 4 Plus 372 mm, Cameo 5 330.2 mm.
  auto fits = [&](const std::string& key, double x) {
    CutJob job;
    job.width_mm = 610;
    job.height_mm = 300;
    CutPath p;
    p.points = {{10, 10}, {x, 10}};
    p.tool = t;
    job.paths = {p};
    try {
      encode_gpgl(plan_paths(job), model(key));
      return true;
    } catch (const InputError&) {
      return false;
    }
  };
  EXPECT_TRUE(fits("cameo4pro", 600));
  EXPECT_FALSE(fits("cameo4pro", 601));
  EXPECT_TRUE(fits("cameo4plus", 372));
  EXPECT_FALSE(fits("cameo4plus", 373));
  EXPECT_TRUE(fits("cameo5", 330));
  EXPECT_FALSE(fits("cameo5", 331));
}

TEST(EncodeGpglCameo4, CameoProMk2IsKnown) {
  const SilhouetteModel* m = find_silhouette_model(0x0b4d, 0x1146);
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->key, "cameopromk2");
  EXPECT_EQ(m->dialect, GpglDialect::Cameo4);
  EXPECT_FALSE(m->confirmed);  // no capture or reference driver we read lists it
}

TEST(EncodeGpglCameo4, Portrait3HasOneHolderAndNoJ) {
  // Studio's Portrait 3 log: `FX15 !10 FC0 FE0,0 FF1,0,0 FF1,1,0 FX15 FC18 TF2,1`.
  const EncodedJob e = encode_gpgl(square(blade(HolderTool::AutoBlade, 10, 15, 2), 203, 304.8), model("portrait3"));
  EXPECT_EQ(without_strokes(e).setup_and_tool,
            "TG3\x03"
            "FN0\x03"
            "TB50,0\x03"
            "\\0,0\x03"
            "Z6096,4060\x03"
            "FX15\x03"
            "!10\x03"
            "FC0\x03"
            "FE0,0\x03"
            "FF1,0,0\x03"
            "FF1,1,0\x03"
            "FX15\x03"
            "FC18\x03"
            "TF2,1\x03");
  FakeSilhouette fake(fake_options_for(model("portrait3")));
  fake.receive(e.bytes);
  EXPECT_TRUE(fake.rejected().empty());
}

// --- The fake refuses what a real one would ----------------------------------------------------

TEST(FakeSilhouette, RefusesWhatARealMachineWouldNot) {
  FakeSilhouetteOptions portrait = fake_options_for(model("portrait3"));
  FakeSilhouette fake(portrait);
  fake.receive(
      "D10,10,20,20\x03"
      "J2\x03"
      "!31\x03"
      "FX34\x03"
      "TB72\x03"
      "FB\x03"
      "TF3,2\x03"
      "QQ\x03"
      "M10,10\x03");
  EXPECT_EQ(fake.rejected(),
            (std::vector<std::string>{"D10,10,20,20", "J2", "!31", "FX34", "TB72", "FB", "TF3,2", "QQ"}));
  EXPECT_THAT(fake.rejection_reasons()[0], HasSubstr("more than 1 coordinate pair"));
  EXPECT_EQ(fake.job_bytes(), "M10,10\x03");
  FakeSilhouetteOptions ratchet;  // a Cameo 3 with a ratchet blade in holder 1
  ratchet.autoblade_in_holder1 = false;
  FakeSilhouette r(ratchet);
  r.receive(
      "TF3,1\x03"
      "J2\x03"
      "D10,10\x03");
  EXPECT_EQ(r.rejected(), (std::vector<std::string>{"TF3,1"}));
  EXPECT_THAT(r.rejection_reasons()[0], HasSubstr("without an AutoBlade"));
}

TEST(FakeSilhouette, TakesEveryJobFoldkitSendsItsModel) {
  const Material m = test::material("copy-paper-80gsm");  // blade only: fits one-holder machines too
  for (const SilhouetteModel& sm : silhouette_models()) {
    const EncodedJob e = encode_gpgl(plan_paths(cut_job_from_layout(test::two_pieces(), 0, m)), sm);
    FakeSilhouette fake(fake_options_for(sm));
    fake.receive(e.bytes);
    EXPECT_TRUE(fake.rejected().empty()) << sm.key << ": " << fake.rejected().front();
    EXPECT_TRUE(fake.decoded().ended) << sm.key;
  }
}

// --- Long busy waits, stale replies ----------------------------------------------------------

EncodedJob several_chunks() {
  const auto layout = read_layout_file(test::data("layout/hexagon-grid.layout.json"));
  return encode_gpgl(plan_paths(cut_job_from_layout(layout, 0, test::material("card-160gsm"))), model("cameo3"));
}

TEST(SendJobBusy, KeepsWaitingWhileMovingUpToTheLimit) {
  SendOptions o;
  o.poll_interval = std::chrono::milliseconds(1);
  o.ready_timeout = std::chrono::milliseconds(5000);
  MockTransportOptions mo;
  mo.device.busy_polls = 200;  // moving for a long while, but answering
  MockTransport t(mo);
  const EncodedJob job = several_chunks();
  const SendResult r = send_job(t, job, o);
  EXPECT_EQ(t.device().job_bytes(), job.bytes);
  EXPECT_GE(r.status_polls, 200);
  // Never ready: stops at the limit, naming it and the option.
  mo.device.busy_polls = 1000000;
  o.ready_timeout = std::chrono::milliseconds(50);
  MockTransport stuck(mo);
  try {
    send_job(stuck, job, o);
    FAIL();
  } catch (const SendError& e) {
    EXPECT_THAT(e.what(), HasSubstr("stayed busy (moving) for 0.1 s"));
    EXPECT_THAT(e.what(), HasSubstr("raise the busy timeout"));
  }
  EXPECT_EQ(SendOptions{}.ready_timeout, std::chrono::minutes(30));  // much longer than the old 120 s
}

TEST(SendJobBusy, DrainsStaleRepliesBeforeEachPoll) {
  SendOptions o;
  o.poll_interval = std::chrono::milliseconds(0);
  MockTransportOptions mo;
  mo.device.status_script = "01111";     // ready for the job, then moving before chunk 2
  mo.device.stale_ready_after_poll = 2;  // a stray "0" waits in the pipe while it is moving
  const EncodedJob job = several_chunks();
  {
    MockTransport t(mo);
    const SendResult r = send_job(t, job, o);
    EXPECT_EQ(t.device().job_bytes(), job.bytes);
    EXPECT_EQ(t.device().job_bytes_while_moving(), 0u);
    EXPECT_EQ(r.stale_replies_dropped, 1);
  }
  {  // Without draining, the stray "0" is taken for ready and a chunk goes to a moving machine.
    o.drain_stale_replies = false;
    MockTransport t(mo);
    send_job(t, job, o);
    EXPECT_GT(t.device().job_bytes_while_moving(), 0u);
  }
}

}  // namespace
}  // namespace foldkit::plotter
