#include "foldkit/layout/planned_fold_steps.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <nlohmann/json.hpp>

namespace foldkit {

std::vector<int> planned_fold_steps(const Net& net) {
  const nlohmann::json extras = nlohmann::json::parse(net.extras_json.empty() ? "{}" : net.extras_json, nullptr, false);
  if (!extras.is_object() || !extras.contains("plan")) return {};
  const nlohmann::json& plan = extras["plan"];
  if (!plan.is_object() || plan.value("status", "") != "planned") return {};
  const auto faces_it = plan.find("hinge_faces"), frames_it = plan.find("keyframes");
  if (faces_it == plan.end() || frames_it == plan.end() || !faces_it->is_array() || !frames_it->is_array()) return {};
  std::vector<int> hinge_faces;
  std::vector<std::vector<double>> frames;
  for (const auto& f : *faces_it) {
    if (!f.is_number_integer()) return {};
    hinge_faces.push_back(f.get<int>());
  }
  for (const auto& k : *frames_it) {
    if (!k.is_array() || k.size() != hinge_faces.size()) return {};
    std::vector<double> v;
    for (const auto& a : k) {
      if (!a.is_number()) return {};
      v.push_back(a.get<double>());
    }
    frames.push_back(std::move(v));
  }
  if (frames.size() < 2) return {};
  std::vector<std::pair<int, int>> key;  // (segment of largest turn, plan index)
  for (int h = 0; h < static_cast<int>(hinge_faces.size()); ++h) {
    int best = 0;
    double most = -1;
    for (std::size_t k = 1; k < frames.size(); ++k) {
      const double turn = std::abs(frames[k][h] - frames[k - 1][h]);
      if (turn > most + 1e-12) most = turn, best = static_cast<int>(k);
    }
    key.push_back({best, h});
  }
  std::sort(key.begin(), key.end());
  std::vector<int> step(net.num_faces(), 0);
  for (int i = 0; i < static_cast<int>(key.size()); ++i) {
    const int f = hinge_faces[key[i].second];
    if (f >= 0 && f < net.num_faces()) step[f] = i + 1;
  }
  return step;
}

}  // namespace foldkit
