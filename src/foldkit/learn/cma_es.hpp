// A compact CMA-ES (Hansen, "The CMA Evolution Strategy: A Tutorial", 2016: (μ/μ_w, λ) with
// rank-one and rank-μ covariance updates and cumulative step-size adaptation) in ask/tell form,
// which is the shape the learning loop needs: ask for λ parameter vectors, run one enhanced
// unfolder per vector, tell the costs. Written on Eigen rather than taken from pagmo because
// pagmo's cmaes only evolves a whole population through its own problem interface (no
// ask/tell), and its prebuilt library breaks with native Eigen alignment flags.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

namespace foldkit {

struct CmaEsOptions {
  int lambda = 0;      // population size; 0 = 4 + floor(3 ln n)
  double sigma = 0.3;  // initial step size
  std::uint64_t seed = 1;
};

class CmaEs {
 public:
  CmaEs(const std::vector<double>& mean, const CmaEsOptions& options);
  ~CmaEs();
  CmaEs(CmaEs&&) noexcept;
  CmaEs& operator=(CmaEs&&) noexcept;

  // λ new candidates drawn from N(mean, σ² C).
  std::vector<std::vector<double>> ask();
  // Costs (lower is better) of the candidates of the last ask(), in the same order.
  void tell(const std::vector<std::vector<double>>& candidates, const std::vector<double>& costs);

  const std::vector<double>& mean() const;
  double sigma() const;
  int lambda() const;
  int generation() const;
  // Best candidate told so far and its cost.
  const std::vector<double>& best() const;
  double best_cost() const;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace foldkit
