// The `cuefusion` command line: dispatches to self-registered subcommands.
#include <iostream>

#include "Apps/Common/Arguments.h"
#include "Apps/Common/Command.h"

namespace {
void printCommands(std::ostream& out) {
  out << "usage: cuefusion COMMAND [options]   (cuefusion COMMAND --help for details)\n\n"
         "commands:\n";
  for (const auto* c : cuefusion::app::allCommands()) {
    std::string name(c->name);
    name.resize(16, ' ');
    out << "  " << name << c->summary << "\n";
  }
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    printCommands(std::cerr);
    return 2;
  }
  const std::string command = argv[1];
  if (command == "--help" || command == "-h" || command == "help") {
    printCommands(std::cout);
    return 0;
  }
  const std::vector<std::string> args(argv + 2, argv + argc);
  for (const auto* c : cuefusion::app::allCommands()) {
    if (c->name != command) continue;
    try {
      return c->run(args);
    } catch (const cuefusion::app::UsageError& e) {
      std::cerr << "cuefusion: " << e.what() << "\n";
      return 2;
    } catch (const cuefusion::Error& e) {
      std::cerr << "cuefusion " << command << ": " << e.what() << "\n";
      return 1;
    }
  }
  std::cerr << "cuefusion: unknown command '" << command << "' (cuefusion --help lists them)\n";
  return 2;
}
