#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace cuefusion {

/// Where one robot's configuration comes from: Robots/<robot> -> Scenarios/<scenario> ->
/// Default, first hit wins; learned artifacts live in Learned/.
struct ConfigPaths {
  std::filesystem::path root;  ///< the Config/ directory
  std::string scenario;        ///< empty: none
  std::string robot;           ///< empty: none

  /// The directories searched, most specific first.
  [[nodiscard]] std::vector<std::filesystem::path> searchPath() const;
  /// The first file called `name` along the search path.
  [[nodiscard]] std::optional<std::filesystem::path> find(const std::string& name) const;
  /// A learned artifact (Learned/<name>).
  [[nodiscard]] std::filesystem::path learned(const std::string& name) const {
    return root / "Learned" / name;
  }
  [[nodiscard]] std::filesystem::path scenarioDir() const { return root / "Scenarios" / scenario; }
};

/// The repository's Config/ directory, found from the executable's location (or the source
/// tree it was built from), independent of the working directory.
std::filesystem::path defaultConfigRoot();

}  // namespace cuefusion
