#include "Framework/ConfigPaths.h"

#include <system_error>

namespace cuefusion {

std::vector<std::filesystem::path> ConfigPaths::searchPath() const {
  std::vector<std::filesystem::path> dirs;
  if (!robot.empty()) dirs.push_back(root / "Robots" / robot);
  if (!scenario.empty()) dirs.push_back(root / "Scenarios" / scenario);
  dirs.push_back(root / "Default");
  return dirs;
}

std::optional<std::filesystem::path> ConfigPaths::find(const std::string& name) const {
  for (const auto& dir : searchPath()) {
    auto candidate = dir / name;
    if (std::filesystem::exists(candidate)) return candidate;
  }
  return std::nullopt;
}

std::filesystem::path defaultConfigRoot() {
  std::error_code ec;
  // build/<preset>/bin/cuefusion -> <repo>/Config
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    for (auto dir = exe.parent_path(); !dir.empty() && dir != dir.root_path();
         dir = dir.parent_path()) {
      if (std::filesystem::is_directory(dir / "Config" / "Default")) return dir / "Config";
    }
  }
  return std::filesystem::path(CUEFUSION_SOURCE_DIR) / "Config";
}

}  // namespace cuefusion
