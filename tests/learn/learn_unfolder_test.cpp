#include "foldkit/learn/learn_unfolder.hpp"

#include <gtest/gtest.h>

#include <chrono>

#include "foldkit/error.hpp"

#include "foldkit/fold/certify_path.hpp"
#include "foldkit/learn/foldability_score.hpp"
#include "foldkit/learn/measure_appt.hpp"
#include "learn_test_models.hpp"

namespace foldkit {
namespace {

LearnOptions tiny(std::uint64_t seed) {
  LearnOptions o;
  o.unfolders = 4;
  o.iterations = 3;
  o.genetic.population = 30;
  o.genetic.generations = 15;
  o.seed = seed;
  o.threads = 2;
  return o;
}

TEST(FoldabilityScore, FreeScoresOneCollidingLess) {
  const TriangleMesh m = testing_models::shared_model("classic/star.off");
  const MeshTopology topo = build_topology(m);
  GeneticOptions g;
  g.population = 60;
  g.generations = 60;
  g.stop_when_valid = true;
  g.threads = 2;
  int colliding = 0;
  for (std::uint64_t s = 1; s <= 3; ++s) {
    g.seed = s;
    const GeneticResult r = genetic_unfold(m, topo, g);
    ASSERT_TRUE(r.valid);
    const FoldabilityScore sc = score_foldability(r.net, FoldPath::Linear);
    // The star has no linearly foldable net (Hao, Kim & Lien 2018).
    EXPECT_EQ(sc.verdict.status, PathVerdict::Status::Collides);
    EXPECT_GT(sc.score, 0.0);
    EXPECT_LE(sc.score, 0.25);
    EXPECT_NEAR(sc.score, 0.5 / (1 + sc.verdict.colliding_pairs), 1e-12);
    ++colliding;
  }
  EXPECT_EQ(colliding, 3);
}

TEST(LearnUnfolder, FindsLinearlyFoldableCubeNetInNineOfTenSeeds) {
  const TriangleMesh m = testing_models::shared_model("classic/cube.off");
  int found = 0;
  for (std::uint64_t s = 1; s <= 10; ++s) {
    const LearnResult r = learn_unfolder(m, tiny(s));
    if (r.full.status != LearnStage::Status::Foldable) continue;
    ++found;
    // Independent re-check of the claimed verdict.
    EXPECT_EQ(certify_path(r.full.best_net, FoldPath::Linear).verdict.status, PathVerdict::Status::Free);
    EXPECT_EQ(r.full.best_score, 1.0);
  }
  EXPECT_GE(found, 9);
}

TEST(LearnUnfolder, StarHasNoLinearlyFoldableNet) {
  const TriangleMesh m = testing_models::shared_model("classic/star.off");
  LearnOptions o = tiny(5);
  o.iterations = 2;
  const LearnResult r = learn_unfolder(m, o);
  EXPECT_EQ(r.full.status, LearnStage::Status::BudgetExhausted);
  EXPECT_EQ(r.full.history.size(), 2u);
  EXPECT_EQ(r.full.evaluator_calls, 8);
  ASSERT_GE(r.full.best_score, 0.0);
  EXPECT_LT(r.full.best_score, 1.0);
  EXPECT_EQ(r.full.best_net.verdicts.at("linear").status, PathVerdict::Status::Collides);
}

TEST(LearnUnfolder, DeterministicForSeedAndThreadCount) {
  const TriangleMesh m = testing_models::shared_model("classic/star.off");
  LearnOptions o = tiny(11);
  o.iterations = 2;
  o.threads = 1;
  const LearnResult a = learn_unfolder(m, o);
  o.threads = 2;
  const LearnResult b = learn_unfolder(m, o);
  EXPECT_EQ(a.full.best_net.parent, b.full.best_net.parent);
  EXPECT_EQ(a.full.best_params.target, b.full.best_params.target);
  EXPECT_EQ(a.full.mean_params.target, b.full.mean_params.target);
  EXPECT_EQ(a.full.best_score, b.full.best_score);
}

TEST(LearnUnfolder, TransferLearnsOnTheSimplifiedMeshFirst) {
  const TriangleMesh m = testing_models::shared_model("paper/bunny-128.off");
  LearnOptions o = tiny(2);
  o.iterations = 1;
  o.genetic.population = 20;
  o.genetic.generations = 5;
  o.transfer_from_faces = 64;
  const LearnResult r = learn_unfolder(m, o);
  ASSERT_TRUE(r.transfer.has_value());
  EXPECT_LE(r.transfer->faces, 64);
  EXPECT_GE(r.transfer->faces, 48);
  EXPECT_EQ(r.full.faces, 128);
  EXPECT_EQ(r.transfer->history.size(), 1u);
  EXPECT_EQ(r.full.history.size(), 1u);
  EXPECT_EQ(r.full.best_net.num_faces(), 128);
  EXPECT_THROW(learn_unfolder(m,
                              [] {
                                LearnOptions x;
                                x.transfer_from_faces = 500;
                                return x;
                              }()),
               UsageError);
}

TEST(LearnUnfolder, TimeLimitIsHonoured) {
  const TriangleMesh m = testing_models::shared_model("paper/bunny-128.off");
  LearnOptions o = tiny(3);
  o.iterations = 50;
  o.genetic.population = 200;
  o.genetic.generations = 300;
  o.stop.seconds = 1.0;
  const auto t0 = std::chrono::steady_clock::now();
  const LearnResult r = learn_unfolder(m, o);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(s, 5.0);
  EXPECT_NE(r.full.status, LearnStage::Status::Foldable);
}

TEST(MeasureAppt, CountsPlansAndRatio) {
  const TriangleMesh m = testing_models::shared_model("classic/octahedron.off");
  ApptOptions o;
  o.nets = 2;
  o.plans = 2;
  o.genetic.population = 30;
  o.genetic.generations = 10;
  o.genetic.threads = 1;
  o.plan.stop.seconds = 5;
  const ApptResult r = measure_appt(m, o);
  EXPECT_EQ(r.dof, 7);
  EXPECT_EQ(r.arbitrary.nets + r.arbitrary.unfold_failures, 2);
  EXPECT_EQ(r.arbitrary.plans, 2 * r.arbitrary.nets);
  EXPECT_EQ(r.optimised.plans, 2 * r.optimised.nets);
  EXPECT_GT(r.arbitrary.appt_s, 0.0);
  if (r.optimised.appt_s > 0) {
    EXPECT_NEAR(r.speedup, r.arbitrary.appt_s / r.optimised.appt_s, 1e-12);
  }
}

}  // namespace
}  // namespace foldkit
