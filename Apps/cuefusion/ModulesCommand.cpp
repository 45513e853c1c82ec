// cuefusion modules: lists the registered modules and their declared interfaces.
#include <iostream>
#include <nlohmann/json.hpp>

#include "Apps/Common/Arguments.h"
#include "Apps/Common/Command.h"
#include "Framework/ModuleRegistry.h"

namespace cuefusion::app {
namespace {

int runModules(const std::vector<std::string>& argv) {
  Arguments args("modules", "List registered modules with what each requires, uses and provides.");
  args.standard().flag("parameters", "also print each module's default parameters");
  if (!args.parse(argv)) return 0;
  nlohmann::json report = nlohmann::json::array();
  for (const auto* r : ModuleRegistry::all()) {
    auto m = ModuleRegistry::create(r->name);
    std::vector<std::string> requires_, uses, provides;
    for (const auto& i : m->inputs())
      (i.previous_cycle ? uses : requires_).emplace_back(i.type->name);
    for (const auto& o : m->outputs()) provides.emplace_back(o.type->name);
    const std::string parameters = m->parametersYaml();
    report.push_back({{"name", r->name},
                      {"area", r->area},
                      {"requires", requires_},
                      {"uses", uses},
                      {"provides", provides},
                      {"parameters", parameters}});
    if (args.has("json")) continue;
    auto join = [](const std::vector<std::string>& v) {
      std::string s;
      for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
      return s.empty() ? std::string("-") : s;
    };
    std::cout << r->name << "  [" << r->area << "]\n"
              << "  requires: " << join(requires_) << "\n"
              << "  uses:     " << join(uses) << "\n"
              << "  provides: " << join(provides) << "\n";
    if (args.has("parameters") && parameters != "{}") {
      std::cout << "  parameters:\n";
      std::string line;
      for (char c : parameters + "\n") {
        if (c == '\n') {
          std::cout << "    " << line << "\n";
          line.clear();
        } else {
          line += c;
        }
      }
    }
  }
  if (args.has("json")) std::cout << report.dump(2) << "\n";
  return 0;
}

}  // namespace
}  // namespace cuefusion::app

CUEFUSION_COMMAND(Modules, "modules", "list registered modules and their interfaces",
                  cuefusion::app::runModules)
