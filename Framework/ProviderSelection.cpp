#include "Framework/ProviderSelection.h"

#include <filesystem>

#include "Framework/Error.h"
#include "Framework/Parameters.h"

namespace cuefusion {

namespace {
void setChoice(std::map<std::string, ProviderChoice>& inFile, const std::string& representation,
               ProviderChoice choice) {
  if (auto it = inFile.find(representation); it != inFile.end()) {
    throw ScheduleError(choice.file + ":" + std::to_string(choice.line) +
                        ": two providers for representation '" + representation + "': '" +
                        it->second.provider + "' (line " + std::to_string(it->second.line) +
                        ") and '" + choice.provider + "'");
  }
  inFile.emplace(representation, std::move(choice));
}
}  // namespace

void mergeProviderFile(const std::string& file, ProviderSelection& selection) {
  const YAML::Node root = loadYamlFile(file);
  if (!root || root.IsNull()) return;
  if (!root.IsMap()) throw ConfigError(file, root.Mark().line + 1, "", "expected a mapping");
  std::map<std::string, ProviderChoice> inFile;
  for (const auto& entry : root) {
    const auto key = entry.first.as<std::string>();
    const int line = entry.first.Mark().line + 1;
    if (key == "boundary") {
      if (!entry.second.IsSequence())
        throw ConfigError(file, line, key, "expected a list of representation names");
      for (const auto& rep : entry.second)
        setChoice(inFile, rep.as<std::string>(), {"boundary", file, rep.Mark().line + 1});
    } else if (key == "providers") {
      if (!entry.second.IsMap())
        throw ConfigError(file, line, key, "expected a mapping representation: provider");
      for (const auto& p : entry.second) {
        if (!p.second.IsScalar())
          throw ConfigError(file, p.second.Mark().line + 1, p.first.as<std::string>(),
                            "expected a module name, 'default' or 'off'");
        setChoice(inFile, p.first.as<std::string>(),
                  {p.second.as<std::string>(), file, p.first.Mark().line + 1});
      }
    } else {
      throw ConfigError(file, line, key, "unknown key (valid keys: boundary, providers)");
    }
  }
  for (auto& [rep, choice] : inFile) selection.choices[rep] = std::move(choice);
}

ProviderSelection loadProviderSelection(const ConfigPaths& paths) {
  ProviderSelection selection;
  if (!paths.scenario.empty() && !std::filesystem::is_directory(paths.scenarioDir()))
    throw ConfigError(paths.scenarioDir().string(), 0, "", "no such scenario");
  const auto dirs = paths.searchPath();
  for (auto it = dirs.rbegin(); it != dirs.rend(); ++it) {
    const auto& dir = *it;
    const auto file = dir / "modules.yaml";
    if (std::filesystem::exists(file)) mergeProviderFile(file.string(), selection);
  }
  return selection;
}

}  // namespace cuefusion
