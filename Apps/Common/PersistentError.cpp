#include "Apps/Common/PersistentError.h"

#include <cmath>
#include <numeric>

namespace cuefusion::app {

PersistentError splitPersistentError(const std::vector<std::vector<double>>& errors_by_trial) {
  PersistentError split;
  double between_sq = 0.0;
  double abs_bias = 0.0;
  double within_sq = 0.0;
  for (const auto& errors : errors_by_trial) {
    if (errors.empty()) continue;
    const auto n = static_cast<double>(errors.size());
    const double bias = std::accumulate(errors.begin(), errors.end(), 0.0) / n;
    between_sq += n * bias * bias;
    abs_bias += n * std::abs(bias);
    for (const double e : errors) within_sq += (e - bias) * (e - bias);
    ++split.groups;
    split.samples += errors.size();
  }
  if (split.samples == 0) return split;
  const auto total = static_cast<double>(split.samples);
  split.between_rms = std::sqrt(between_sq / total);
  split.mean_abs_bias = abs_bias / total;
  split.within_rms = std::sqrt(within_sq / total);
  return split;
}

}  // namespace cuefusion::app
