#include "foldkit/learn/hypothesis_fitness.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "foldkit/error.hpp"

namespace foldkit {

double hypothesis_fitness(const FitnessFeatures& x, const HypothesisParams& p) {
  double s = 0;
  for (int k = 0; k < kNumFitnessFeatures; ++k) {
    const double d = x[k] - std::clamp(p.target[k], 0.0, 1.0);
    s += 2.0 - d * d;
  }
  return s;
}

std::string params_to_json(const HypothesisParams& p, const std::string& extras_json) {
  nlohmann::json j = nlohmann::json::parse(extras_json.empty() ? "{}" : extras_json);
  if (!j.is_object()) j = nlohmann::json::object();
  j["form"] = "target";
  j["fitness"] = "f' = 1 + sum_k (2 - (x_k - p_k)^2) for valid nets";
  nlohmann::json names = nlohmann::json::array(), t = nlohmann::json::array();
  for (int k = 0; k < kNumFitnessFeatures; ++k) {
    names.push_back(fitness_feature_name(k));
    t.push_back(p.target[k]);
  }
  j["features"] = names;
  j["target"] = t;
  return j.dump(2) + "\n";
}

HypothesisParams params_from_json(const std::string& text, const std::string& where) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    throw InputError(where, std::string("not JSON: ") + e.what());
  }
  if (!j.is_object() || !j.contains("target") || !j["target"].is_array() || j["target"].size() != kNumFitnessFeatures)
    throw InputError(where, "expected an object with \"target\": an array of 4 numbers");
  if (j.contains("form") && j["form"] != "target") throw InputError(where, "unknown fitness form");
  HypothesisParams p;
  for (int k = 0; k < kNumFitnessFeatures; ++k) {
    if (!j["target"][k].is_number()) throw InputError(where, "target values must be numbers");
    p.target[k] = j["target"][k].get<double>();
  }
  return p;
}

}  // namespace foldkit
