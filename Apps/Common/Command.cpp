#include "Apps/Common/Command.h"

#include <algorithm>

namespace cuefusion::app {

namespace {
// Constant-initialised head of the registration list, written only during static init.
// NOLINTNEXTLINE(cppcoreguidelines-avoid-non-const-global-variables)
const CommandRegistration* commandListHead = nullptr;
}  // namespace

CommandRegistration::CommandRegistration(std::string_view name_, std::string_view summary_,
                                         Run run_)
    : name(name_), summary(summary_), run(run_), next(commandListHead) {
  commandListHead = this;
}

std::vector<const CommandRegistration*> allCommands() {
  std::vector<const CommandRegistration*> result;
  for (const auto* c = commandListHead; c != nullptr; c = c->next) result.push_back(c);
  std::sort(result.begin(), result.end(),
            [](const auto* a, const auto* b) { return a->name < b->name; });
  return result;
}

}  // namespace cuefusion::app
