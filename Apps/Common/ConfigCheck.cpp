#include "Apps/Common/ConfigCheck.h"

#include <yaml-cpp/yaml.h>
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

/// The module parameter files of a config directory, sorted (none if it does not exist).
std::vector<std::filesystem::path> moduleParameterFiles(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  if (!std::filesystem::is_directory(dir)) return files;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.is_regular_file() && isModuleParameterFile(entry.path())) files.push_back(entry);
  std::sort(files.begin(), files.end());
  return files;
}

void checkParameterFiles(const ConfigPaths& paths) {
  for (const auto& dir : paths.searchPath()) {
    for (const auto& file : moduleParameterFiles(dir)) {
      const auto module = ModuleRegistry::create(file.stem().string());
      if (!module)
        throw ConfigError(file.string(), 0, "",
                          "no module called '" + file.stem().string() +
                              "' (parameter files are named after their module)");
      module->loadParameters(loadYamlFile(file.string()), file.string());
    }
  }
}

/// Leaf keys (dotted paths) whose values differ between the code-default-based parameters `a`
/// and the Default-based ones `b`, each as a warning text.
void differingKeys(const YAML::Node& a, const YAML::Node& b, const std::string& prefix,
                   std::vector<std::string>& out) {
  if (a.IsMap() && b.IsMap()) {
    for (const auto& entry : a) {
      const auto key = entry.first.as<std::string>();
      differingKeys(entry.second, b[key], prefix.empty() ? key : prefix + "." + key, out);
    }
    return;
  }
  if (YAML::Dump(a) != YAML::Dump(b))
    out.push_back("'" + prefix + "' is left out: the code default " + YAML::Dump(a) +
                  " applies, not Default " + YAML::Dump(b));
}

/// A module file found before Default's replaces it whole (docs/architecture.md): the keys it
/// leaves out take the code defaults. Warns where those differ from Default's values.
void warnOfShadowedDefaults(const ConfigPaths& paths, std::vector<std::string>& warnings) {
  for (const auto& default_file : moduleParameterFiles(paths.root / "Default")) {
    const auto found = paths.find(default_file.filename().string());
    if (!found || *found == default_file) continue;
    const std::string name = default_file.stem().string();
    const auto effective = ModuleRegistry::create(name);
    const auto layered = ModuleRegistry::create(name);
    if (!effective || !layered) continue;
    effective->loadParameters(loadYamlFile(found->string()), found->string());
    layered->loadParameters(loadYamlFile(default_file.string()), default_file.string());
    layered->loadParameters(loadYamlFile(found->string()), found->string());
    std::vector<std::string> keys;
    differingKeys(YAML::Load(effective->parametersYaml()), YAML::Load(layered->parametersYaml()),
                  "", keys);
    for (const auto& key : keys) warnings.push_back(found->string() + ": " + key);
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
  ScenarioCheck result{scenario, false, "", {}, {}};
  try {
    const ConfigPaths paths{root, scenario, ""};
    checkParameterFiles(paths);
    warnOfShadowedDefaults(paths, result.warnings);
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
