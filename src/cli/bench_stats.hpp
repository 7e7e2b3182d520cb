// Figures the bench tables print.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace foldkit::cli {

// The p-quantile (0..1) of `v` with linear interpolation between ranks; 0 for no values.
inline double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double idx = p * static_cast<double>(v.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(idx);
  const std::size_t hi = std::min(v.size() - 1, lo + 1);
  return v[lo] + (idx - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

}  // namespace foldkit::cli
