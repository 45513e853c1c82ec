#include "Apps/Common/ConfigCheck.h"

#include <algorithm>
#include <cctype>

#include "Framework/Cognition.h"
#include "Framework/ModuleRegistry.h"
#include "Framework/Parameters.h"

namespace cuefusion::app {

namespace {
// NOLINTNEXTLINE(cppcoreguidelines-avoid-non-const-global-variables)
const ScenarioValidator* validatorListHead = nullptr;

/// Files in a config directory that are not module parameter files.
bool isModuleParameterFile(const std::filesystem::path& file) {
  const auto name = file.filename().string();
  // Module files are named after their module (UpperCamelCase); others are lower case.
  return file.extension() == ".yaml" && std::isupper(static_cast<unsigned char>(name[0])) != 0;
}

void checkParameterFiles(const ConfigPaths& paths) {
  for (const auto& dir : paths.searchPath()) {
    if (!std::filesystem::is_directory(dir)) continue;
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(dir))
      if (entry.is_regular_file() && isModuleParameterFile(entry.path())) files.push_back(entry);
    std::sort(files.begin(), files.end());
    for (const auto& file : files) {
      const auto module = ModuleRegistry::create(file.stem().string());
      if (!module)
        throw ConfigError(file.string(), 0, "",
                          "no module called '" + file.stem().string() +
                              "' (parameter files are named after their module)");
      module->loadParameters(loadYamlFile(file.string()), file.string());
    }
  }
}
}  // namespace

ScenarioValidator::ScenarioValidator(const char* name_, Check check_)
    : name(name_), check(check_), next(validatorListHead) {
  validatorListHead = this;
}

std::vector<std::string> listScenarios(const std::filesystem::path& root) {
  std::vector<std::string> names;
  const auto dir = root / "Scenarios";
  if (!std::filesystem::is_directory(dir)) return names;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.is_directory()) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

ScenarioCheck checkScenario(const std::filesystem::path& root, const std::string& scenario) {
  ScenarioCheck result{scenario, false, "", {}};
  try {
    const ConfigPaths paths{root, scenario, ""};
    checkParameterFiles(paths);
    for (const auto* v = validatorListHead; v != nullptr; v = v->next) v->check(paths);
    const Cognition cognition(paths);
    result.order = cognition.order();
    result.ok = true;
  } catch (const Error& e) {
    result.error = e.what();
  } catch (const std::exception& e) {
    result.error = std::string("unexpected error: ") + e.what();
  }
  return result;
}

}  // namespace cuefusion::app
