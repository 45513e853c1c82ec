#pragma once
// Self-registration: each module's .cpp says CUEFUSION_MODULE(Name, "Area"); there is no
// hand-written list of modules. The registry is a constant table of factories built during
// static initialisation; it holds no runtime state, so robots in one process share nothing.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "Framework/Module.h"

namespace cuefusion {

/// One module type's entry in the registry (a node of a linked list of static objects).
class ModuleRegistration {
 public:
  using Factory = std::unique_ptr<ModuleBase> (*)();
  ModuleRegistration(std::string_view name, std::string_view area, Factory factory);

  std::string_view name;
  std::string_view area;
  Factory factory;
  const ModuleRegistration* next;
};

/// Read access to the registered module types.
namespace ModuleRegistry {
/// All registrations, sorted by name.
std::vector<const ModuleRegistration*> all();
/// The registration called `name`, or nullptr.
const ModuleRegistration* find(std::string_view name);
/// A new instance of the module called `name` (named), or nullptr.
std::unique_ptr<ModuleBase> create(std::string_view name);
}  // namespace ModuleRegistry

}  // namespace cuefusion

/// Registers module class M (use in M's namespace, in its .cpp).
#define CUEFUSION_MODULE(M, area)                                                  \
  namespace {                                                                      \
  [[maybe_unused]] const ::cuefusion::ModuleRegistration cuefusionRegistration##M{ \
      #M, area, [] { return std::unique_ptr<::cuefusion::ModuleBase>(new M()); }}; \
  }
