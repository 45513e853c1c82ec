// cuefusion check-config: validates every scenario's configuration (or one).
#include <iostream>
#include <nlohmann/json.hpp>

#include "Apps/Common/Arguments.h"
#include "Apps/Common/Command.h"
#include "Apps/Common/ConfigCheck.h"

namespace cuefusion::app {
namespace {

int runCheckConfig(const std::vector<std::string>& argv) {
  Arguments args("check-config",
                 "Validate configuration: modules.yaml, the provider graph, every parameter file\n"
                 "and scenario file. Exits 0 only when every checked scenario is valid.");
  args.standard().option("scenario", "NAME", "check only this scenario");
  if (!args.parse(argv)) return 0;
  const std::filesystem::path root = args.get("config");
  if (!std::filesystem::is_directory(root / "Default"))
    throw UsageError("check-config: '" + root.string() + "' is not a config root (no Default/)");
  std::vector<std::string> scenarios;
  if (args.has("scenario")) {
    scenarios.push_back(args.get("scenario"));
  } else {
    scenarios = listScenarios(root);
  }
  bool all_ok = true;
  nlohmann::json report = nlohmann::json::array();
  for (const auto& name : scenarios) {
    const ScenarioCheck check = checkScenario(root, name);
    all_ok = all_ok && check.ok;
    report.push_back({{"scenario", name},
                      {"ok", check.ok},
                      {"error", check.error},
                      {"modules", check.order},
                      {"warnings", check.warnings}});
    if (args.has("json")) continue;
    for (const auto& warning : check.warnings) std::cout << "warning " << warning << "\n";
    if (check.ok) {
      std::cout << "ok      " << name << " (" << check.order.size() << " modules)\n";
    } else {
      std::cout << "FAILED  " << name << ": " << check.error << "\n";
    }
  }
  if (args.has("json")) {
    std::cout << nlohmann::json{{"ok", all_ok}, {"scenarios", report}}.dump(2) << "\n";
  } else {
    std::cout << (all_ok ? "all " : "not all ") << scenarios.size() << " scenario(s) valid\n";
  }
  return all_ok ? 0 : 1;
}

}  // namespace
}  // namespace cuefusion::app

CUEFUSION_COMMAND(CheckConfig, "check-config", "validate the configuration of every scenario",
                  cuefusion::app::runCheckConfig)
