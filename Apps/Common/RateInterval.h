// Confidence interval of a rate estimated from trials (collisions in N trials): how far a
// collision rate of a few per cent can move by chance, so that a table of 100 trials is read
// for what it can tell.
#pragma once

namespace cuefusion::app {

/// A two-sided confidence interval [low, high] of a binomial proportion.
struct RateInterval {
  double low = 0.0;
  double high = 1.0;
};

/// Wilson score interval of `events` in `trials` at `z` standard normal deviations (1.96: 95 %).
/// Unlike mean +- z std it stays inside [0, 1] and is not empty at 0 or N events; no trials:
/// [0, 1].
RateInterval wilsonInterval(long events, long trials, double z = 1.96);

}  // namespace cuefusion::app
