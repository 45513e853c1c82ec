#include "Framework/Scheduler.h"

#include <algorithm>
#include <deque>
#include <functional>
#include <map>
#include <set>

#include "Framework/Error.h"
#include "Framework/ModuleRegistry.h"

namespace cuefusion {

namespace {

std::string where(const ProviderChoice& c) {
  return c.file.empty() ? std::string() : c.file + ":" + std::to_string(c.line) + ": ";
}

/// Which registered modules provide which representation (from one instance of each).
struct ProviderIndex {
  std::map<std::string, std::vector<std::string>, std::less<>> providers;  // rep -> modules
  std::set<std::string, std::less<>> representations;                      // every known rep

  ProviderIndex() {
    for (const auto* r : ModuleRegistry::all()) {
      auto m = ModuleRegistry::create(r->name);
      for (const auto& o : m->outputs()) {
        providers[std::string(o.type->name)].push_back(std::string(r->name));
        representations.emplace(o.type->name);
      }
      for (const auto& i : m->inputs()) representations.emplace(i.type->name);
    }
  }
  [[nodiscard]] std::string list(const std::string& rep) const {
    auto it = providers.find(rep);
    if (it == providers.end()) return "none";
    std::string s;
    for (const auto& p : it->second) s += (s.empty() ? "" : ", ") + p;
    return s;
  }
  [[nodiscard]] bool provides(const std::string& module, const std::string& rep) const {
    auto it = providers.find(rep);
    return it != providers.end() &&
           std::find(it->second.begin(), it->second.end(), module) != it->second.end();
  }
};

}  // namespace

Schedule buildSchedule(const ProviderSelection& selection) {
  const ProviderIndex index;
  Schedule schedule;

  // 1. Resolve every explicit choice to a module name (or boundary/off).
  std::map<std::string, std::string> providerOf;  // rep -> module
  std::set<std::string> boundary;
  std::set<std::string> off;
  auto resolveDefault = [&](const std::string& rep, const std::string& context) -> std::string {
    auto it = index.providers.find(rep);
    if (it == index.providers.end() || it->second.empty())
      throw ScheduleError(context + "representation '" + rep + "' has no provider");
    if (it->second.size() > 1)
      throw ScheduleError(context + "representation '" + rep +
                          "' has several providers; choose one of: " + index.list(rep));
    return it->second.front();
  };
  for (const auto& [rep, choice] : selection.choices) {
    if (!index.representations.contains(rep))
      throw ScheduleError(where(choice) + "unknown representation '" + rep + "'");
    if (choice.provider == "boundary") {
      boundary.insert(rep);
    } else if (choice.provider == "off") {
      off.insert(rep);
    } else if (choice.provider == "default") {
      providerOf[rep] = resolveDefault(rep, where(choice));
    } else if (ModuleRegistry::find(choice.provider) == nullptr) {
      throw ScheduleError(where(choice) + "unknown module '" + choice.provider +
                          "' for representation '" + rep + "' (providers: " + index.list(rep) +
                          ")");
    } else if (!index.provides(choice.provider, rep)) {
      throw ScheduleError(where(choice) + "module '" + choice.provider + "' does not provide '" +
                          rep + "' (providers: " + index.list(rep) + ")");
    } else {
      providerOf[rep] = choice.provider;
    }
  }

  // 2. Instantiate the selected modules and, transitively, default providers of their inputs.
  std::map<std::string, std::unique_ptr<ModuleBase>> instances;
  std::deque<std::string> pending;
  for (const auto& [rep, module] : providerOf) pending.push_back(module);
  while (!pending.empty()) {
    const std::string name = pending.front();
    pending.pop_front();
    if (instances.contains(name)) continue;
    auto module = ModuleRegistry::create(name);
    for (const auto& input : module->inputs()) {
      const std::string rep(input.type->name);
      if (boundary.contains(rep) || off.contains(rep) || providerOf.contains(rep)) continue;
      if (!index.providers.contains(rep))
        throw ScheduleError("missing provider: representation '" + rep + "' required by module '" +
                            name +
                            "' has no provider (no module provides it and it is not a "
                            "boundary representation)");
      providerOf[rep] = resolveDefault(rep, "module '" + name + "' requires: ");
      pending.push_back(providerOf[rep]);
    }
    instances.emplace(name, std::move(module));
  }

  // 3. Edges provider -> consumer for each Requires.
  std::map<std::string, std::set<std::string>> successors;
  std::map<std::string, int> inDegree;
  for (const auto& [name, module] : instances) inDegree.try_emplace(name, 0);
  for (const auto& [name, module] : instances) {
    for (const auto& input : module->inputs()) {
      if (input.previous_cycle) continue;
      auto it = providerOf.find(std::string(input.type->name));
      if (it == providerOf.end()) continue;
      if (successors[it->second].insert(name).second) ++inDegree[name];
    }
  }

  // 4. Kahn's algorithm, alphabetical among ready modules so the order is deterministic.
  std::set<std::string> ready;
  for (const auto& [name, degree] : inDegree)
    if (degree == 0) ready.insert(name);
  std::vector<std::string> order;
  while (!ready.empty()) {
    const std::string name = *ready.begin();
    ready.erase(ready.begin());
    order.push_back(name);
    for (const auto& next : successors[name])
      if (--inDegree[next] == 0) ready.insert(next);
  }
  if (order.size() != instances.size()) {
    // Find and print one cycle among the modules left over.
    std::set<std::string> left;
    for (const auto& [name, degree] : inDegree)
      if (degree > 0) left.insert(name);
    std::vector<std::string> path;
    std::set<std::string> onPath;
    std::set<std::string> done;
    std::string cycle;
    std::function<bool(const std::string&)> visit = [&](const std::string& n) {
      path.push_back(n);
      onPath.insert(n);
      for (const auto& next : successors[n]) {
        if (!left.contains(next)) continue;
        if (onPath.contains(next)) {
          auto start = std::find(path.begin(), path.end(), next);
          for (auto it = start; it != path.end(); ++it) cycle += *it + " -> ";
          cycle += next;
          return true;
        }
        if (!done.contains(next) && visit(next)) return true;
      }
      onPath.erase(n);
      done.insert(n);
      path.pop_back();
      return false;
    };
    for (const auto& n : left)
      if (!done.contains(n) && visit(n)) break;
    throw ScheduleError("cycle in the provider graph: " + cycle);
  }

  // 5. Assemble, enabling only the outputs each module was selected for.
  for (const auto& name : order) {
    ScheduledModule entry{std::move(instances[name]), {}};
    for (const auto& output : entry.module->outputs()) {
      auto it = providerOf.find(std::string(output.type->name));
      if (it != providerOf.end() && it->second == name) entry.outputs.push_back(&output);
    }
    schedule.modules.push_back(std::move(entry));
  }
  schedule.boundary.assign(boundary.begin(), boundary.end());
  schedule.off.assign(off.begin(), off.end());
  return schedule;
}

}  // namespace cuefusion
