#pragma once
#include <cstdint>

namespace cuefusion::features {

/// The two classes a feature is assigned to (paper section 4.2).
enum class FeatureLabel : std::uint8_t { background = 0, obstacle = 1 };

}  // namespace cuefusion::features
