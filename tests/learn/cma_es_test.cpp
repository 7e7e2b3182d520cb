#include "foldkit/learn/cma_es.hpp"

#include <gtest/gtest.h>

#include "foldkit/learn/hypothesis_fitness.hpp"

namespace foldkit {
namespace {

double rosenbrock(const std::vector<double>& x) {
  double s = 0;
  for (size_t i = 0; i + 1 < x.size(); ++i) s += 100 * std::pow(x[i + 1] - x[i] * x[i], 2) + std::pow(1 - x[i], 2);
  return s;
}

TEST(CmaEs, MinimisesRosenbrock4D) {
  CmaEsOptions o;
  o.sigma = 0.5;
  o.seed = 3;
  CmaEs es({0, 0, 0, 0}, o);
  for (int g = 0; g < 1500 && es.best_cost() > 1e-10; ++g) {
    const auto c = es.ask();
    std::vector<double> f;
    for (const auto& x : c) f.push_back(rosenbrock(x));
    es.tell(c, f);
  }
  EXPECT_LT(es.best_cost(), 1e-8);
  for (double v : es.best()) EXPECT_NEAR(v, 1.0, 1e-3);
}

TEST(CmaEs, SameSeedSameSamples) {
  CmaEsOptions o;
  o.lambda = 10;
  o.seed = 9;
  CmaEs a({0.5, 0.5}, o), b({0.5, 0.5}, o);
  EXPECT_EQ(a.ask(), b.ask());
  o.seed = 10;
  CmaEs c({0.5, 0.5}, o);
  EXPECT_NE(a.ask(), c.ask());
  EXPECT_EQ(a.lambda(), 10);
}

TEST(CmaEs, RejectsWrongTell) {
  CmaEs es({0.0}, {});
  auto c = es.ask();
  c.pop_back();
  EXPECT_ANY_THROW(es.tell(c, std::vector<double>(c.size(), 0.0)));
}

TEST(HypothesisFitness, TargetFormAndBounds) {
  HypothesisParams p;
  p.target = {0.2, 0.4, 0.6, 0.8};
  EXPECT_DOUBLE_EQ(hypothesis_fitness({0.2, 0.4, 0.6, 0.8}, p), 8.0);
  EXPECT_DOUBLE_EQ(hypothesis_fitness({0.2, 0.4, 0.6, 0.3}, p), 8.0 - 0.25);
  // Targets are clamped to [0, 1]; every term stays in [1, 2], so f̂ ≥ 4.
  p.target = {-3, 5, 0, 1};
  EXPECT_DOUBLE_EQ(hypothesis_fitness({1, 0, 1, 0}, p), 4.0);
}

TEST(HypothesisFitness, ParamsJsonRoundTrip) {
  HypothesisParams p;
  p.target = {0.1, 0.2, 0.3, 0.4};
  const HypothesisParams q = params_from_json(params_to_json(p, R"({"model": "x"})"), "mem");
  EXPECT_EQ(p.target, q.target);
  EXPECT_ANY_THROW(params_from_json("{}", "mem"));
  EXPECT_ANY_THROW(params_from_json("nope", "mem"));
  EXPECT_ANY_THROW(params_from_json(R"({"target": [1, 2]})", "mem"));
}

}  // namespace
}  // namespace foldkit
