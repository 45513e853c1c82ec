#pragma once
// Subcommands of the `cuefusion` executable register themselves with CUEFUSION_COMMAND, so a
// new subcommand is one new file.

#include <string>
#include <string_view>
#include <vector>

namespace cuefusion::app {

/// One subcommand: its name, one-line summary and entry point (argv after the name).
struct CommandRegistration {
  using Run = int (*)(const std::vector<std::string>& args);
  CommandRegistration(std::string_view name, std::string_view summary, Run run);
  std::string_view name;
  std::string_view summary;
  Run run;
  const CommandRegistration* next;
};

/// Every registered subcommand, sorted by name.
std::vector<const CommandRegistration*> allCommands();

}  // namespace cuefusion::app

#define CUEFUSION_COMMAND(id, name, summary, function)                                             \
  namespace {                                                                                      \
  [[maybe_unused]] const ::cuefusion::app::CommandRegistration cuefusionCommand##id{name, summary, \
                                                                                    function};     \
  }
