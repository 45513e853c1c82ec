#include "Framework/Cognition.h"

#include <chrono>

#include "Framework/Parameters.h"

namespace cuefusion {

Cognition::Cognition(const ConfigPaths& paths, int robot_id)
    : schedule_(buildSchedule(loadProviderSelection(paths))) {
  const ModuleContext context{paths, robot_id};
  for (auto& entry : schedule_.modules) {
    ModuleBase& module = *entry.module;
    const auto file = paths.find(module.name() + ".yaml");
    if (file) {
      module.loadParameters(loadYamlFile(file->string()), file->string());
      parameter_files_.push_back(file->string());
    } else {
      module.loadParameters(YAML::Node(), "");
      parameter_files_.emplace_back();
    }
    for (const auto& input : module.inputs()) {
      *input.binding = input.previous_cycle ? blackboard_.previousValue(*input.type)
                                            : blackboard_.slot(*input.type).current.get();
    }
    auto& bound = bound_outputs_.emplace_back();
    for (const auto* output : entry.outputs)
      bound.emplace_back(output, blackboard_.slot(*output->type).current.get());
    timing_.push_back({module.name(), 0, 0.0, 0.0});
  }
  for (auto& entry : schedule_.modules) entry.module->start(context);
}

void Cognition::runCycle() {
  using Clock = std::chrono::steady_clock;
  // One clock reading per module boundary: the end of one module is the start of the next.
  auto previous = measure_timing_ ? Clock::now() : Clock::time_point{};
  for (std::size_t i = 0; i < bound_outputs_.size(); ++i) {
    for (const auto& [output, value] : bound_outputs_[i]) {
      if (!output->type->persistent) output->type->reset(value);
      output->update(value);
    }
    if (!measure_timing_) continue;
    const auto now = Clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - previous).count();
    previous = now;
    auto& t = timing_[i];
    ++t.cycles;
    t.total_ms += ms;
    t.max_ms = std::max(t.max_ms, ms);
  }
  blackboard_.rememberCycle();
}

std::vector<std::string> Cognition::order() const {
  std::vector<std::string> names;
  for (const auto& entry : schedule_.modules) names.push_back(entry.module->name());
  return names;
}

std::vector<std::pair<std::string, std::string>> Cognition::effectiveParameters() const {
  std::vector<std::pair<std::string, std::string>> result;
  for (const auto& entry : schedule_.modules)
    result.emplace_back(entry.module->name(), entry.module->parametersYaml());
  return result;
}

}  // namespace cuefusion
