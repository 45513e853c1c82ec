#pragma once
#include <cstdint>
#include <string>

namespace cuefusion {

/// Wall time one module spent in its updates per cycle (measured by the framework).
struct ModuleTiming {
  std::string module;
  std::int64_t cycles = 0;
  double total_ms = 0.0;
  double max_ms = 0.0;
  [[nodiscard]] double meanMs() const {
    return cycles > 0 ? total_ms / static_cast<double>(cycles) : 0.0;
  }
};

}  // namespace cuefusion
