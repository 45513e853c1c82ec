// The `cuefusion` command line: dispatches to self-registered subcommands. A subcommand may
// have two words ("learn vision", "experiment h2"); the longest registered match wins.
#include <iostream>

#include "Apps/Common/Arguments.h"
#include "Apps/Common/Command.h"

namespace {

void printCommands(std::ostream& out, const std::string& prefix) {
  out << "usage: cuefusion " << (prefix.empty() ? "COMMAND" : prefix + " WHAT")
      << " [options]   (add --help to any command for details)\n\ncommands:\n";
  for (const auto* c : cuefusion::app::allCommands()) {
    const std::string name(c->name);
    if (!prefix.empty() && name.rfind(prefix + " ", 0) != 0) continue;
    std::string padded = name;
    if (padded.size() < 24) padded.resize(24, ' ');
    out << "  " << padded << " " << c->summary << "\n";
  }
}

const cuefusion::app::CommandRegistration* findCommand(const std::string& name) {
  for (const auto* c : cuefusion::app::allCommands())
    if (c->name == name) return c;
  return nullptr;
}

bool isGroup(const std::string& word) {
  for (const auto* c : cuefusion::app::allCommands())
    if (std::string(c->name).rfind(word + " ", 0) == 0) return true;
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> all(argv + 1, argv + argc);
  if (all.empty()) {
    printCommands(std::cerr, "");
    return 2;
  }
  if (all[0] == "--help" || all[0] == "-h" || all[0] == "help") {
    printCommands(std::cout, "");
    return 0;
  }
  const cuefusion::app::CommandRegistration* command = nullptr;
  std::size_t used = 1;
  if (all.size() >= 2) {
    command = findCommand(all[0] + " " + all[1]);
    used = 2;
  }
  if (command == nullptr) {
    command = findCommand(all[0]);
    used = 1;
  }
  if (command == nullptr) {
    if (isGroup(all[0])) {
      const bool help = all.size() >= 2 && (all[1] == "--help" || all[1] == "-h");
      if (!help && all.size() >= 2)
        std::cerr << "cuefusion: unknown " << all[0] << " '" << all[1] << "'\n";
      printCommands(help ? std::cout : std::cerr, all[0]);
      return help ? 0 : 2;
    }
    std::cerr << "cuefusion: unknown command '" << all[0] << "' (cuefusion --help lists them)\n";
    return 2;
  }
  const std::vector<std::string> args(all.begin() + static_cast<std::ptrdiff_t>(used), all.end());
  try {
    return command->run(args);
  } catch (const cuefusion::app::UsageError& e) {
    std::cerr << "cuefusion: " << e.what() << "\n";
    return 2;
  } catch (const cuefusion::Error& e) {
    std::cerr << "cuefusion " << command->name << ": " << e.what() << "\n";
    return 1;
  }
}
