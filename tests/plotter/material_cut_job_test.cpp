#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "foldkit/error.hpp"
#include "foldkit/plotter/cut_job.hpp"
#include "test_helpers.hpp"

namespace foldkit::plotter {
namespace {

using ::testing::HasSubstr;

TEST(Material, LoadsTheThreePresets) {
  EXPECT_EQ(list_materials(test::templates()),
            (std::vector<std::string>{"card-160gsm", "card-220gsm", "copy-paper-80gsm"}));
  const Material c160 = test::material("card-160gsm");
  EXPECT_EQ(c160.score_method, ScoreMethod::Tool);
  EXPECT_EQ(c160.score_holder, 2);
  const Material c220 = test::material("card-220gsm");
  EXPECT_EQ(c220.score_method, ScoreMethod::Perforate);
  EXPECT_EQ(c220.cut_passes, 2);
  EXPECT_GT(c220.cut_force, c160.cut_force);
  const Material paper = test::material("copy-paper-80gsm");
  EXPECT_EQ(paper.score_method, ScoreMethod::LowForce);
  EXPECT_LT(paper.score_force, paper.cut_force);
}

TEST(Material, UnknownNameListsTheKnownOnes) {
  try {
    test::material("vellum");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("card-220gsm"));
  }
  EXPECT_THROW(test::material("../x"), UsageError);
}

TEST(Material, RejectsBadFiles) {
  EXPECT_THROW(parse_material("{}", "m.json"), InputError);
  const std::string good = read_file(test::templates() + "/materials/card-160gsm.json");
  std::string bad = good;
  bad.replace(bad.find("\"tool\""), 6, "\"laser\"");
  EXPECT_THROW(parse_material(bad, "m.json"), InputError);
  bad = good;
  bad.replace(bad.find("\"force\": 14"), 11, "\"force\": 99");
  try {
    parse_material(bad, "m.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cut.force = 99"));
  }
}

TEST(Material, FindsTemplatesFolder) {
  EXPECT_EQ(find_templates_dir(test::templates()), test::templates());
  EXPECT_THROW(find_templates_dir("/nonexistent/templates"), UsageError);
  // Default search reaches the source tree's templates.
  EXPECT_NO_THROW(load_material(find_templates_dir(""), "card-160gsm"));
}

TEST(CutJob, AssignsToolsFromTheMaterial) {
  const auto layout = test::two_pieces();
  const Material m = test::material("card-160gsm");
  const CutJob job = cut_job_from_layout(layout, 0, m);
  EXPECT_EQ(job.material, "card-160gsm");
  ASSERT_EQ(job.paths.size(), 6u);  // draw paths are left out by default
  for (const CutPath& p : job.paths) {
    if (p.op == PathOp::Cut) {
      EXPECT_EQ(p.tool.kind, ToolKind::Blade);
      EXPECT_EQ(p.tool.holder, 1);
      EXPECT_EQ(p.tool.force, m.cut_force);
      EXPECT_EQ(p.tool.depth, m.blade_depth);
    } else {
      EXPECT_EQ(p.op, PathOp::Score);
      EXPECT_EQ(p.tool.kind, ToolKind::ScoringTool);
      EXPECT_EQ(p.tool.holder, 2);
      EXPECT_EQ(p.tool.force, m.score_force);
    }
  }
  CutJobOptions with_draw;
  with_draw.draw = true;
  const CutJob drawn = cut_job_from_layout(layout, 0, m, with_draw);
  ASSERT_EQ(drawn.paths.size(), 7u);
  EXPECT_EQ(drawn.paths[5].tool.kind, ToolKind::Pen);
  EXPECT_EQ(drawn.paths[5].source_path, 5);
  EXPECT_THROW(cut_job_from_layout(layout, 2, m), UsageError);
  CutJobOptions no_flat;
  no_flat.flat_creases = false;
  const CutJob sharp = cut_job_from_layout(layout, 0, m, no_flat);
  ASSERT_EQ(sharp.paths.size(), 5u);  // crease 6 is marked flat
  for (const CutPath& p : sharp.paths) EXPECT_NE(p.source_path, 6);
}

TEST(CutJob, LowForceScoresWithTheBlade) {
  const Material m = test::material("copy-paper-80gsm");
  const CutJob job = cut_job_from_layout(test::two_pieces(), 0, m);
  const CutPath& score = job.paths[3];
  ASSERT_EQ(score.op, PathOp::Score);
  EXPECT_EQ(score.tool.kind, ToolKind::Blade);
  EXPECT_EQ(score.tool.holder, 1);
  EXPECT_EQ(score.tool.force, m.score_force);
}

TEST(CutJob, PerforationSplitsCreasesIntoDashes) {
  const Material m = test::material("card-220gsm");  // 2 mm dash, 1 mm gap
  const CutJob job = cut_job_from_layout(test::two_pieces(), 0, m);
  // Crease 3 runs 60 mm along y = 50: dashes start at 0, 3, 6, ... 57 -> 20 dashes.
  std::vector<const CutPath*> dashes;
  for (const CutPath& p : job.paths)
    if (p.source_path == 3) dashes.push_back(&p);
  ASSERT_EQ(dashes.size(), 20u);
  for (std::size_t i = 0; i < dashes.size(); ++i) {
    ASSERT_EQ(dashes[i]->points.size(), 2u);
    EXPECT_NEAR(dashes[i]->points[0].x, 40 + 3.0 * static_cast<double>(i), 1e-9);
    EXPECT_NEAR(dashes[i]->points[1].x - dashes[i]->points[0].x, 2.0, 1e-9);
    EXPECT_EQ(dashes[i]->tool.force, m.cut_force);
    EXPECT_EQ(dashes[i]->passes, 1);
  }
}

}  // namespace
}  // namespace foldkit::plotter
