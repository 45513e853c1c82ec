#include "Framework/ModuleRegistry.h"

#include <algorithm>

namespace cuefusion {

namespace {
// Head of the registration list. Constant-initialised, written only during static
// initialisation by ModuleRegistration's constructor.
// NOLINTNEXTLINE(cppcoreguidelines-avoid-non-const-global-variables)
const ModuleRegistration* registrationListHead = nullptr;
}  // namespace

ModuleRegistration::ModuleRegistration(std::string_view name_, std::string_view area_,
                                       Factory factory_)
    : name(name_), area(area_), factory(factory_), next(registrationListHead) {
  registrationListHead = this;
}

std::vector<const ModuleRegistration*> ModuleRegistry::all() {
  std::vector<const ModuleRegistration*> result;
  for (const auto* r = registrationListHead; r != nullptr; r = r->next) result.push_back(r);
  std::sort(result.begin(), result.end(),
            [](const auto* a, const auto* b) { return a->name < b->name; });
  return result;
}

const ModuleRegistration* ModuleRegistry::find(std::string_view name) {
  for (const auto* r = registrationListHead; r != nullptr; r = r->next)
    if (r->name == name) return r;
  return nullptr;
}

std::unique_ptr<ModuleBase> ModuleRegistry::create(std::string_view name) {
  const auto* r = find(name);
  if (r == nullptr) return nullptr;
  auto module = r->factory();
  module->setName(std::string(name));
  return module;
}

}  // namespace cuefusion
