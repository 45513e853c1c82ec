#include "Apps/Common/RateInterval.h"

#include <algorithm>
#include <cmath>

namespace cuefusion::app {

RateInterval wilsonInterval(long events, long trials, double z) {
  if (trials <= 0 || events < 0 || events > trials || !(z > 0.0)) return {};
  const double n = static_cast<double>(trials);
  const double p = static_cast<double>(events) / n;
  const double z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z / (1.0 + z2 / n) * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

}  // namespace cuefusion::app
