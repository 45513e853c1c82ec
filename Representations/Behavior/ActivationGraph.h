#pragma once
#include <string>
#include <vector>

#include "Framework/Representation.h"

namespace cuefusion {

/// One option that was active this cycle, with its state.
struct ActiveOption {
  std::string option;
  std::string state;
  int depth = 0;               ///< 0 for the root, callers before callees
  double option_time_s = 0.0;  ///< since the option became active
  double state_time_s = 0.0;   ///< since its current state was entered
};

/// Which options and states were active this cycle, in call order (for logs and tools).
struct ActivationGraph {
  std::vector<ActiveOption> options;
};

CUEFUSION_REPRESENTATION(ActivationGraph);

}  // namespace cuefusion
