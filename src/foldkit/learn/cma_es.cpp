#include "foldkit/learn/cma_es.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

#include "foldkit/error.hpp"

namespace foldkit {

struct CmaEs::State {
  int n = 0, lambda = 0, mu = 0, gen = 0;
  Eigen::VectorXd w, mean, pc, ps, D;
  Eigen::MatrixXd C, B;
  double sigma = 0.3, mueff = 0, cc = 0, cs = 0, c1 = 0, cmu = 0, damps = 0, chin = 0;
  int eigen_gen = 0;
  std::mt19937_64 rng;
  std::vector<double> mean_out, best;
  double best_cost = std::numeric_limits<double>::infinity();

  void decompose() {
    C = C.triangularView<Eigen::Upper>();
    C = C.selfadjointView<Eigen::Upper>();
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(C);
    B = es.eigenvectors();
    D = es.eigenvalues().cwiseMax(1e-20).cwiseSqrt();
    eigen_gen = gen;
  }
};

CmaEs::CmaEs(const std::vector<double>& mean, const CmaEsOptions& o) : s_(std::make_unique<State>()) {
  State& s = *s_;
  s.n = static_cast<int>(mean.size());
  if (s.n < 1) throw UsageError("CMA-ES: empty parameter vector");
  if (!(o.sigma > 0)) throw UsageError("CMA-ES: sigma must be positive");
  const double n = s.n;
  s.lambda = o.lambda > 0 ? o.lambda : 4 + static_cast<int>(std::floor(3 * std::log(n)));
  s.lambda = std::max(2, s.lambda);
  s.mu = s.lambda / 2;
  s.w.resize(s.mu);
  for (int i = 0; i < s.mu; ++i) s.w[i] = std::log(s.lambda / 2.0 + 0.5) - std::log(i + 1.0);
  s.w /= s.w.sum();
  s.mueff = 1.0 / s.w.squaredNorm();
  s.cc = (4 + s.mueff / n) / (n + 4 + 2 * s.mueff / n);
  s.cs = (s.mueff + 2) / (n + s.mueff + 5);
  s.c1 = 2 / ((n + 1.3) * (n + 1.3) + s.mueff);
  s.cmu = std::min(1 - s.c1, 2 * (s.mueff - 2 + 1 / s.mueff) / ((n + 2) * (n + 2) + s.mueff));
  s.damps = 1 + 2 * std::max(0.0, std::sqrt((s.mueff - 1) / (n + 1)) - 1) + s.cs;
  s.chin = std::sqrt(n) * (1 - 1 / (4 * n) + 1 / (21 * n * n));
  s.mean = Eigen::Map<const Eigen::VectorXd>(mean.data(), s.n);
  s.pc = Eigen::VectorXd::Zero(s.n);
  s.ps = Eigen::VectorXd::Zero(s.n);
  s.C = Eigen::MatrixXd::Identity(s.n, s.n);
  s.B = Eigen::MatrixXd::Identity(s.n, s.n);
  s.D = Eigen::VectorXd::Ones(s.n);
  s.sigma = o.sigma;
  s.rng.seed(o.seed);
  s.mean_out = mean;
}

CmaEs::~CmaEs() = default;
CmaEs::CmaEs(CmaEs&&) noexcept = default;
CmaEs& CmaEs::operator=(CmaEs&&) noexcept = default;

std::vector<std::vector<double>> CmaEs::ask() {
  State& s = *s_;
  std::normal_distribution<double> g(0, 1);
  std::vector<std::vector<double>> out(s.lambda, std::vector<double>(s.n));
  for (auto& x : out) {
    Eigen::VectorXd z(s.n);
    for (int i = 0; i < s.n; ++i) z[i] = g(s.rng);
    const Eigen::VectorXd y = s.mean + s.sigma * (s.B * (s.D.asDiagonal() * z));
    for (int i = 0; i < s.n; ++i) x[i] = y[i];
  }
  return out;
}

void CmaEs::tell(const std::vector<std::vector<double>>& cand, const std::vector<double>& costs) {
  State& s = *s_;
  if (static_cast<int>(cand.size()) != s.lambda || costs.size() != cand.size())
    throw UsageError("CMA-ES: tell() needs lambda candidates and costs");
  std::vector<int> idx(s.lambda);
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return costs[a] < costs[b]; });
  if (costs[idx[0]] < s.best_cost) s.best_cost = costs[idx[0]], s.best = cand[idx[0]];
  const double n = s.n;
  ++s.gen;
  const Eigen::VectorXd old = s.mean;
  Eigen::MatrixXd Y(s.n, s.mu);  // (x_i - old mean) / sigma of the mu best
  for (int i = 0; i < s.mu; ++i)
    Y.col(i) = (Eigen::Map<const Eigen::VectorXd>(cand[idx[i]].data(), s.n) - old) / s.sigma;
  const Eigen::VectorXd yw = Y * s.w;
  s.mean = old + s.sigma * yw;
  // C^{-1/2} yw = B D^{-1} B^T yw
  const Eigen::VectorXd cinv_yw = s.B * (s.D.cwiseInverse().asDiagonal() * (s.B.transpose() * yw));
  s.ps = (1 - s.cs) * s.ps + std::sqrt(s.cs * (2 - s.cs) * s.mueff) * cinv_yw;
  const double hsig_lhs = s.ps.norm() / std::sqrt(1 - std::pow(1 - s.cs, 2 * s.gen)) / s.chin;
  const bool hsig = hsig_lhs < 1.4 + 2 / (n + 1);
  s.pc = (1 - s.cc) * s.pc + (hsig ? std::sqrt(s.cc * (2 - s.cc) * s.mueff) : 0.0) * yw;
  const double dh = hsig ? 0.0 : s.cc * (2 - s.cc);
  s.C = (1 - s.c1 - s.cmu) * s.C + s.c1 * (s.pc * s.pc.transpose() + dh * s.C) +
        s.cmu * Y * s.w.asDiagonal() * Y.transpose();
  s.sigma *= std::exp((s.cs / s.damps) * (s.ps.norm() / s.chin - 1));
  s.sigma = std::min(s.sigma, 1e3);
  s.decompose();
  s.mean_out.assign(s.mean.data(), s.mean.data() + s.n);
}

const std::vector<double>& CmaEs::mean() const { return s_->mean_out; }
double CmaEs::sigma() const { return s_->sigma; }
int CmaEs::lambda() const { return s_->lambda; }
int CmaEs::generation() const { return s_->gen; }
const std::vector<double>& CmaEs::best() const { return s_->best; }
double CmaEs::best_cost() const { return s_->best_cost; }

}  // namespace foldkit
