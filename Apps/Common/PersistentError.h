// How much of a measurement's error persists within a trial (a bias the trial keeps) and how much
// scatters from frame to frame. A filter that takes the frames as independent averages the
// scatter away but converges on the trial's own bias, so the bias is the floor of any
// estimate built from those measurements alone (experiment h2).
#pragma once

#include <cstddef>
#include <vector>

namespace cuefusion::app {

/// Split of signed errors grouped by trial into the part that persists and the part that scatters.
struct PersistentError {
  double between_rms = 0.0;    ///< rms over trials of a trial's mean error, weighted by frames
  double mean_abs_bias = 0.0;  ///< mean over frames of |the frame's trial mean error|
  double within_rms = 0.0;     ///< rms of error - its trial's mean, over every frame
  std::size_t groups = 0;      ///< trials with at least one error
  std::size_t samples = 0;     ///< errors
};

/// Splits `errors_by_trial` (signed errors, one vector per trial; empty trials are skipped).
/// Every frame weighs the same, as in a mean over all frames. Nothing given: all zero.
PersistentError splitPersistentError(const std::vector<std::vector<double>>& errors_by_trial);

}  // namespace cuefusion::app
