#pragma once
// A throw-away configuration tree for tests: write files, get ConfigPaths, removed at the end.

#include <unistd.h>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>

#include "Framework/ConfigPaths.h"

namespace cuefusion::test {

/// A temporary Config/ root with Default/, Scenarios/ and Robots/ below it.
class TempConfig {
 public:
  TempConfig() {
    static std::atomic<int> counter{0};  // unique names within one test process
    root_ = std::filesystem::temp_directory_path() /
            ("cuefusion-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(root_);
    std::filesystem::create_directories(root_ / "Default");
  }
  ~TempConfig() {
    std::error_code ec;
    std::filesystem::remove_all(root_, ec);
  }
  TempConfig(const TempConfig&) = delete;
  TempConfig& operator=(const TempConfig&) = delete;

  /// Writes root/relative with the given text, creating directories.
  std::filesystem::path write(const std::string& relative, const std::string& text) const {
    const auto path = root_ / relative;
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path) << text;
    return path;
  }
  [[nodiscard]] const std::filesystem::path& root() const { return root_; }
  [[nodiscard]] ConfigPaths paths(const std::string& scenario = "",
                                  const std::string& robot = "") const {
    return {root_, scenario, robot};
  }

 private:
  std::filesystem::path root_;
};

}  // namespace cuefusion::test
