#pragma once
// The learned error models of the three processing schemes (US, VC, VM), and their file
// Config/Learned/error_models.yaml.

#include <array>
#include <map>
#include <optional>
#include <string>

#include "Modules/Modeling/ErrorModels/PolynomialErrorModel.h"
#include "Representations/Modeling/TrackedObstacles.h"

namespace cuefusion {

/// The processing schemes of paper §3.3.
enum class Scheme { us = 0, vc = 1, vm = 2 };

/// Short lower-case name of a scheme ("us", "vc", "vm").
const char* schemeName(Scheme scheme);
/// The TrackedObstacle::schemes bit of a scheme.
unsigned schemeBit(Scheme scheme);
/// All schemes in a fixed order.
constexpr std::array<Scheme, 3> all_schemes{Scheme::us, Scheme::vc, Scheme::vm};

/// One scheme's error models: distance always, bearing only where the scheme measures one.
struct SchemeErrorModel {
  PolynomialErrorModel distance;
  std::optional<PolynomialErrorModel> bearing;  ///< none for US (left/right/both only)
};

/// Error models of every scheme, with where they came from.
struct SchemeErrorModels {
  std::array<SchemeErrorModel, 3> schemes;
  std::map<std::string, std::string> provenance;  ///< e.g. scenario, seed, sources

  SchemeErrorModel& operator[](Scheme s) { return schemes[static_cast<std::size_t>(s)]; }
  const SchemeErrorModel& operator[](Scheme s) const {
    return schemes[static_cast<std::size_t>(s)];
  }
  /// Defaults from the paper's Table 5 (constant models), used until a file is learned.
  static SchemeErrorModels paperDefaults();
};

/// Reads error models; every problem is a ConfigError naming the file, line and key.
SchemeErrorModels loadErrorModels(const std::string& path);
/// The YAML text of error models (deterministic: same models, same bytes).
std::string errorModelsYaml(const SchemeErrorModels& models);
/// Writes error models to path (throws Error when the file cannot be written).
void saveErrorModels(const std::string& path, const SchemeErrorModels& models);

}  // namespace cuefusion
