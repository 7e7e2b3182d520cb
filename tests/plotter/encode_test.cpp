#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "foldkit/error.hpp"
#include "foldkit/plotter/decode_gpgl.hpp"
#include "foldkit/plotter/encode_gpgl.hpp"
#include "foldkit/plotter/encode_hpgl.hpp"
#include "test_helpers.hpp"

namespace foldkit::plotter {
namespace {

using ::testing::HasSubstr;

const SilhouetteModel& cameo3() { return *find_silhouette_model("cameo3"); }

CutJob square_job(double x0, double y0, double side, double page = 100) {
  CutJob job;
  job.width_mm = job.height_mm = page;
  job.material = "test";
  CutPath sq;
  sq.closed = true;
  sq.points = {{x0, y0}, {x0 + side, y0}, {x0 + side, y0 + side}, {x0, y0 + side}};
  sq.tool.depth = 3;
  job.paths = {sq};
  return job;
}

// Byte-exact against a job written out by hand from the protocol notes and Studio's Cameo 3
// capture (TF after FC18, one pair per D), not by the encoder.
TEST(EncodeGpgl, TenMillimetreSquareByHand) {
  const EncodedJob e = encode_gpgl(plan_paths(square_job(10, 10, 10)), cameo3());
  const std::string expected =
      "TG1\x03"
      "FN0\x03"
      "TB50,0\x03"
      "\\0,0\x03"
      "Z2000,2000\x03"
      "J1\x03"
      "!5,1\x03"
      "FX14,1\x03"
      "FE0,1\x03"
      "FF1,0,1\x03"
      "FF1,1,1\x03"
      "FC0,1,1\x03"
      "FC18,1,1\x03"
      "TF3,1\x03"
      "M200,200\x03"
      "D200,400\x03"
      "D400,400\x03"
      "D400,200\x03"
      "D200,200\x03"
      "D200,210\x03"
      "L0\x03"
      "\\0,0\x03"
      "M0,0\x03"
      "J0\x03"
      "FN0\x03"
      "TB50,0\x03";
  EXPECT_EQ(e.bytes, expected);
  ASSERT_EQ(e.spans.size(), 1u);
  EXPECT_EQ(e.bytes.substr(e.spans[0].begin, 9), "M200,200\x03");
  EXPECT_EQ(e.bytes[e.spans[0].end - 1], '\x03');
}

TEST(EncodeGpgl, LegacyModelsUseTheOldDialect) {
  const EncodedJob e = encode_gpgl(plan_paths(square_job(10, 10, 10)), *find_silhouette_model("cameo2"));
  EXPECT_EQ(e.bytes.find("J1"), std::string::npos);
  EXPECT_EQ(e.bytes.find("TG"), std::string::npos);
  EXPECT_THAT(e.bytes, HasSubstr("FW300\x03"
                                 "!5\x03"
                                 "FX14\x03"
                                 "FC18\x03"
                                 "FY1\x03"));
  EXPECT_THAT(e.bytes, HasSubstr("L0\x03"
                                 "FE0,0\x03"
                                 "FF0,0,0\x03"
                                 "M200,200\x03"));
  EXPECT_TRUE(e.bytes.ends_with("H\x03"));
}

TEST(EncodeGpgl, FeedPastEndsWithSO0) {
  GpglOptions o;
  o.end = JobEnd::FeedPast;
  const EncodedJob e = encode_gpgl(plan_paths(square_job(10, 10, 10)), cameo3(), o);
  EXPECT_TRUE(e.bytes.ends_with("M2000,0\x03SO0\x03"));
}

TEST(EncodeGpgl, OutOfBoundsIsAnErrorBeforeAnyByte) {
  // 205 mm is on an A4 sheet but beyond a Portrait's 8-inch carriage.
  CutJob job = square_job(195, 10, 10, 210);
  job.height_mm = 297;
  EXPECT_NO_THROW(encode_gpgl(plan_paths(job), cameo3()));
  try {
    encode_gpgl(plan_paths(job), *find_silhouette_model("portrait2"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("page 1 path 0 (cut)"));
    EXPECT_THAT(e.what(), HasSubstr("outside the cut area"));
  }
  // Beyond the sheet itself.
  CutJob off = square_job(95, 10, 10, 100);
  EXPECT_THROW(encode_gpgl(plan_paths(off), cameo3()), InputError);
  EXPECT_THROW(encode_hpgl(plan_paths(off)), InputError);
}

TEST(EncodeGpgl, ChecksToolsAgainstTheModel) {
  const auto layout = test::two_pieces();
  const PlannedJob plan = plan_paths(cut_job_from_layout(layout, 0, test::material("card-160gsm")));
  try {  // card-160gsm scores with a tool in holder 2; a Portrait 3 has one holder
    encode_gpgl(plan, *find_silhouette_model("portrait3"));
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_THAT(e.what(), HasSubstr("holder 2"));
  }
  CutJob fast = square_job(10, 10, 10);
  fast.paths[0].tool.speed = 20;
  EXPECT_THROW(encode_gpgl(plan_paths(fast), cameo3()), UsageError);
  EXPECT_NO_THROW(encode_gpgl(plan_paths(fast), *find_silhouette_model("cameo4")));
}

// Golden files: written by the encoder once, read and checked by hand (docs/plotters.md shows
// one annotated), then frozen. FOLDKIT_UPDATE_GOLDEN=1 rewrites them after an intended change.
void expect_golden(const std::string& bytes, const std::string& name) {
  const std::string path = test::data("plotter/" + name);
  if (std::getenv("FOLDKIT_UPDATE_GOLDEN")) write_file_atomic(path, bytes);
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  EXPECT_EQ(bytes, read_file(path)) << "differs from " << path;
}

TEST(EncodeGpgl, GoldenTwoPiecesPage1) {
  const PlannedJob plan = plan_paths(cut_job_from_layout(test::two_pieces(), 0, test::material("card-160gsm")));
  expect_golden(encode_gpgl(plan, cameo3()).bytes, "two-pieces-p1.cameo3.card-160gsm.gpgl");
}

TEST(EncodeGpgl, GoldenTwoPiecesPage2WithRegistrationMarks) {
  const PlannedJob plan = plan_paths(cut_job_from_layout(test::two_pieces(), 1, test::material("card-160gsm")));
  const EncodedJob e = encode_gpgl(plan, cameo3());
  EXPECT_THAT(e.bytes,
              HasSubstr("TB50,0\x03TB99\x03TB52,2\x03TB51,400\x03TB53,10\x03TB55,1\x03TB123,4600,3600,200,100\x03"));
  // Relative to the top-left mark at (15, 20) mm: the crease's end (50, 80) -> (35, 60) mm.
  EXPECT_THAT(e.bytes, HasSubstr("M1200,700\x03"
                                 "D1200,1500\x03"));
  expect_golden(e.bytes, "two-pieces-p2.cameo3.card-160gsm.gpgl");
}

TEST(EncodeHpgl, GoldenTwoPiecesPage1) {
  const Material m = test::material("card-220gsm");
  PlanOptions po;
  po.blade_offset_mm = m.hpgl_blade_offset_mm;
  const PlannedJob plan = plan_paths(cut_job_from_layout(test::two_pieces(), 0, m), po);
  const EncodedJob e = encode_hpgl(plan);
  EXPECT_TRUE(e.bytes.starts_with("IN;SP1;VS6;FS170;PU"));
  EXPECT_TRUE(e.bytes.ends_with("PU0,0;IN;"));
  expect_golden(e.bytes, "two-pieces-p1.card-220gsm.hpgl");
}

TEST(EncodeHpgl, SquareByHand) {
  CutJob job = square_job(10, 10, 10);
  job.paths[0].tool.hpgl_force_g = 80;
  job.paths[0].tool.hpgl_velocity_cm_s = 12.5;
  PlanOptions po;
  po.overcut_mm = 0;
  // y flips against the 100 mm sheet; 40 units per mm.
  EXPECT_EQ(encode_hpgl(plan_paths(job, po)).bytes,
            "IN;SP1;VS12.5;FS80;PU400,3600;PD800,3600,800,3200,400,3200,400,3600;PU0,0;IN;");
  HpglOptions o;
  o.units_per_mm = 1021 / 25.4;
  o.flip_y = false;
  EXPECT_EQ(encode_hpgl(plan_paths(job, po), o).bytes,
            "IN;SP1;VS12.5;FS80;PU402,402;PD804,402,804,804,402,804,402,402;PU0,0;IN;");
}

// Lay out, encode, decode: the plotter gets back every layout path with the right tool.
TEST(DecodeGpgl, RoundTripMatchesTheLayout) {
  const auto layout = test::two_pieces();
  const Material m = test::material("card-160gsm");
  CutJobOptions co;
  co.draw = true;
  PlanOptions po;
  po.overcut_mm = 0;
  const CutJob job = cut_job_from_layout(layout, 0, m, co);
  const DecodedGpgl d = decode_gpgl(encode_gpgl(plan_paths(job, po), cameo3()).bytes);
  EXPECT_EQ(d.mat, 1);
  EXPECT_DOUBLE_EQ(d.area_bottom_mm, 297);
  EXPECT_DOUBLE_EQ(d.area_right_mm, 210);
  EXPECT_TRUE(d.ended);
  EXPECT_FALSE(d.registration_search);
  ASSERT_EQ(d.strokes.size(), layout.pages[0].paths.size());
  for (const LayoutPath& lp : layout.pages[0].paths) {
    // Find the stroke that visits the same points (in some rotation or direction).
    bool found = false;
    for (const DecodedStroke& s : d.strokes) {
      if (s.points.size() != lp.points.size() + (lp.closed ? 1 : 0)) continue;
      bool all = true;
      for (const Vec2& p : lp.points) {
        bool hit = false;
        for (const Vec2& q : s.points) hit = hit || norm(p - q) < 0.05;
        all = all && hit;
      }
      if (!all) continue;
      found = true;
      const int want_holder = lp.op == PathOp::Cut ? 1 : 2;
      EXPECT_EQ(s.holder, want_holder);
      EXPECT_EQ(s.blade, lp.op == PathOp::Cut);
      EXPECT_EQ(s.force, lp.op == PathOp::Cut ? m.cut_force : lp.op == PathOp::Score ? m.score_force : m.pen_force);
    }
    EXPECT_TRUE(found) << to_string(lp.op) << " path starting at " << lp.points[0].x << "," << lp.points[0].y;
  }
}

TEST(DecodeGpgl, RejectsMalformedBytes) {
  EXPECT_THROW(decode_gpgl("M10,10\x03"
                           "D5\x03"),
               InputError);
  EXPECT_THROW(decode_gpgl("M1x,10\x03"), InputError);
  EXPECT_THROW(decode_gpgl("M10,10\x03"
                           "D20,20"),
               InputError);
}

}  // namespace
}  // namespace foldkit::plotter
