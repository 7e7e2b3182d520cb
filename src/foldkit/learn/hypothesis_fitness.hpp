// The hypothesis fitness f̂ of the enhanced genetic unfolder (Hao, Kim & Lien 2018, eq. 4):
// f' = f (eq. 1, ≤ 0) while a net overlaps, β + f̂(x) once it is valid. We use the target-value
// form of the lab's later code: f̂(x) = Σ_k (2 − (x_k − p_k)²), with the four fitness features
// x_k ∈ [0, 1] (net_features.hpp) and learned targets p_k ∈ [0, 1]. Each term lies in [1, 2], so
// f̂ ≥ 4 > 0 and β = 1 keeps every valid net above every invalid one.
#pragma once

#include <string>

#include "foldkit/learn/net_features.hpp"

namespace foldkit {

struct HypothesisParams {
  FitnessFeatures target{0.5, 0.5, 0.5, 0.5};  // p_k, clamped to [0, 1] when used
};

constexpr double kValidNetBias = 1.0;  // β

double hypothesis_fitness(const FitnessFeatures& x, const HypothesisParams& p);

// The params file (`learn --params-out`, `--init`): {"form": "target", "features": [...],
// "target": [...], ...}. Reading throws InputError naming `where`.
std::string params_to_json(const HypothesisParams& p, const std::string& extras_json = "{}");
HypothesisParams params_from_json(const std::string& text, const std::string& where);

}  // namespace foldkit
